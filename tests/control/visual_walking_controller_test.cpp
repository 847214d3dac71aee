// The whole controller of the control layer, driven without a simulator: what it is made of,
// which state its QP solves at, and standing visual servoing in closed loop on its own
// integrated state.
#include "servowalk/control/visual_walking_controller.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <functional>
#include <numbers>
#include <stdexcept>

#include "closed_loop.hpp"
#include "servowalk/model/center_of_mass.hpp"
#include "servowalk/model/forward_kinematics.hpp"
#include "servowalk/model/standing_pose.hpp"

namespace servowalk::control {
namespace {

using testing::ClosedLoop;
using testing::hrp4like;
using testing::missionSettings;

TEST(VisualWalkingController, ACouplingNeedsAWalkAndBothVisualTasks) {
  VisualWalkingSettings no_walk = missionSettings();
  no_walk.walking.reset();
  EXPECT_THROW(VisualWalkingController(hrp4like(), no_walk), std::invalid_argument);
  VisualWalkingSettings no_hand = missionSettings();
  no_hand.visual->hand.reset();
  EXPECT_THROW(VisualWalkingController(hrp4like(), no_hand), std::invalid_argument);
  VisualWalkingSettings no_visual = missionSettings();
  no_visual.visual.reset();
  EXPECT_THROW(VisualWalkingController(hrp4like(), no_visual), std::invalid_argument);
  EXPECT_NO_THROW(VisualWalkingController(hrp4like(), missionSettings()));
}

// The walk's timing is checked where it is used, not only by a scenario's loader; each case
// breaks one rule only.
TEST(VisualWalkingController, RejectsAWalkWhoseTimingDoesNotFit) {
  const auto rejects = [](const std::function<void(VisualWalkingSettings&)>& edit) {
    VisualWalkingSettings settings;
    settings.walking.emplace();
    edit(settings);
    try {
      VisualWalkingController controller(hrp4like(), settings);
    } catch (const std::invalid_argument&) {
      return true;
    }
    return false;
  };
  EXPECT_FALSE(rejects([](VisualWalkingSettings&) {}));
  EXPECT_TRUE(rejects([](VisualWalkingSettings& s) { s.walking->step_time = 0.75; }));
  EXPECT_TRUE(rejects([](VisualWalkingSettings& s) { s.walking->horizon = 10; }));
  EXPECT_TRUE(rejects([](VisualWalkingSettings& s) { s.whole_body.dt = 0.003; }));
  EXPECT_TRUE(rejects([](VisualWalkingSettings& s) { s.whole_body.contact_ramp_time = 0.2; }));
  EXPECT_TRUE(rejects([](VisualWalkingSettings& s) { s.walking->landing_height = 0.001; }));
  EXPECT_FALSE(rejects([](VisualWalkingSettings& s) { s.walking->landing_height = 0.0008; }));
}

// The stabiliser realises its wrenches as position offsets: it needs a walk and position mode.
TEST(VisualWalkingController, AStabiliserNeedsAWalkInPositionMode) {
  VisualWalkingSettings settings = missionSettings();
  settings.stabilizer.emplace();
  EXPECT_NO_THROW(VisualWalkingController(hrp4like(), settings));
  settings.whole_body.mode = wbc::ControlMode::kTorque;
  EXPECT_THROW(VisualWalkingController(hrp4like(), settings), std::invalid_argument);
  settings.whole_body.mode = wbc::ControlMode::kPosition;
  settings.coupling.reset();
  settings.walking.reset();
  EXPECT_THROW(VisualWalkingController(hrp4like(), settings), std::invalid_argument);
}

// Only the configured parts exist: the whole-body controller alone stands where it was reset.
TEST(VisualWalkingController, TheWholeBodyControllerAloneStandsStill) {
  ClosedLoop loop(hrp4like(), {});
  EXPECT_EQ(loop.controller().walking(), nullptr);
  EXPECT_EQ(loop.controller().visualServo(), nullptr);
  EXPECT_EQ(loop.controller().coupling(), nullptr);
  const Eigen::Vector3d com0 = loop.controller().wholeBody().com().referencePosition();
  loop.runUntil(2.0);
  ASSERT_TRUE(loop.healthy());
  EXPECT_LT((loop.controller().wholeBody().data().p_world_com - com0).norm(), 1e-4);
}

// The state the tasks and the walk are set at: the integrated one in position mode (the world
// the tasks servo in), the measured one in torque mode.
TEST(VisualWalkingController, TheQpSolvesAtTheIntegratedStateInPositionModeOnly) {
  const model::Model& model = hrp4like().model;
  const wbc::RobotState start{model::halfSittingOnFloor(hrp4like()),
                              Eigen::VectorXd::Zero(model.nv)};
  wbc::RobotState measured = start;
  measured.q[0] += 0.01;  // the measured base 1 cm ahead of the controller's
  model::Data data(model);
  for (const wbc::ControlMode mode : {wbc::ControlMode::kPosition, wbc::ControlMode::kTorque}) {
    VisualWalkingSettings settings = missionSettings();
    settings.whole_body.mode = mode;
    VisualWalkingController controller(hrp4like(), settings);
    controller.reset(start, 0.0);
    controller.tick(measured, 0.0);
    const wbc::RobotState& solved = mode == wbc::ControlMode::kPosition ? start : measured;
    model::forwardKinematics(model, data, solved.q, solved.v);
    model::centerOfMass(model, data);
    EXPECT_NEAR((controller.solvedKinematics().p_world_com - data.p_world_com).norm(), 0.0, 1e-12)
        << (mode == wbc::ControlMode::kPosition ? "position" : "torque");
  }
}

// Standing, the IBVS gaze centres a target in the image and the PBVS hand reaches its goal,
// in closed loop on the controller's model.
TEST(VisualWalkingController, TheGazeCentresTheTargetAndTheHandReachesIt) {
  VisualWalkingSettings settings;
  settings.whole_body.posture = {1.0, 1.0};  // scenarios/reach_and_gaze.yaml's
  settings.whole_body.hand.weight = 0.0;
  VisualServoSettings& visual = settings.visual.emplace();
  visual.gaze.emplace().gains = {10.0, 500.0};
  HandServoSettings& hand = visual.hand.emplace();
  const double k = std::numbers::pi / 180.0;
  hand.X_target_desired = {(Eigen::AngleAxisd(90.0 * k, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(30.0 * k, Eigen::Vector3d::UnitY()))
                               .toRotationMatrix(),
                           Eigen::Vector3d(0.04, -0.17, 0.08)};
  hand.gains = {10.0, 1000.0};
  ClosedLoop loop(hrp4like(), settings);
  const model::SE3 target{(Eigen::AngleAxisd(-90.0 * k, Eigen::Vector3d::UnitZ()) *
                           Eigen::AngleAxisd(90.0 * k, Eigen::Vector3d::UnitX()))
                              .toRotationMatrix(),
                          Eigen::Vector3d(0.45, -0.08, 1.15)};
  loop.runUntil(6.0, target, [](double) { return false; });
  ASSERT_TRUE(loop.healthy());
  const VisualServo& servo = *loop.controller().visualServo();
  const double focal = vision::PinholeCamera::fromSpec(hrp4like().camera).fx;
  EXPECT_LT(servo.gaze().error().norm() * focal, 0.5);      // px
  EXPECT_LT(servo.hand().error().head<3>().norm(), 0.005);  // m
  EXPECT_LT(servo.hand().error().tail<3>().norm(), 0.02);   // rad
}

// reset() starts over: the tracker has seen nothing, the walk stands with no step taken.
TEST(VisualWalkingController, ResetForgetsTheTargetAndTheWalk) {
  ClosedLoop loop(hrp4like(), missionSettings());
  loop.runUntil(5.0, testing::targetFacingTheOrigin({1.8, -0.8, 0.95}),
                [](double) { return false; });
  VisualWalkingController& controller = loop.controller();
  ASSERT_TRUE(controller.visualServo()->tracker().hasEstimate());
  ASSERT_GT(controller.walking()->generator().steps(), 0);
  controller.reset(loop.state(), 0.0);
  EXPECT_FALSE(controller.visualServo()->tracker().hasEstimate());
  EXPECT_EQ(controller.walking()->generator().steps(), 0);
  EXPECT_EQ(controller.walking()->generator().phase(),
            walking::WalkingPatternGenerator::Phase::kStanding);
  EXPECT_EQ(controller.coupling()->commanded(), Eigen::Vector3d::Zero());
}

// The controller's clock need not start at 0: reset at t0, the first tick's velocity reference
// is still rate-limited (a search turning, without a head scan) and the walk's generator advances
// from t0.
TEST(VisualWalkingController, ResetAtAnyTimeKeepsTheRateLimits) {
  VisualWalkingSettings settings = missionSettings();
  settings.coupling->scan.yaw = settings.coupling->scan.look_up = 0.0;  // the turn at once
  VisualWalkingController controller(hrp4like(), settings);
  const wbc::RobotState state{model::halfSittingOnFloor(hrp4like()),
                              Eigen::VectorXd::Zero(hrp4like().model.nv)};
  constexpr double kT0 = 1000.0;
  controller.reset(state, kT0);
  const double dt = settings.whole_body.dt;
  controller.tick(state, kT0 + dt);
  EXPECT_TRUE(controller.coupling()->searching());
  EXPECT_NEAR(controller.coupling()->commanded().z(), settings.coupling->max_yaw_acceleration * dt,
              1e-12);
  EXPECT_NEAR(controller.coupling()->walkingTime(), dt, 1e-9);
}

}  // namespace
}  // namespace servowalk::control
