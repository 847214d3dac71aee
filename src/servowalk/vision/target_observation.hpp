#pragma once

#include <Eigen/Core>

#include "servowalk/model/se3.hpp"

namespace servowalk::vision {

// One perception result about the target, as a camera saw it at time `stamp` (s). Pixel and
// normalised coordinates are of the target's centre; the pose is of the target's frame (the
// tag's frame: origin at the tag centre, z out of the tagged face) in the camera's optical
// frame. When `visible` is false the other fields are meaningless.
struct TargetObservation {
  bool visible = false;
  double stamp = 0.0;                                    // capture time, s
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();       // px
  Eigen::Vector2d normalised = Eigen::Vector2d::Zero();  // (X/Z, Y/Z)
  double depth = 0.0;                                    // Z of the centre, m
  model::SE3 X_camera_target;                            // tag pose in the optical frame
};

}  // namespace servowalk::vision
