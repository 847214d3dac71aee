#pragma once

#include <functional>
#include <string>
#include <vector>

#include "servowalk/app/run_log.hpp"
#include "servowalk/app/scenario.hpp"
#include "servowalk/app/summary.hpp"
#include "servowalk/model/robot_module.hpp"
#include "servowalk/sim/simulation.hpp"

namespace servowalk::app {

// Runs a scenario in MuJoCo: the robot starts in half-sitting with its soles on the floor and,
// every control tick, the simulator's state (through the state bridge) goes to the
// whole-body controller (wbc::WholeBodyController), whose command drives the robot until the
// next tick: in position mode its integrated joint positions and rates become the targets of
// the position servos, recomputed at every physics step; in torque mode its joint torques are
// applied, held over the period. The scenario's references (ReferencePlan) are set before
// each tick.
class ScenarioRunner {
 public:
  // Called once per control tick with the simulated time (s).
  using Progress = std::function<void(double sim_time)>;

  // Loads the robot module, generates and compiles the scene and checks that explicit PD is
  // stable at the physics step. Every problem is a config::LoadError naming the file and key.
  explicit ScenarioRunner(const Scenario& scenario);

  [[nodiscard]] const std::string& sceneMjcf() const { return scene_mjcf_; }
  [[nodiscard]] const model::RobotModule& module() const { return module_; }
  // Names of the controller's log columns (RunLog's extra columns).
  [[nodiscard]] std::vector<std::string> logColumns() const;

  // Runs until the scenario's duration or a fall; logs every tick to `log` when not null.
  [[nodiscard]] RunSummary run(RunLog* log, const Progress& progress);

 private:
  void checkPdStability() const;

  Scenario scenario_;
  model::RobotModule module_;
  std::string scene_mjcf_;
  sim::Simulation simulation_;
};

}  // namespace servowalk::app
