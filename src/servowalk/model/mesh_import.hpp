#pragma once

#include <filesystem>

struct aiScene;
namespace Assimp {
class Importer;
}

namespace servowalk::model {

// A mesh file imported with assimp as servowalk reads every mesh: node transforms and units
// applied to the vertices, faces triangulated, a COLLADA file's up axis ignored (as URDF tools
// do: its coordinates are the link's). The scene belongs to `importer`. Throws
// std::runtime_error, in one line naming the file, when it cannot be read or holds no mesh.
[[nodiscard]] const aiScene& importMesh(Assimp::Importer& importer,
                                        const std::filesystem::path& file);

}  // namespace servowalk::model
