#include "servowalk/model/mesh_vertices.hpp"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <stdexcept>

namespace servowalk::model {

std::vector<Eigen::Vector3d> readMeshVertices(const std::filesystem::path& file) {
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene = importer.ReadFile(file.string(), aiProcess_PreTransformVertices);
  if (scene == nullptr) {
    throw std::runtime_error("mesh '" + file.string() +
                             "' cannot be read: " + importer.GetErrorString());
  }
  std::vector<Eigen::Vector3d> vertices;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh& mesh = *scene->mMeshes[m];
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D& p = mesh.mVertices[v];
      vertices.emplace_back(p.x, p.y, p.z);
    }
  }
  if (vertices.empty()) {
    throw std::runtime_error("mesh '" + file.string() + "' has no vertices");
  }
  return vertices;
}

}  // namespace servowalk::model
