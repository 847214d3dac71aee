#pragma once

#include <memory>
#include <optional>
#include <string>

#include "servowalk/app/log_columns.hpp"
#include "servowalk/app/reference_plan.hpp"
#include "servowalk/app/run_grader.hpp"
#include "servowalk/app/run_log.hpp"
#include "servowalk/app/run_recorder.hpp"
#include "servowalk/app/scenario.hpp"
#include "servowalk/app/summary.hpp"
#include "servowalk/app/visual_grader.hpp"
#include "servowalk/app/visual_world.hpp"
#include "servowalk/app/walk_script.hpp"
#include "servowalk/control/visual_walking_controller.hpp"
#include "servowalk/model/data.hpp"
#include "servowalk/model/robot_module.hpp"
#include "servowalk/sim/position_control.hpp"
#include "servowalk/sim/sensor_reader.hpp"
#include "servowalk/sim/simulation.hpp"
#include "servowalk/sim/torque_control.hpp"
#include "servowalk/wbc/robot_state.hpp"

namespace servowalk::app {

// One run of a scenario in MuJoCo around the control layer's controller. The robot starts in
// half-sitting with its soles on the floor; each control tick reads, top to bottom:
//   1. state:      the robot's sensors (sim::SensorReader) and, for grading, the simulator's
//                  state;
//   2. perception: the target observation delivered by now (VisualWorld), with a target;
//   3. script:     the scenario's scripted references (ReferencePlan, WalkScript);
//   4. controller: control::VisualWalkingController::tick, timed;
//   5. grading:    RunGrader and VisualGrader against the simulator's ground truth;
//   6. servo:      the command over the physics steps up to the next tick: the position
//                  servos (position mode) or the torque drives' impedance around the targets
//                  plus the QP's torques (torque mode), recomputed before every step;
//   7. record:     the video frame when one is due, the log row.
// Everything is allocated before the first tick.
class ControlLoop {
 public:
  // `module` is the controller's, `simulated` the model of the robot MuJoCo simulates (its
  // masses changed by scenario.model_error): the ground truth of grading.
  ControlLoop(const Scenario& scenario, const model::RobotModule& module,
              const model::Model& simulated, sim::Simulation& simulation);
  ControlLoop(const ControlLoop&) = delete;
  ControlLoop& operator=(const ControlLoop&) = delete;

  // The names of the run's own log columns (RunLog's extra columns).
  [[nodiscard]] const std::vector<std::string>& logColumns() const { return columns_.names(); }
  [[nodiscard]] int ticks() const { return ticks_; }
  // One control tick and the physics steps up to the next; false once the robot fell or the
  // physics diverged.
  bool tick(int tick, RunLog* log);
  // After the last tick: the screenshots and the final task errors.
  void finish();
  [[nodiscard]] RunSummary summarize(int ticks, double wall_time_s) const;

  // The settings of the scenario's controller (its robot module's task gains applied): the
  // hands' pose tasks start with weight 0, until a scripted reach gives one its weight.
  static control::VisualWalkingSettings controllerSettings(const Scenario& scenario);

 private:
  void updateKinematics();
  [[nodiscard]] sim::HoldResult hold(const wbc::Command& command);
  void addColumns();

  const Scenario& scenario_;
  const model::RobotModule& module_;
  sim::Simulation& simulation_;
  const int ticks_;
  control::VisualWalkingController controller_;
  ReferencePlan plan_;
  std::optional<WalkScript> walk_;
  std::unique_ptr<VisualWorld> world_;
  std::optional<VisualGrader> visual_grader_;
  std::unique_ptr<RunRecorder> recorder_;
  std::string recorder_error_;
  RunGrader grader_;
  sim::SensorReader sensors_;
  wbc::SensorReadings readings_;
  sim::PositionControl position_;
  sim::TorqueControl torque_;
  int torso_body_ = 0;
  wbc::RobotState state_;          // the simulator's state at this tick
  const model::Model& simulated_;  // the simulated robot's model
  model::Data data_;               // its kinematics and CoM in the simulator's state
  vision::TargetObservation nothing_seen_;
  double tick_us_ = 0.0;
  LogColumns columns_;
  Eigen::VectorXd extra_;  // one row of columns_
};

}  // namespace servowalk::app
