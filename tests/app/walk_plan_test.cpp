// The walk's pattern settings as the scenario gives them, on the shipped robot.
#include "servowalk/app/walk_plan.hpp"

#include <gtest/gtest.h>

#include "servowalk/app/scenario.hpp"
#include "servowalk/model/robot_module.hpp"
#include "servowalk/sim/standing_pose.hpp"

namespace servowalk::app {
namespace {

walking::PatternSettings startedSettings(const std::vector<std::string>& sets) {
  const std::string file = std::string(SERVOWALK_SOURCE_DIR) + "/scenarios/walk_forward.yaml";
  const Scenario scenario = loadScenario(file, sets);
  const model::RobotModule module = model::loadRobotModule(scenario.robot_module);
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

}  // namespace
}  // namespace servowalk::app
