#pragma once

#include <Eigen/Core>

#include "servowalk/model/robot_module.hpp"

namespace servowalk::vision {

// A pinhole camera without distortion, in its optical frame (z forward, x right, y down).
// Pixel coordinates (u, v) have their origin at the centre of the top-left pixel, so the
// principal point of a W x H image is ((W - 1)/2, (H - 1)/2); pixels are square.
struct PinholeCamera {
  int width = 0;    // px
  int height = 0;   // px
  double fx = 0.0;  // focal length, px
  double fy = 0.0;  // px
  double cx = 0.0;  // principal point, px
  double cy = 0.0;  // px

  // Intrinsics from the image size and the horizontal field of view (rad).
  static PinholeCamera fromFieldOfView(int width, int height, double hfov);
  // The same from the vertical field of view (rad), as MuJoCo states a camera's.
  static PinholeCamera fromVerticalFieldOfView(int width, int height, double vfov);
  static PinholeCamera fromSpec(const model::CameraSpec& spec) {
    return fromFieldOfView(spec.width, spec.height, spec.hfov);
  }

  // Normalised image point (x, y) = (X/Z, Y/Z) to pixels, and back.
  [[nodiscard]] Eigen::Vector2d toPixel(const Eigen::Vector2d& normalised) const {
    return {cx + fx * normalised.x(), cy + fy * normalised.y()};
  }
  [[nodiscard]] Eigen::Vector2d toNormalised(const Eigen::Vector2d& pixel) const {
    return {(pixel.x() - cx) / fx, (pixel.y() - cy) / fy};
  }
  // True when the pixel lies within the image (borders included).
  [[nodiscard]] bool inImage(const Eigen::Vector2d& pixel) const {
    return pixel.x() >= -0.5 && pixel.y() >= -0.5 && pixel.x() <= width - 0.5 &&
           pixel.y() <= height - 0.5;
  }
};

}  // namespace servowalk::vision
