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

GazeDirection HeadScan::direction(double s) const {
  const double y = side_ * settings_.yaw;
  const double u = settings_.look_up;
  const std::array<GazeDirection, 5> corners{{{0.0, 0.0}, {y, 0.0}, {-y, 0.0}, {-y, u}, {y, u}}};
  double start = 0.0;
  for (std::size_t i = 0; i + 1 < corners.size() && s < sweepLength(); ++i) {
    const GazeDirection& a = corners[i];
    const GazeDirection& b = corners[i + 1];
    const double length = std::abs(b.yaw - a.yaw) + std::abs(b.raise - a.raise);
    if (s < start + length) {
      const double f = (s - start) / length;
      return {a.yaw + f * (b.yaw - a.yaw), a.raise + f * (b.raise - a.raise)};
    }
    start += length;
  }
  if (u <= 0.0) {
    return {y, 0.0};
  }
  // Turning: at the turn's side, the raise a triangle wave from look_up down to 0 and back.
  const double along = std::fmod(std::max(s - sweepLength(), 0.0), 2.0 * u);
  return {y, std::abs(along - u)};
}

GazeDirection HeadScan::derivative(double s) const {
  constexpr double kStep = 1e-6;  // rad of s: the path is piecewise linear
  const GazeDirection a = direction(s);
  const GazeDirection b = direction(s + kStep);
  return {(b.yaw - a.yaw) / kStep, (b.raise - a.raise) / kStep};
}

}  // namespace servowalk::control
