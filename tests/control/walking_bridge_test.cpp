// The walk's bridge to the whole-body controller, in closed loop on the controller's own
// integrated state: the pattern generator's settings as the bridge starts them, and the
// contact switches and foot references the plan gives the controller.
#include "servowalk/control/walking_bridge.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <numbers>
#include <utility>

#include "closed_loop.hpp"
#include "servowalk/model/center_of_mass.hpp"
#include "servowalk/model/forward_kinematics.hpp"
#include "servowalk/model/frames.hpp"
#include "servowalk/model/standing_pose.hpp"
#include "servowalk/model/yaw.hpp"

namespace servowalk::control {
namespace {

using testing::ClosedLoop;
using testing::hrp4like;

// The pattern settings a bridge starts with `settings` on hrp4like with its soles resized to
// `soles` (length, width of the left and the right, m; 0 keeps the module's).
walking::PatternSettings startedSettings(const WalkingSettings& settings,
                                         const std::array<double, 4>& soles = {}) {
  model::RobotModule module = hrp4like();
  for (std::size_t side = 0; side < 2; ++side) {
    model::Foot& foot = side == 0 ? module.left_foot : module.right_foot;
    foot.length = soles[2 * side] > 0.0 ? soles[2 * side] : foot.length;
    foot.width = soles[2 * side + 1] > 0.0 ? soles[2 * side + 1] : foot.width;
  }
  wbc::WholeBodyController controller(module, {});
  controller.reset({model::halfSittingOnFloor(module), Eigen::VectorXd::Zero(module.model.nv)},
                   0.0);
  WalkingBridge bridge(settings, 0.005);
  bridge.start(controller, 0.0);
  return bridge.patternSettings();
}

// A reachable region reaches the MPC shifted along y (as the default one is) so that its inner
// rear corner lies at the feet distance.
TEST(WalkingBridge, TheReachableRegionIsShiftedToTheFeetDistance) {
  const std::array<Eigen::Vector2d, 5> fallback = startedSettings({}).mpc.reachable;
  WalkingSettings wide;
  wide.feet_distance = 0.18;
  wide.reachable = std::array<Eigen::Vector2d, 5>{
      Eigen::Vector2d(-0.2, 0.16), Eigen::Vector2d(0.25, 0.16), Eigen::Vector2d(0.25, 0.3),
      Eigen::Vector2d(0.05, 0.36), Eigen::Vector2d(-0.2, 0.32)};
  const walking::PatternSettings started = startedSettings(wide);
  const std::array<Eigen::Vector2d, 5> expected{
      Eigen::Vector2d(-0.2, 0.18), Eigen::Vector2d(0.25, 0.18), Eigen::Vector2d(0.25, 0.32),
      Eigen::Vector2d(0.05, 0.38), Eigen::Vector2d(-0.2, 0.34)};
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_NEAR((started.mpc.reachable[i] - expected[i]).norm(), 0.0, 1e-12) << "vertex " << i;
  }
  EXPECT_GT((fallback[3] - started.mpc.reachable[3]).norm(), 0.01);
}

// The MPC's ZMP constraints use the robot's soles (the controller's contact surfaces, from the
// robot module), the smaller where the two differ, not a built-in size.
TEST(WalkingBridge, TheMpcSoleIsTheRobotModules) {
  const walking::PatternSettings shipped = startedSettings({});
  EXPECT_NEAR(shipped.mpc.foot_length, 0.224, 1e-12);  // robots/hrp4like/module.yaml
  EXPECT_NEAR(shipped.mpc.foot_width, 0.13, 1e-12);
  const walking::PatternSettings resized = startedSettings({}, {0.20, 0.12, 0.21, 0.11});
  EXPECT_NEAR(resized.mpc.foot_length, 0.20, 1e-12);
  EXPECT_NEAR(resized.mpc.foot_width, 0.11, 1e-12);
}

// The step settings reach the pattern generator; the CoM height defaults to the initial CoM's
// above the soles.
TEST(WalkingBridge, TheStepSettingsReachThePatternGenerator) {
  WalkingSettings settings;
  settings.stop_steps = 3;
  settings.max_relative_yaw = 0.3;
  settings.ending_time = 2.0;
  settings.freeze_time = 0.1;
  settings.step_time = 0.6;
  const walking::PatternSettings started = startedSettings(settings);
  EXPECT_EQ(started.stop_steps, 3);
  EXPECT_DOUBLE_EQ(started.max_relative_yaw, 0.3);
  EXPECT_DOUBLE_EQ(started.ending_time, 2.0);
  EXPECT_DOUBLE_EQ(started.mpc.freeze_time, 0.1);
  EXPECT_EQ(started.mpc.step_samples, 6);
  model::Data data(hrp4like().model);
  model::forwardKinematics(hrp4like().model, data, model::halfSittingOnFloor(hrp4like()),
                           Eigen::VectorXd::Zero(hrp4like().model.nv));
  model::centerOfMass(hrp4like().model, data);
  EXPECT_NEAR(started.mpc.com_height, data.p_world_com.z(), 1e-9);  // the soles at z = 0
}

// Feet facing about −x, one's yaw just below π and the other's just above −π (toes out): the
// walking frame faces −x, not the mean of the two numbers (+x).
TEST(WalkingBridge, FeetFacingBackwardGiveABackwardHeading) {
  wbc::WholeBodyController controller(hrp4like(), {});
  controller.reset(
      {model::halfSittingOnFloor(hrp4like()), Eigen::VectorXd::Zero(hrp4like().model.nv)}, 0.0);
  for (const auto& [foot, yaw] : {std::pair{wbc::Foot::kLeft, std::numbers::pi - 0.05},
                                  std::pair{wbc::Foot::kRight, -std::numbers::pi + 0.05}}) {
    model::SE3 X = controller.foot(foot).reference();
    X.R = model::rotZ(yaw);
    controller.foot(foot).setReference(X);
  }
  WalkingBridge bridge({}, 0.005);
  bridge.start(controller, 0.0);
  EXPECT_NEAR(std::cos(bridge.generator().references().heading), -1.0, 1e-12);
}

// While walking, the controller's contacts follow the plan: a foot the plan swings carries no
// force and is out of the QP's contacts, a foot it puts down is in; each step releases one
// contact and adds it back; the swing foot's task follows the plan's sole pose.
TEST(WalkingBridge, ContactsAndFootReferencesFollowThePlan) {
  VisualWalkingSettings settings;
  settings.whole_body.posture = {1.0, 0.1};
  settings.walking.emplace().zmp_margin_x = 0.04;
  ClosedLoop loop(hrp4like(), settings);
  WalkingBridge& walk = *loop.controller().walking();
  const wbc::WholeBodyController& wbc = loop.controller().wholeBody();
  walk.setVelocity(Eigen::Vector3d(0.2, 0.0, 0.0));
  std::array<int, 2> releases{0, 0};
  std::array<bool, 2> was_in{true, true};
  int swinging_ticks = 0;
  loop.runUntil(6.0, [&](double t) {
    for (int side = 0; side < 2; ++side) {
      const wbc::Foot foot = static_cast<wbc::Foot>(side);
      const bool planned = walk.plannedContact(side);
      ASSERT_EQ(wbc.inContact(foot), planned) << "t = " << t << " side " << side;
      if (!planned) {
        ++swinging_ticks;
        ASSERT_EQ(wbc.qp().contactWrench(side).norm(), 0.0) << "t = " << t;
      }
      releases[side] += was_in[side] && !planned ? 1 : 0;
      was_in[side] = planned;
      const walking::FootReference& plan = walk.generator().references().feet[side];
      const model::SE3& X = loop.controller().wholeBody().foot(foot).reference();
      ASSERT_NEAR(X.p.x(), plan.position.x(), 1e-12);
      ASSERT_NEAR(X.p.y(), plan.position.y(), 1e-12);
    }
  });
  EXPECT_TRUE(loop.healthy());
  const int steps = walk.generator().steps();
  EXPECT_GE(steps, 5);
  EXPECT_NEAR(releases[0] + releases[1], steps, 1);  // the step in the air at the end
  EXPECT_GT(swinging_ticks, 0);
  // The integrated CoM walked forward at about the reference.
  EXPECT_GT(loop.controller().solvedKinematics().p_world_com.x(), 0.6);
}

// With the touchdowns sensed, a contact the plan adds waits for its foot to touch the floor (here
// two ticks after the plan put it down), or at most max_touchdown_delay (four ticks) for a foot
// that never does; the other foot's release waits with it.
TEST(WalkingBridge, AContactWaitsForItsFootToTouchDown) {
  for (const int touch_after : {2, 1000}) {
    VisualWalkingSettings settings;
    settings.whole_body.posture = {1.0, 0.1};
    settings.walking.emplace().zmp_margin_x = 0.04;
    settings.walking->max_touchdown_delay = 0.02;
    ClosedLoop loop(hrp4like(), settings);
    WalkingBridge& walk = *loop.controller().walking();
    const wbc::WholeBodyController& wbc = loop.controller().wholeBody();
    walk.setVelocity(Eigen::Vector3d(0.2, 0.0, 0.0));
    walk.setTouchdowns({true, true});
    std::array<int, 2> down_ticks{-1, -1};  // ticks since the plan put each foot down
    std::array<bool, 2> was_planned{true, true};
    int landings = 0;
    loop.runUntil(4.0, [&](double t) {
      std::array<bool, 2> touching{false, false};
      for (int side = 0; side < 2; ++side) {
        const bool planned = walk.plannedContact(side);
        down_ticks[side] = planned ? (was_planned[side] ? down_ticks[side] + 1 : 0) : -1;
        was_planned[side] = planned;
        const bool in = wbc.inContact(static_cast<wbc::Foot>(side));
        if (down_ticks[side] >= 0 && t > 1.0) {
          const int waits = std::min(touch_after, 4);
          ASSERT_EQ(in, down_ticks[side] >= waits) << "t = " << t << " side " << side;
          // The other foot, released by the plan, is not yet out of the QP's contacts.
          if (down_ticks[side] < waits) {
            ASSERT_TRUE(wbc.inContact(static_cast<wbc::Foot>(1 - side))) << "t = " << t;
          }
          landings += down_ticks[side] == waits ? 1 : 0;
        }
        touching[side] = down_ticks[side] >= 0 && down_ticks[side] + 1 >= touch_after;
      }
      walk.setTouchdowns(touching);
    });
    EXPECT_TRUE(loop.healthy()) << touch_after;
    EXPECT_GE(landings, 3) << touch_after;
  }
}

}  // namespace
}  // namespace servowalk::control
