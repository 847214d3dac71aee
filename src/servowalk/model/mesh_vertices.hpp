#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <vector>

namespace servowalk::model {

// The vertices of every mesh in a mesh file (m, in the file's frame with its node transforms
// and units applied, unscaled), read with assimp: STL, OBJ, COLLADA and the other formats it
// imports. A COLLADA file's up axis is ignored, as URDF tools do: its coordinates are the
// link's. Throws std::runtime_error, in one line, when the file cannot be read or holds no
// vertex.
[[nodiscard]] std::vector<Eigen::Vector3d> readMeshVertices(const std::filesystem::path& file);

}  // namespace servowalk::model
