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

TEST(ScenarioTest, FloorCollisionIsTheFeetsUnlessAllIsAsked) {
  EXPECT_EQ(loadScenario(kStand, {}).physics.floor_collision, sim::FloorCollision::kFeetOnly);
  EXPECT_EQ(loadScenario(kStand, {"physics.floor_collision=all"}).physics.floor_collision,
            sim::FloorCollision::kAllGeoms);
  try {
    (void)loadScenario(kStand, {"physics.floor_collision=knees"});
    FAIL() << "no error";
  } catch (const config::LoadError& error) {
    EXPECT_EQ(error.where(), "physics.floor_collision");
  }
}

TEST(ScenarioTest, OverrideWithoutValueNamesTheOption) {
  try {
    (void)loadScenario(kStand, {"duration"});
    FAIL() << "no error";
  } catch (const config::LoadError& error) {
    EXPECT_EQ(error.where(), "duration");
  }
}

TEST(ScenarioTest, ModeIsPositionOrTorque) {
  EXPECT_EQ(loadScenario(kStand, {"mode=torque"}).controller.whole_body.mode,
            wbc::ControlMode::kTorque);
  EXPECT_EQ(loadScenario(kStand, {}).controller.whole_body.mode, wbc::ControlMode::kPosition);
  EXPECT_THROW((void)loadScenario(kStand, {"mode=velocity"}), config::LoadError);
}

TEST(ScenarioTest, ControllerSettingsReachTheController) {
  const Scenario scenario = loadScenario(
      kStand,
      {"controller.com.stiffness=500", "controller.contact_ramp_time=0.2", "control.period=0.004"});
  const wbc::ControllerSettings& whole_body = scenario.controller.whole_body;
  EXPECT_DOUBLE_EQ(whole_body.com.stiffness, 500.0);
  EXPECT_DOUBLE_EQ(whole_body.com.weight, wbc::ControllerSettings{}.com.weight);
  EXPECT_DOUBLE_EQ(whole_body.contact_ramp_time, 0.2);
  EXPECT_DOUBLE_EQ(whole_body.dt, 0.004);
  EXPECT_FALSE(scenario.controller.walking.has_value());
  EXPECT_FALSE(scenario.controller.visual.has_value());
}

// Each bad task key names itself: file and dotted key in the LoadError.
TEST(ScenarioTest, BadTaskValuesNameTheirKey) {
  const std::string sway = std::string(SERVOWALK_SOURCE_DIR) + "/scenarios/sway.yaml";
  const std::string reach = std::string(SERVOWALK_SOURCE_DIR) + "/scenarios/reach_points.yaml";
  const std::string lift = std::string(SERVOWALK_SOURCE_DIR) + "/scenarios/foot_lift.yaml";
  const std::vector<std::pair<std::string, std::string>> cases{
      {sway, "tasks.com_sway.amplitude=0.5"},   {sway, "tasks.com_sway.axis=z"},
      {sway, "tasks.com_sway.fade=5"},          {sway, "tasks.com_sway.amplitud=0.01"},
      {reach, "tasks.reach.hand=middle"},       {reach, "tasks.reach.move_time=10"},
      {lift, "tasks.foot_lift.height=-0.01"},   {lift, "tasks.foot_lift.foot=both"},
      {lift, "controller.contact_ramp_time=0"}, {lift, "controller.com.weight=-1"},
  };
  for (const auto& [file, assignment] : cases) {
    const std::string key = assignment.substr(0, assignment.find('='));
    try {
      (void)loadScenario(file, {assignment});
      ADD_FAILURE() << assignment << ": no error";
    } catch (const config::LoadError& error) {
      EXPECT_EQ(error.file(), file) << assignment;
      // The reach's move_time is checked against each target: the error names the target.
      const std::string where = key == "tasks.reach.move_time" ? "tasks.reach.targets" : key;
      EXPECT_EQ(error.where().rfind(where, 0), 0U) << assignment << ": " << error.what();
    }
  }
}

TEST(ScenarioTest, ShippedWalkLoadsItsSegmentsAndPatternSettings) {
  const std::string file = std::string(SERVOWALK_SOURCE_DIR) + "/scenarios/walk_forward.yaml";
  const Scenario scenario = loadScenario(file, {});
  ASSERT_TRUE(scenario.tasks.walk.has_value());
  const Walk& walk = *scenario.tasks.walk;
  ASSERT_EQ(walk.segments.size(), 1U);
  EXPECT_DOUBLE_EQ(walk.segments[0].velocity.x(), 0.2);
  EXPECT_DOUBLE_EQ(walk.segments[0].measure, 6.0);
  EXPECT_FALSE(walk.push.has_value());
  ASSERT_TRUE(scenario.controller.walking.has_value());
  const control::WalkingSettings& settings = *scenario.controller.walking;
  EXPECT_DOUBLE_EQ(settings.step_time, 0.8);
  EXPECT_FALSE(settings.com_height.has_value());  // the half-sitting CoM's height
  EXPECT_FALSE(settings.reachable.has_value());   // WalkingMpcSettings's
  const Scenario wide = loadScenario(
      file, {"tasks.walk.reachable=[[-0.2, 0.16], [0.25, 0.16], [0.25, 0.3], [0.05, 0.36], "
             "[-0.2, 0.32]]"});
  ASSERT_TRUE(wide.controller.walking->reachable.has_value());
  EXPECT_DOUBLE_EQ((*wide.controller.walking->reachable)[3].y(), 0.36);
}

