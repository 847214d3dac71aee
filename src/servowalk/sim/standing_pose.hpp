#pragma once

#include <Eigen/Core>

#include "servowalk/model/robot_module.hpp"

namespace servowalk::sim {

// The module's half-sitting configuration (nq) moved up so that its lower sole touches the
// floor (z = 0): the base keeps its x, y and orientation, only its height changes.
[[nodiscard]] Eigen::VectorXd halfSittingOnFloor(const model::RobotModule& module);

}  // namespace servowalk::sim
