#pragma once

#include <string>
#include <vector>

#include "servowalk/sim/mjcf_writer.hpp"

namespace servowalk::app {

// What a run checks to call itself a success (docs/scenario.md).
struct Criteria {
  double max_com_drift = 0.005;  // m, CoM distance from where it stood after settle_time
  double settle_time = 0.5;      // s, excluded from the drift (contacts and PD sag settle)
  double min_zmp_margin = 0.0;   // m, ZMP distance inside the support polygon, at every tick
  // The robot fell when its CoM drops below this share of its initial height, or when a body
  // other than the feet touches the floor.
  double fall_com_height_ratio = 0.6;
};

// What a run writes besides summary.json.
struct Outputs {
  bool log = true;       // log.csv, one row per control tick
  bool scene = true;     // scene.xml, the generated MuJoCo scene
  bool progress = true;  // a progress line on stdout
};

// A scenario file, validated (schema in docs/scenario.md).
struct Scenario {
  std::string file;          // the scenario YAML
  std::string robot_module;  // path of the robot module YAML, resolved against `file`
  // How the robot is driven: "position" (joint servos). "torque" comes with the controller.
  std::string mode = "position";
  double duration = 5.0;          // s of simulated time
  sim::SceneOptions physics;      // timestep (s) and integrator
  double control_period = 0.005;  // s, a whole number of physics steps
  Criteria criteria;
  Outputs outputs;

  // Physics steps per control tick.
  [[nodiscard]] int stepsPerTick() const;
};

// Loads a scenario, first applying `overrides` ("dotted.key=value", the --set option). Every
// problem (missing file, YAML syntax, unknown key, value out of range, a control period that
// is not a multiple of the physics step) is a config::LoadError naming the file and the key.
[[nodiscard]] Scenario loadScenario(const std::string& path,
                                    const std::vector<std::string>& overrides);

}  // namespace servowalk::app
