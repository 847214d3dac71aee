#include "servowalk/model/mesh_vertices.hpp"

#include <assimp/scene.h>

#include <assimp/Importer.hpp>

#include "servowalk/model/mesh_import.hpp"

namespace servowalk::model {

std::vector<Eigen::Vector3d> readMeshVertices(const std::filesystem::path& file) {
  Assimp::Importer importer;
  const aiScene& scene = importMesh(importer, file);
  std::vector<Eigen::Vector3d> vertices;
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[m];
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D& p = mesh.mVertices[v];
      vertices.emplace_back(p.x, p.y, p.z);
    }
  }
  return vertices;
}

}  // namespace servowalk::model
