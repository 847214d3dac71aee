#include "servowalk/app/scenario.hpp"

#include <gtest/gtest.h>

#include "servowalk/config/load_error.hpp"

namespace servowalk::app {
namespace {

const std::string kStand = std::string(SERVOWALK_SOURCE_DIR) + "/scenarios/stand.yaml";

TEST(ScenarioTest, ShippedStandScenarioLoadsWithItsRobotResolvedAgainstTheFile) {
  const Scenario scenario = loadScenario(kStand, {});
  EXPECT_EQ(scenario.robot_module,
            std::string(SERVOWALK_SOURCE_DIR) + "/robots/hrp4like/module.yaml");
  EXPECT_EQ(scenario.stepsPerTick(), 5);
  EXPECT_DOUBLE_EQ(scenario.duration, 10.0);
}

TEST(ScenarioTest, OverridesReplaceValues) {
  const Scenario scenario = loadScenario(kStand, {"duration=3", "physics.integrator=RK4"});
  EXPECT_DOUBLE_EQ(scenario.duration, 3.0);
  EXPECT_EQ(scenario.physics.integrator, sim::Integrator::kRk4);
}

TEST(ScenarioTest, OverrideWithoutValueNamesTheOption) {
  try {
    (void)loadScenario(kStand, {"duration"});
    FAIL() << "no error";
  } catch (const config::LoadError& error) {
    EXPECT_EQ(error.where(), "duration");
  }
}

TEST(ScenarioTest, ModeOtherThanPositionIsRejected) {
  EXPECT_THROW((void)loadScenario(kStand, {"mode=torque"}), config::LoadError);
}

}  // namespace
}  // namespace servowalk::app
