#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <vector>

namespace servowalk::model {

// The vertices of every mesh in a mesh file (m, in the file's frame, unscaled), imported as
// importMesh does: STL, OBJ, COLLADA and the other formats assimp reads. Throws
// std::runtime_error, in one line naming the file, when it cannot be read or holds no mesh.
[[nodiscard]] std::vector<Eigen::Vector3d> readMeshVertices(const std::filesystem::path& file);

}  // namespace servowalk::model
