#include "servowalk/vision/pinhole_camera.hpp"

#include <cmath>

namespace servowalk::vision {

PinholeCamera PinholeCamera::fromFieldOfView(int width, int height, double hfov) {
  PinholeCamera camera;
  camera.width = width;
  camera.height = height;
  camera.fx = 0.5 * width / std::tan(0.5 * hfov);
  camera.fy = camera.fx;
  camera.cx = 0.5 * (width - 1);
  camera.cy = 0.5 * (height - 1);
  return camera;
}

}  // namespace servowalk::vision
