#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "servowalk/app/reference_plan.hpp"
#include "servowalk/app/run_metrics.hpp"
#include "servowalk/app/scenario.hpp"
#include "servowalk/app/summary.hpp"
#include "servowalk/app/walk_metrics.hpp"
#include "servowalk/app/walk_script.hpp"
#include "servowalk/control/visual_walking_controller.hpp"
#include "servowalk/model/data.hpp"
#include "servowalk/model/robot_module.hpp"
#include "servowalk/sim/foot_contacts.hpp"
#include "servowalk/sim/sensor_reader.hpp"
#include "servowalk/sim/simulation.hpp"
#include "servowalk/wbc/robot_state.hpp"

namespace servowalk::app {

// Grades a run against the simulator's ground truth, tick by tick (docs/scenario.md,
// criteria): the floor's contact forces and the ZMP's margin in the support polygon, falls,
// the CoM's drift and sway tracking, the reach targets, the walk's velocities and slips, the
// contact force steps, the torques demanded from the drives; at the end, the controller's task
// errors on the final state. Allocation-free per tick once built.
class RunGrader {
 public:
  // `walk` is null without tasks.walk; `ticks` bounds the ticks recorded; `simulated`: the
  // simulated robot's model (its masses changed by model_error), whose weight the contact
  // ramp's allowance moves.
  RunGrader(const Scenario& scenario, const model::RobotModule& module,
            const model::Model& simulated, const sim::Simulation& simulation,
            const ReferencePlan& plan, const control::VisualWalkingController& controller,
            const WalkScript* walk, int ticks);

  // After the controller's tick at t (s), on the simulated state (whose kinematics and CoM
  // `data` holds); `tick_us` is the duration of the controller's whole tick (µs,
  // control::VisualWalkingController::tick).
  void measure(int tick, double t, const wbc::RobotState& state, const model::Data& data,
               double tick_us);
  // After the controller's tick, with sensors: the floating-base estimate against the
  // simulator's base at the readings' instant.
  void measureEstimate(const wbc::RobotState& estimate, const sim::BaseTruth& truth);
  // After the physics steps of a tick: the largest demanded |τ| / τ_max over them and whether
  // the physics diverged.
  void addHold(double max_torque_ratio, bool diverged);
  // Once the run ended, on the simulator's last state: the final errors of the controller's
  // weighted tasks.
  void finish(control::VisualWalkingController& controller, const wbc::RobotState& state,
              const model::Data& data);

  [[nodiscard]] bool stopped() const { return fell_ || diverged_; }
  [[nodiscard]] const sim::FloorContacts& contacts() const { return contacts_; }
  [[nodiscard]] std::optional<double> zmpMargin() const { return zmp_margin_; }
  // The summary's figures that this grader owns (its failures are not filled here).
  void fill(RunSummary& summary) const;
  // The failed criteria of a filled summary, one line each, in the order the summary reports
  // them; `visual_failures` (from VisualGrader) and `recorder_error` go in their place.
  [[nodiscard]] std::vector<std::string> failures(const RunSummary& summary,
                                                  const std::vector<std::string>& visual_failures,
                                                  const std::string& recorder_error) const;

 private:
  void measureReach(double t, const model::Data& data);
  void walkFailures(const WalkResult& walk, std::vector<std::string>& out) const;
  void reachFailures(const RunSummary& summary, std::vector<std::string>& out) const;

  const Scenario& scenario_;
  const model::RobotModule& module_;
  const ReferencePlan& plan_;
  const control::VisualWalkingController& controller_;
  const sim::Simulation& simulation_;
  sim::FootContactSensor sensor_;
  RunMetrics metrics_;
  std::optional<WalkMetrics> walk_metrics_;
  sim::FloorContacts contacts_;
  std::optional<double> zmp_margin_;
  std::array<double, 2> previous_fz_{0.0, 0.0};
  double max_force_step_ = 0.0;
  double contact_ramp_step_ = 0.0;
  double sway_squared_error_ = 0.0;
  int sway_samples_ = 0;
  std::vector<ReachError> reach_errors_;
  std::vector<TaskError> task_errors_;
  double com_height0_ = 0.0;
  std::optional<EstimationResult> estimation_;
  double estimation_squared_sum_ = 0.0;
  int estimation_samples_ = 0;
  double path_length_ = 0.0;  // the simulated CoM's path on the floor (x-y), m
  std::optional<Eigen::Vector2d> previous_com_;
  bool fell_ = false;
  bool diverged_ = false;
};

}  // namespace servowalk::app
