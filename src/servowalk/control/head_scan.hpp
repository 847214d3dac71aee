#pragma once

#include <Eigen/Core>

namespace servowalk::control {

// How the head looks for a target not seen yet: it sweeps the gaze over the neck's range first,
// then, still looking, the body turns in place.
struct HeadScanSettings {
  // rad: the gaze's yaw either side of the walking heading (within the neck's yaw range).
  double yaw = 1.1;
  // rad: how far above the standing view the second sweep looks (within the neck's pitch).
  double look_up = 0.4;
  // rad/s: how fast the gaze moves along the sweep.
  double rate = 1.2;
};

// The gaze direction of a head scan: yaw relative to the walking heading (rad, positive to the
// left) and elevation raise above the standing view (rad, positive up).
struct GazeDirection {
  double yaw = 0.0;
  double raise = 0.0;
};

// A point of the scan: its direction and the direction's rate of change per rad of path.
struct ScanPoint {
  GazeDirection direction;
  GazeDirection rate;
};

// The head's path, as a function of the angle s (rad) travelled along it: a sweep at the
// standing view's elevation from ahead to the turn's side `side` (+1 left, −1 right) and across
// to the other, then, looking up by look_up, back across to the turn's side. Once the sweep is
// done (s ≥ sweepLength()) the body turns toward that side and the gaze leads the turn at that
// side's yaw, its raise swinging between look_up and 0, so that the view covers the ground the
// turn brings in at both elevations. The path is piecewise linear in (yaw, raise), s its
// length in the 1-norm.
class HeadScan {
 public:
  HeadScan(const HeadScanSettings& settings, double side);

  [[nodiscard]] double sweepLength() const;
  // The gaze direction at s and its rate along the path (at a corner, the next leg's).
  [[nodiscard]] ScanPoint at(double s) const;

 private:
  HeadScanSettings settings_;
  double side_;
};

}  // namespace servowalk::control
