#include "servowalk/control/head_scan.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace servowalk::control {

HeadScan::HeadScan(const HeadScanSettings& settings, double side)
    : settings_(settings), side_(side < 0.0 ? -1.0 : 1.0) {}

double HeadScan::sweepLength() const {
  // Ahead → the turn's side (yaw) → across (2 yaw) → up (look_up) → back across (2 yaw).
  return 5.0 * settings_.yaw + settings_.look_up;
}

ScanPoint HeadScan::at(double s) const {
  const double y = side_ * settings_.yaw;
  const double u = settings_.look_up;
  const std::array<GazeDirection, 5> corners{{{0.0, 0.0}, {y, 0.0}, {-y, 0.0}, {-y, u}, {y, u}}};
  double start = 0.0;
  for (std::size_t i = 0; i + 1 < corners.size() && s < sweepLength(); ++i) {
    const GazeDirection& a = corners[i];
    const GazeDirection& b = corners[i + 1];
    const double length = std::abs(b.yaw - a.yaw) + std::abs(b.raise - a.raise);
    if (s < start + length) {
      const GazeDirection rate{(b.yaw - a.yaw) / length, (b.raise - a.raise) / length};
      const double along = s - start;
      return {{a.yaw + along * rate.yaw, a.raise + along * rate.raise}, rate};
    }
    start += length;
  }
  if (u <= 0.0) {
    return {{y, 0.0}, {0.0, 0.0}};
  }
  // Turning: at the turn's side, the raise a triangle wave from look_up down to 0 and back.
  const double along = std::fmod(std::max(s - sweepLength(), 0.0), 2.0 * u);
  return {{y, std::abs(along - u)}, {0.0, along < u ? -1.0 : 1.0}};
}

}  // namespace servowalk::control
