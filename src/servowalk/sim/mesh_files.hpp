#pragma once

#include <filesystem>
#include <vector>

#include "servowalk/model/model.hpp"

namespace servowalk::sim {

// The files MuJoCo loads for a model's mesh geometries, one per model geometry (empty for the
// other shapes). MuJoCo 2.2.2 reads binary STL, and OBJ files of a single object: those are used
// as they are. Any other file assimp reads (COLLADA, ASCII STL, PLY, an OBJ of several objects,
// …) is
// converted, its node transforms and units applied, to binary STL in `cache_dir`, once per file.
// Every mesh is read first. Throws config::LoadError naming the URDF and the geometry
// ("<link>/visual/<i>") when a mesh cannot be read or converted.
[[nodiscard]] std::vector<std::filesystem::path> prepareMeshFiles(
    const model::Model& model, const std::filesystem::path& cache_dir);

}  // namespace servowalk::sim
