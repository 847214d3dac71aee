#pragma once

#include <optional>
#include <string>
#include <vector>

#include "servowalk/app/run_metrics.hpp"

namespace servowalk::app {

// The outcome of one scenario run, as written to summary.json (fields as in issue 4; the QP's
// failures and task errors join when the whole-body controller does).
struct RunSummary {
  std::string scenario;  // scenario file
  std::string robot;     // robot name
  std::string mode;      // "position"
  bool success = false;
  bool fell = false;
  bool diverged = false;              // the physics blew up (MuJoCo reset its state)
  std::vector<std::string> failures;  // one line per failed criterion
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  double realtime_factor = 0.0;  // simulated seconds per wall-clock second
  int control_ticks = 0;
  TickTimes tick_us;
  double com_drift_m = 0.0;
  std::optional<double> min_zmp_margin_m;  // null when the floor never carried the robot
  double max_torque_ratio = 0.0;           // largest demanded |τ| / τ_max (> 1: saturated)
  double max_joint_limit_violation_rad = 0.0;
};

// Writes `summary` as JSON to `path`; throws std::runtime_error naming the path on failure.
void writeSummaryJson(const RunSummary& summary, const std::string& path);

}  // namespace servowalk::app
