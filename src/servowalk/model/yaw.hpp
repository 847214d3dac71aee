#pragma once

#include <Eigen/Core>

namespace servowalk::model {

// Rotations about the world's vertical axis z, the heading of a robot on flat ground.

// The yaw of R (rad): the heading of its x axis on the floor, atan2(R₁₀, R₀₀), in (−π, π].
[[nodiscard]] double yawOf(const Eigen::Matrix3d& R);
// The rotation by `yaw` (rad) about z.
[[nodiscard]] Eigen::Matrix3d rotZ(double yaw);
// `angle` (rad) brought into (−π, π].
[[nodiscard]] double wrapAngle(double angle);

}  // namespace servowalk::model
