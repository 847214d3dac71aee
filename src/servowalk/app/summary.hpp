#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "servowalk/app/run_metrics.hpp"
#include "servowalk/app/visual_result.hpp"
#include "servowalk/app/walk_metrics.hpp"

namespace servowalk::app {

// The final error of one of the controller's tasks, measured on the simulator's state: the
// norm of its translation part (m; the joint-space norm in rad for the posture) and of its
// rotation part (rad; absent for the CoM and the posture).
struct TaskError {
  std::string name;
  double error = 0.0;
  std::optional<double> orientation_error;
};

// The hand's error at the end of one reach target's window (simulator's state).
struct ReachError {
  double time_s = 0.0;
  double position_error_m = 0.0;
  double orientation_error_rad = 0.0;
};

// How far the controller's floating-base estimate (from the sensors) was from the simulator's
// truth at the same instants, over the run.
struct EstimationResult {
  double max_position_error_m = 0.0;
  double rms_position_error_m = 0.0;
  double max_orientation_error_rad = 0.0;
  double max_velocity_error_m_s = 0.0;  // the base's linear velocity, world axes
};

// The simulated robot's difference from the controller's model (scenario.model_error).
struct ModelErrorResult {
  double mass_scale = 1.0;
  double mass_noise = 0.0;
  std::uint64_t seed = 0;
  Eigen::Vector3d com_offset_m = Eigen::Vector3d::Zero();
  double model_mass_kg = 0.0;      // the controller's
  double simulated_mass_kg = 0.0;  // the simulated robot's
};

// The outcome of one scenario run, as written to summary.json (docs/scenario.md, Outputs).
struct RunSummary {
  std::string scenario;  // scenario file
  std::string robot;     // robot name
  std::string mode;      // "position" or "torque"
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
  int qp_failures = 0;
  std::vector<TaskError> tasks;
  std::optional<double> com_rms_error_m;  // over the sway; null without one
  std::vector<ReachError> reach;
  // Largest change of a foot's measured normal force over one control tick, and what the
  // contact ramp allows over one tick (N).
  double max_contact_force_step_n = 0.0;
  double contact_ramp_step_n = 0.0;
  std::optional<WalkResult> walk;        // tasks.walk's figures; null without a walk
  std::optional<VisualResult> visual;    // visual servoing's figures; null without its tasks
  std::optional<MissionResult> mission;  // the coupled walk's figures; null without coupling
  // The floating-base estimate's errors; null when the controller read the simulator's state.
  std::optional<EstimationResult> estimation;
  std::optional<ModelErrorResult> model_error;  // null when the simulated robot is the model
};

// Writes `summary` as strict JSON to `path` (docs/scenario.md, Outputs): keys in the order of
// RunSummary, every non-finite double as null. Throws std::runtime_error naming the path on
// failure.
void writeSummaryJson(const RunSummary& summary, const std::string& path);

}  // namespace servowalk::app
