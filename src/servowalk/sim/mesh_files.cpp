#include "servowalk/sim/mesh_files.hpp"

#include <assimp/scene.h>
#include <unistd.h>

#include <algorithm>
#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cstdint>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>

#include "servowalk/config/load_error.hpp"
#include "servowalk/model/mesh_import.hpp"

namespace servowalk::sim {

namespace {

namespace fs = std::filesystem;

std::string lowerExtension(const fs::path& file) {
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

// Whether a file is a binary STL, the only STL MuJoCo 2.2.2 reads: an 80-byte header, a
// triangle count n, then n records of 50 bytes.
bool isBinaryStl(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  char header[80];
  std::uint32_t triangles = 0;
  if (!in.read(header, sizeof header) ||
      !in.read(reinterpret_cast<char*>(&triangles), sizeof triangles)) {
    return false;
  }
  return fs::file_size(file) == 84 + 50 * static_cast<std::uintmax_t>(triangles);
}

// The file MuJoCo loads for `source`: itself, or its conversion in cache_dir. Throws
// std::runtime_error saying why it cannot be read.
fs::path meshFileFor(const fs::path& source, const fs::path& cache_dir) {
  Assimp::Importer importer;
  const aiScene& scene = model::importMesh(importer, source);
  const std::string extension = lowerExtension(source);
  if ((extension == ".stl" && isBinaryStl(source)) ||
      (extension == ".obj" && scene.mNumMeshes == 1)) {
    return fs::absolute(source);
  }
  std::ostringstream name;
  name << source.stem().string() << '-' << std::hex
       << std::hash<std::string>{}(fs::absolute(source).string()) << ".stl";
  fs::create_directories(cache_dir);
  fs::path converted = fs::absolute(cache_dir / name.str());
  // Written beside, then renamed: runs sharing a cache never read a half-written file.
  const fs::path partial = converted.string() + "." + std::to_string(::getpid()) + ".part";
  Assimp::Exporter exporter;
  if (exporter.Export(&scene, "stlb", partial.string()) != aiReturn_SUCCESS) {
    throw std::runtime_error("mesh '" + source.string() + "' cannot be converted to " +
                             converted.string() + ": " + exporter.GetErrorString());
  }
  fs::rename(partial, converted);
  return converted;
}

}  // namespace

std::vector<fs::path> prepareMeshFiles(const model::Model& model, const fs::path& cache_dir) {
  std::vector<fs::path> files(model.geometries.size());
  std::map<fs::path, fs::path> done;
  for (std::size_t i = 0; i < files.size(); ++i) {
    const model::Geometry& geometry = model.geometries[i];
    if (geometry.shape != model::Geometry::Shape::kMesh) {
      continue;
    }
    auto found = done.find(geometry.mesh_file);
    if (found == done.end()) {
      try {
        found = done.emplace(geometry.mesh_file, meshFileFor(geometry.mesh_file, cache_dir)).first;
      } catch (const std::runtime_error& error) {
        throw config::LoadError(model.source_file, geometry.name, error.what());
      }
    }
    files[i] = found->second;
  }
  return files;
}

}  // namespace servowalk::sim
