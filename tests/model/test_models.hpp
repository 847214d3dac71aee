#pragma once

#include <string>
#include <vector>

#include "random_urdf.hpp"
#include "servowalk/model/urdf_loader.hpp"

namespace servowalk::testing {

// A named model for parameterised tests: the shipped robots and random trees.
struct NamedModel {
  std::string name;
  model::Model model;
};

inline std::string robotPath(const std::string& relative) {
  return std::string(SERVOWALK_SOURCE_DIR) + "/robots/" + relative;
}

inline std::vector<NamedModel> testModels() {
  std::vector<NamedModel> models;
  models.push_back({"hrp4like", model::loadUrdf(robotPath("hrp4like/hrp4like.urdf"))});
  models.push_back({"biped12", model::loadUrdf(robotPath("biped12/biped12.urdf"))});
  for (std::uint32_t seed : {1U, 2U, 3U}) {
    models.push_back({"random_tree_" + std::to_string(seed),
                      model::parseUrdf(randomTreeUrdf(seed, 18), "random")});
  }
  return models;
}

}  // namespace servowalk::testing
