#include "servowalk/vision/pinhole_camera.hpp"

#include <cmath>

namespace servowalk::vision {

namespace {

PinholeCamera withFocalLength(int width, int height, double focal_px) {
  PinholeCamera camera;
  camera.width = width;
  camera.height = height;
  camera.fx = focal_px;
  camera.fy = focal_px;
  camera.cx = 0.5 * (width - 1);
  camera.cy = 0.5 * (height - 1);
  return camera;
}

}  // namespace

PinholeCamera PinholeCamera::fromFieldOfView(int width, int height, double hfov) {
  return withFocalLength(width, height, 0.5 * width / std::tan(0.5 * hfov));
}

PinholeCamera PinholeCamera::fromVerticalFieldOfView(int width, int height, double vfov) {
  return withFocalLength(width, height, 0.5 * height / std::tan(0.5 * vfov));
}

}  // namespace servowalk::vision
