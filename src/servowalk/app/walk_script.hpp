#pragma once

#include <Eigen/Core>

#include "servowalk/app/scenario.hpp"

namespace servowalk::app {

// A walk's script (tasks.walk): its velocity reference and its push as functions of time.
class WalkScript {
 public:
  explicit WalkScript(const Walk& walk) : walk_(walk) {}

  // The reference velocity at t (walking frame: vx, vy m/s, yaw rate rad/s; zero outside every
  // segment) and its segment index (-1 outside every segment).
  [[nodiscard]] Eigen::Vector3d velocityAt(double t) const;
  [[nodiscard]] int segmentAt(double t) const;
  // Seconds when segment i begins.
  [[nodiscard]] double segmentStart(int i) const;
  // The external force on the torso at t (world, N): the push, or zero.
  [[nodiscard]] Eigen::Vector3d pushAt(double t) const;

 private:
  Walk walk_;
};

}  // namespace servowalk::app
