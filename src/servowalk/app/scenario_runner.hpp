#pragma once

#include <functional>
#include <string>

#include "servowalk/app/run_log.hpp"
#include "servowalk/app/scenario.hpp"
#include "servowalk/app/summary.hpp"
#include "servowalk/model/robot_module.hpp"
#include "servowalk/sim/simulation.hpp"

namespace servowalk::app {

// Runs a scenario in MuJoCo: the robot starts in half-sitting with its soles on the floor and,
// every control tick, its model is updated from the measured state and its position servos are
// given the half-sitting posture; the servos run at every physics step in between.
class ScenarioRunner {
 public:
  // Called once per control tick with the simulated time (s).
  using Progress = std::function<void(double sim_time)>;

  // Loads the robot module, generates and compiles the scene and checks that explicit PD is
  // stable at the physics step. Every problem is a config::LoadError naming the file and key.
  explicit ScenarioRunner(const Scenario& scenario);

  [[nodiscard]] const std::string& sceneMjcf() const { return scene_mjcf_; }
  [[nodiscard]] const model::RobotModule& module() const { return module_; }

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
