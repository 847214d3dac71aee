// The controller reading only the sensors a real robot has (state_source: sensors): its
// floating-base estimate against the simulator's truth, and the walk it makes from it.
#include <gtest/gtest.h>

#include "servowalk/app/scenario.hpp"
#include "servowalk/app/scenario_runner.hpp"

namespace servowalk::app {
namespace {

RunSummary runWalk(const std::string& source) {
  const Scenario scenario =
      loadScenario(std::string(SERVOWALK_SOURCE_DIR) + "/scenarios/walk_forward.yaml",
                   {"outputs.progress=false", "state_source=" + source});
  ScenarioRunner runner(scenario);
  return runner.run(nullptr, {});
}

// Walking 1.8 m, the estimate stays within a few millimetres of the truth: the soles that the
// estimator takes as still at their anchors sink and creep that much in MuJoCo's soft contacts.
TEST(Estimation, TheEstimatedBaseOfAWalkStaysWithinMillimetresOfTheTruth) {
  const RunSummary from_sensors = runWalk("sensors");
  ASSERT_TRUE(from_sensors.estimation.has_value());
  EXPECT_FALSE(from_sensors.fell);
  EXPECT_LT(from_sensors.estimation->max_position_error_m, 0.005);
  EXPECT_LT(from_sensors.estimation->max_orientation_error_rad, 1e-6);  // the IMU's, exact
  EXPECT_LT(from_sensors.estimation->max_velocity_error_m_s, 0.05);
  // The same walk as on the simulator's state.
  const RunSummary from_simulator = runWalk("simulator");
  EXPECT_FALSE(from_simulator.estimation.has_value());
  ASSERT_TRUE(from_sensors.walk && from_simulator.walk);
  EXPECT_EQ(from_sensors.walk->steps, from_simulator.walk->steps);
  EXPECT_NEAR(from_sensors.walk->segments[0].mean_velocity.x(),
              from_simulator.walk->segments[0].mean_velocity.x(), 0.005);
}

}  // namespace
}  // namespace servowalk::app
