// The walk's pattern settings as the scenario gives them, on the shipped robot.
#include "servowalk/app/walk_plan.hpp"

#include <gtest/gtest.h>

#include <array>

#include "servowalk/app/scenario.hpp"
#include "servowalk/model/robot_module.hpp"
#include "servowalk/sim/standing_pose.hpp"

namespace servowalk::app {
namespace {

// The pattern settings of walk_forward.yaml with `sets`, started on hrp4like with its soles
// resized to `soles` (length, width of the left and the right, m; 0 keeps the module's).
walking::PatternSettings startedSettings(const std::vector<std::string>& sets,
                                         const std::array<double, 4>& soles = {}) {
  const std::string file = std::string(SERVOWALK_SOURCE_DIR) + "/scenarios/walk_forward.yaml";
  const Scenario scenario = loadScenario(file, sets);
  model::RobotModule module = model::loadRobotModule(scenario.robot_module);
  for (int side = 0; side < 2; ++side) {
    model::Foot& foot = side == 0 ? module.left_foot : module.right_foot;
    foot.length = soles[2 * side] > 0.0 ? soles[2 * side] : foot.length;
    foot.width = soles[2 * side + 1] > 0.0 ? soles[2 * side + 1] : foot.width;
  }
  wbc::WholeBodyController controller(module, scenario.controller);
  controller.reset({sim::halfSittingOnFloor(module), Eigen::VectorXd::Zero(module.model.nv)}, 0.0);
  WalkPlan plan(*scenario.tasks.walk, scenario.control_period);
  plan.start(controller);
  return plan.settings();
}

// tasks.walk.reachable reaches the MPC, shifted along y (as the default region is) so that its
// inner rear corner lies at the feet distance.
TEST(WalkPlanTest, TheScenarioReachableRegionReachesTheMpc) {
  const std::array<Eigen::Vector2d, 5> fallback = startedSettings({}).mpc.reachable;
  const walking::PatternSettings wide =
      startedSettings({"tasks.walk.feet_distance=0.18",
                       "tasks.walk.reachable=[[-0.2, 0.16], [0.25, 0.16], [0.25, 0.3], "
                       "[0.05, 0.36], [-0.2, 0.32]]"});
  const std::array<Eigen::Vector2d, 5> expected{
      Eigen::Vector2d(-0.2, 0.18), Eigen::Vector2d(0.25, 0.18), Eigen::Vector2d(0.25, 0.32),
      Eigen::Vector2d(0.05, 0.38), Eigen::Vector2d(-0.2, 0.34)};
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_NEAR((wide.mpc.reachable[i] - expected[i]).norm(), 0.0, 1e-12) << "vertex " << i;
  }
  EXPECT_GT((fallback[3] - wide.mpc.reachable[3]).norm(), 0.01);
}

// The MPC's ZMP constraints use the robot's soles (the controller's contact surfaces, from the
// robot module), the smaller where the two differ, not a built-in size.
TEST(WalkPlanTest, TheMpcSoleIsTheRobotModules) {
  const walking::PatternSettings shipped = startedSettings({});
  EXPECT_NEAR(shipped.mpc.foot_length, 0.224, 1e-12);  // robots/hrp4like/module.yaml
  EXPECT_NEAR(shipped.mpc.foot_width, 0.13, 1e-12);
  const walking::PatternSettings resized = startedSettings({}, {0.20, 0.12, 0.21, 0.11});
  EXPECT_NEAR(resized.mpc.foot_length, 0.20, 1e-12);
  EXPECT_NEAR(resized.mpc.foot_width, 0.11, 1e-12);
}

// The pattern generator's step keys reach it.
TEST(WalkPlanTest, TheScenarioStepKeysReachThePatternGenerator) {
  const walking::PatternSettings settings =
      startedSettings({"tasks.walk.stop_steps=3", "tasks.walk.max_relative_yaw=0.3",
                       "tasks.walk.ending_time=2", "tasks.walk.freeze_time=0.1"});
  EXPECT_EQ(settings.stop_steps, 3);
  EXPECT_DOUBLE_EQ(settings.max_relative_yaw, 0.3);
  EXPECT_DOUBLE_EQ(settings.ending_time, 2.0);
  EXPECT_DOUBLE_EQ(settings.mpc.freeze_time, 0.1);
}

}  // namespace
}  // namespace servowalk::app
