#pragma once

#include <Eigen/Core>

namespace servowalk::model {

// The rotation of roll-pitch-yaw angles (rad) about the fixed x, y, z axes, as a URDF origin's:
// R = R_z(yaw) R_y(pitch) R_x(roll).
[[nodiscard]] Eigen::Matrix3d rotationFromRpy(const Eigen::Vector3d& rpy);

}  // namespace servowalk::model
