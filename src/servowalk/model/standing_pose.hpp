#pragma once

#include <Eigen/Core>

#include "servowalk/model/robot_module.hpp"

namespace servowalk::model {

// The module's half-sitting configuration (nq) placed on the floor (z = 0): the base is tilted
// so that the left sole lies flat (a half-sitting whose leg angles do not sum to zero pitches
// the feet slightly) and raised so that the lower sole touches the floor. The base keeps its
// x, y and yaw.
[[nodiscard]] Eigen::VectorXd halfSittingOnFloor(const RobotModule& module);

}  // namespace servowalk::model
