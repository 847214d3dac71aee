#include "servowalk/app/scenario.hpp"

#include <cmath>
#include <filesystem>
#include <limits>

#include "servowalk/config/load_error.hpp"
#include "servowalk/config/yaml_reader.hpp"

namespace servowalk::app {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

void applyOverrides(config::YamlReader& reader, const std::vector<std::string>& overrides) {
  for (const std::string& assignment : overrides) {
    const std::size_t equals = assignment.find('=');
    if (equals == std::string::npos || equals == 0) {
      throw config::LoadError(reader.file(), assignment, "--set needs dotted.key=value");
    }
    reader.override(assignment.substr(0, equals), assignment.substr(equals + 1));
  }
}

sim::SceneOptions readPhysics(const config::YamlReader& physics) {
  sim::SceneOptions options;
  options.timestep = physics.number("timestep", 1e-5, 0.01);
  const std::string integrator = physics.choice("integrator", {"Euler", "RK4", "implicit"});
  options.integrator = integrator == "RK4"        ? sim::Integrator::kRk4
                       : integrator == "implicit" ? sim::Integrator::kImplicit
                                                  : sim::Integrator::kEuler;
  return options;
}

Criteria readCriteria(const config::YamlReader& criteria) {
  Criteria out;
  out.max_com_drift = criteria.numberOr("max_com_drift", out.max_com_drift, 0.0, 1.0);
  out.settle_time = criteria.numberOr("settle_time", out.settle_time, 0.0, 60.0);
  out.min_zmp_margin = criteria.numberOr("min_zmp_margin", out.min_zmp_margin, -kInfinity, 1.0);
  out.fall_com_height_ratio =
      criteria.numberOr("fall_com_height_ratio", out.fall_com_height_ratio, 0.0, 1.0);
  return out;
}

Outputs readOutputs(const config::YamlReader& outputs) {
  Outputs out;
  out.log = outputs.booleanOr("log", out.log);
  out.scene = outputs.booleanOr("scene", out.scene);
  out.progress = outputs.booleanOr("progress", out.progress);
  return out;
}

std::string resolveAgainst(const std::string& file, const std::string& relative) {
  const std::filesystem::path path(relative);
  if (path.is_absolute()) {
    return relative;
  }
  return (std::filesystem::path(file).parent_path() / path).lexically_normal().string();
}

}  // namespace

int Scenario::stepsPerTick() const {
  return static_cast<int>(std::lround(control_period / physics.timestep));
}

Scenario loadScenario(const std::string& path, const std::vector<std::string>& overrides) {
  config::YamlReader reader = config::YamlReader::loadFile(path);
  applyOverrides(reader, overrides);
  Scenario scenario;
  scenario.file = path;
  scenario.robot_module = resolveAgainst(path, reader.string("robot"));
  scenario.mode = reader.choice("mode", {"position"});
  scenario.duration = reader.number("duration", 0.0, 3600.0);
  scenario.physics = readPhysics(reader.child("physics"));
  const config::YamlReader control = reader.child("control");
  scenario.control_period = control.number("period", 1e-4, 0.1);
  const double ratio = scenario.control_period / scenario.physics.timestep;
  if (ratio < 1.0 - 1e-9 || std::abs(ratio - std::round(ratio)) > 1e-6) {
    control.fail("period", "must be a whole multiple of physics.timestep");
  }
  reader.child("initial").choice("posture", {"half_sitting"});
  if (reader.has("criteria")) {
    scenario.criteria = readCriteria(reader.child("criteria"));
  }
  if (reader.has("outputs")) {
    scenario.outputs = readOutputs(reader.child("outputs"));
  }
  reader.rejectUnknownKeys();
  return scenario;
}

}  // namespace servowalk::app
