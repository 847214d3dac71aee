// Model error applied to the simulated robot only: its masses, inertias and base CoM change as
// the scenario says, in the MuJoCo scene the run simulates, while the controller's module stays.
#include "servowalk/app/model_error.hpp"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <fstream>
#include <sstream>

#include "scratch_directory.hpp"
#include "servowalk/app/run_log.hpp"
#include "servowalk/app/scenario.hpp"
#include "servowalk/app/scenario_runner.hpp"
#include "servowalk/sim/mjcf_writer.hpp"
#include "servowalk/sim/simulation.hpp"
#include "shipped_robots.hpp"

namespace servowalk::app {
namespace {

using servowalk::testing::hrp4like;

double sceneMass(const model::RobotModule& module) {
  const sim::Simulation simulation(sim::writeSceneMjcf(module, {}), "scene");
  const mjModel* m = simulation.mujocoModel();
  double mass = 0.0;
  for (int body = 1; body < m->nbody; ++body) {
    mass += m->body_mass[body];
  }
  return mass;
}

TEST(ModelError, ScalesEveryBodyAndMovesTheBaseCom) {
  ModelError error;
  error.mass_scale = 1.1;
  error.com_offset = Eigen::Vector3d(0.01, 0.0, 0.0);
  const model::RobotModule changed = withModelError(hrp4like(), error);
  const model::Model& nominal = hrp4like().model;
  for (int body = 0; body < nominal.nbodies; ++body) {
    EXPECT_DOUBLE_EQ(changed.model.inertias[body].mass, 1.1 * nominal.inertias[body].mass);
    EXPECT_LT((changed.model.inertias[body].I_com - 1.1 * nominal.inertias[body].I_com).norm(),
              1e-12);
  }
  EXPECT_LT(
      (changed.model.inertias[0].com - nominal.inertias[0].com - Eigen::Vector3d(0.01, 0.0, 0.0))
          .norm(),
      1e-15);
  EXPECT_NEAR(sceneMass(changed), 1.1 * sceneMass(hrp4like()), 1e-9);
}

// The noise is a factor per body, drawn from the seed: the same seed, the same robot.
TEST(ModelError, MassNoiseIsReproducibleFromItsSeed) {
  ModelError error;
  error.mass_noise = 0.1;
  error.seed = 7;
  const model::RobotModule a = withModelError(hrp4like(), error);
  const model::RobotModule b = withModelError(hrp4like(), error);
  error.seed = 8;
  const model::RobotModule c = withModelError(hrp4like(), error);
  double spread = 0.0;
  for (int body = 0; body < hrp4like().model.nbodies; ++body) {
    EXPECT_EQ(a.model.inertias[body].mass, b.model.inertias[body].mass);
    spread =
        std::max(spread, std::abs(a.model.inertias[body].mass / c.model.inertias[body].mass - 1.0));
  }
  EXPECT_GT(spread, 0.01);
}

// A run reports the simulated and the model's masses; the controller keeps the module's.
TEST(ModelError, TheSummaryRecordsIt) {
  const Scenario scenario =
      loadScenario(std::string(SERVOWALK_SOURCE_DIR) + "/scenarios/stand.yaml",
                   {"duration=0.1", "outputs.progress=false",
                    "model_error={mass_scale: 1.1, com_offset: [0.01, 0, 0]}"});
  ScenarioRunner runner(scenario);
  EXPECT_DOUBLE_EQ(runner.module().model.totalMass(), hrp4like().model.totalMass());
  const RunSummary summary = runner.run(nullptr, {});
  ASSERT_TRUE(summary.model_error.has_value());
  EXPECT_NEAR(summary.model_error->simulated_mass_kg, 1.1 * summary.model_error->model_mass_kg,
              1e-9);
  EXPECT_EQ(summary.model_error->com_offset_m, Eigen::Vector3d(0.01, 0.0, 0.0));
  const RunSummary nominal =
      ScenarioRunner(loadScenario(std::string(SERVOWALK_SOURCE_DIR) + "/scenarios/stand.yaml",
                                  {"duration=0.1", "outputs.progress=false"}))
          .run(nullptr, {});
  EXPECT_FALSE(nominal.model_error.has_value());
  // The contact ramp moves the simulated robot's weight: the force-step allowance is its.
  EXPECT_NEAR(summary.contact_ramp_step_n, 1.1 * nominal.contact_ramp_step_n,
              1e-9 * nominal.contact_ramp_step_n);
}

// The run is graded on the simulated robot: its CoM, as logged, is the changed model's.
TEST(ModelError, GradingUsesTheSimulatedRobotsMasses) {
  const servowalk::testing::ScratchDirectory scratch("servowalk_model_error", "com");
  const auto firstCom = [&](const std::vector<std::string>& sets, const std::string& name) {
    std::vector<std::string> all{"duration=0.01", "outputs.progress=false"};
    all.insert(all.end(), sets.begin(), sets.end());
    const Scenario scenario =
        loadScenario(std::string(SERVOWALK_SOURCE_DIR) + "/scenarios/stand.yaml", all);
    ScenarioRunner runner(scenario);
    const std::string path = (scratch.path() / (name + ".csv")).string();
    {
      RunLog log(path, runner.module().model, runner.logColumns());
      (void)runner.run(&log, {});
    }
    std::ifstream in(path);
    std::string header;
    std::string row;
    std::getline(in, header);
    std::getline(in, row);
    const auto column = [](const std::string& line, int index) {
      std::stringstream fields(line);
      std::string field;
      for (int i = 0; i <= index; ++i) {
        std::getline(fields, field, ',');
      }
      return field;
    };
    int index = 0;
    while (column(header, index) != "com_x") {
      ++index;
    }
    return std::stod(column(row, index));
  };
  const double nominal = firstCom({}, "nominal");
  const double moved = firstCom({"model_error={com_offset: [0.01, 0, 0]}"}, "moved");
  const model::Model& model = hrp4like().model;
  // The base body's CoM 1 cm forward moves the robot's by its share of the mass (the base's
  // axes are the world's to within the half-sitting's small tilt).
  EXPECT_NEAR(moved - nominal, 0.01 * model.inertias[0].mass / model.totalMass(), 1e-5);
}

}  // namespace
}  // namespace servowalk::app
