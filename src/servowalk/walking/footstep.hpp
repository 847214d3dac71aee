#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace servowalk::walking {

enum class Side { kLeft, kRight };

[[nodiscard]] inline Side other(Side side) {
  return side == Side::kLeft ? Side::kRight : Side::kLeft;
}

// A footstep on flat ground: the sole centre (m, world x-y) and the foot's yaw (rad).
struct Footstep {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double yaw = 0.0;
  Side side = Side::kLeft;
};

}  // namespace servowalk::walking
