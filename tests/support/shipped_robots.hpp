#pragma once

#include <string>

#include "servowalk/model/robot_module.hpp"

namespace servowalk::testing {

// The shipped hrp4like robot module, loaded once per test program.
inline const model::RobotModule& hrp4like() {
  static const model::RobotModule module =
      model::loadRobotModule(std::string(SERVOWALK_SOURCE_DIR) + "/robots/hrp4like/module.yaml");
  return module;
}

}  // namespace servowalk::testing
