#include "servowalk/model/mesh_import.hpp"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <stdexcept>
#include <string>

namespace servowalk::model {

const aiScene& importMesh(Assimp::Importer& importer, const std::filesystem::path& file) {
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene =
      importer.ReadFile(file.string(), aiProcess_PreTransformVertices | aiProcess_Triangulate);
  if (scene == nullptr || scene->mNumMeshes == 0) {
    throw std::runtime_error("mesh '" + file.string() + "' cannot be read: " +
                             (scene == nullptr ? importer.GetErrorString() : "no mesh in it"));
  }
  return *scene;
}

}  // namespace servowalk::model