// Each bad walk key names itself, and the step timing is checked against the control period
// and the contact ramp.
TEST(ScenarioTest, BadWalkValuesNameTheirKey) {
  const std::string file = std::string(SERVOWALK_SOURCE_DIR) + "/scenarios/walk_forward.yaml";
  const std::vector<std::pair<std::string, std::string>> cases{
      {"tasks.walk.step_time=0.75", "tasks.walk.step_time"},
      {"control.period=0.03", "tasks.walk.mpc_period"},
      {"controller.contact_ramp_time=0.2", "tasks.walk.mpc_period"},
      {"tasks.walk.horizon=8", "tasks.walk.horizon"},
      {"tasks.walk.velocity_window=0", "tasks.walk.velocity_window"},
      {"tasks.walk.velocity_window=17", "tasks.walk.velocity_window"},
      {"tasks.walk.com_feedback=magic", "tasks.walk.com_feedback"},
      {"tasks.walk.segments=[]", "tasks.walk.segments"},
      {"tasks.walk.segments=[{velocity: [0.1, 0], duration: 1}]", "tasks.walk.segments"},
      {"tasks.walk.segments=[{velocity: [0.1, 0, 0], duration: 1, measure: 2}]",
       "tasks.walk.segments"},
      {"tasks.walk.push={force: [0, 30, 0], start: 3}", "tasks.walk.push"},
      {"tasks.walk.stepheight=0.04", "tasks.walk.stepheight"},
      {"tasks.walk.lateral_step_weight=-1", "tasks.walk.lateral_step_weight"},
      {"tasks.walk.stop_steps=0", "tasks.walk.stop_steps"},
      {"tasks.walk.max_relative_yaw=2", "tasks.walk.max_relative_yaw"},
      {"tasks.walk.ending_time=0", "tasks.walk.ending_time"},
      {"tasks.walk.freeze_time=0.9", "tasks.walk.freeze_time"},
      {"tasks.walk.reachable=[[0, 0.16], [0.2, 0.16], [0.2, 0.3], [-0.2, 0.3]]",
       "tasks.walk.reachable"},
      {"tasks.walk.reachable=[[0, 0.16], [0.2, 0.16], [0.2], [0, 0.3], [-0.2, 0.3]]",
       "tasks.walk.reachable"},
      {"tasks.walk.reachable=[[-0.2, 0.28], [0.05, 0.32], [0.25, 0.26], [0.25, 0.16], [-0.2, "
       "0.16]]",
       "tasks.walk.reachable"},  // clockwise
      {"tasks.walk.reachable=[[-0.2, 0.16], [0.25, 0.16], [0.25, 0.26], [0.05, 0.32], [-0.2, "
       "-0.1]]",
       "tasks.walk.reachable"},  // right of the support foot
      {"tasks.walk.reachable=[[-0.2, 0.16], [0.25, 0.16], [0.0, 0.2], [0.05, 0.32], [-0.2, 0.28]]",
       "tasks.walk.reachable"},  // not convex
      {"tasks.com_sway={amplitude: 0.01, frequency: 1, axis: y, duration: 2}", "tasks.walk"},
  };
  for (const auto& [assignment, where] : cases) {
    try {
      (void)loadScenario(file, {assignment});
      ADD_FAILURE() << assignment << ": no error";
    } catch (const config::LoadError& error) {
      EXPECT_EQ(error.file(), file) << assignment;
      EXPECT_EQ(error.where().rfind(where, 0), 0U) << assignment << ": " << error.what();
    }
  }
}

// The robot module's task gains fill what the scenario does not set; the scenario's own, in
// its file or from --set, win.
TEST(ScenarioTest, ModuleTaskGainsFillWhatTheScenarioLeaves) {
  const std::string file = std::string(SERVOWALK_SOURCE_DIR) + "/scenarios/walk_forward.yaml";
  model::RobotModule module;
  module.task_gains["posture"].weight = 5.0;
  module.task_gains["pelvis"].weight = 42.0;
  module.task_gains["pelvis"].stiffness = 20.0;
  Scenario scenario = loadScenario(file, {"controller.pelvis.stiffness=30"});
  applyModuleTaskGains(module, scenario);
  const wbc::ControllerSettings& settings = scenario.controller.whole_body;
  EXPECT_DOUBLE_EQ(settings.posture.weight, 0.1);  // the scenario's
  EXPECT_DOUBLE_EQ(settings.posture.stiffness, 1.0);
  EXPECT_DOUBLE_EQ(settings.pelvis.weight, 42.0);     // the module's
  EXPECT_DOUBLE_EQ(settings.pelvis.stiffness, 30.0);  // --set's
  EXPECT_DOUBLE_EQ(settings.torso.weight, wbc::ControllerSettings{}.torso.weight);
}

}  // namespace
}  // namespace servowalk::app
