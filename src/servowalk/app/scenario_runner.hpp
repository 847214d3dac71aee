#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "servowalk/app/run_log.hpp"
#include "servowalk/app/scenario.hpp"
#include "servowalk/app/summary.hpp"
#include "servowalk/model/robot_module.hpp"
#include "servowalk/sim/simulation.hpp"

namespace servowalk::app {

class ControlLoop;

// Runs a scenario in MuJoCo: loads the robot module, generates and compiles the scene (the
// robot, the floor, the tagged target, the video camera) and builds the ControlLoop that the
// run steps through, tick by tick, until the scenario's duration or a fall.
class ScenarioRunner {
 public:
  // Called once per control tick with the simulated time (s).
  using Progress = std::function<void(double sim_time)>;

  // Every problem (module, scene, a PD that explicit integration cannot keep stable at the
  // physics step) is a config::LoadError naming the file and key.
  explicit ScenarioRunner(const Scenario& scenario);
  ~ScenarioRunner();
  ScenarioRunner(ScenarioRunner&&) = delete;

  [[nodiscard]] const std::string& sceneMjcf() const { return scene_mjcf_; }
  [[nodiscard]] const model::RobotModule& module() const { return module_; }
  // Names of the run's own log columns (RunLog's extra columns).
  [[nodiscard]] const std::vector<std::string>& logColumns() const;

  // Runs; logs every tick to `log` when not null. Call once.
  [[nodiscard]] RunSummary run(RunLog* log, const Progress& progress);

 private:
  void checkPdStability() const;

  Scenario scenario_;
  model::RobotModule module_;            // the controller's
  model::RobotModule simulated_module_;  // the simulated robot's (scenario.model_error)
  std::string scene_mjcf_;
  sim::Simulation simulation_;
  std::unique_ptr<ControlLoop> loop_;
};

}  // namespace servowalk::app
