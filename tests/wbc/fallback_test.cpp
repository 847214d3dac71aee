// The controller's safe behaviour when its QP has no solution: a counted failure, a finite
// damped command, never a NaN.
#include <gtest/gtest.h>

#include "servowalk/model/forward_kinematics.hpp"
#include "servowalk/model/frames.hpp"
#include "servowalk/wbc/controller.hpp"

namespace servowalk::wbc {
namespace {

TEST(WholeBodyControllerFallback, InfeasibleQpGivesACountedFiniteDampedCommand) {
  model::RobotModule robot =
      model::loadRobotModule(std::string(SERVOWALK_SOURCE_DIR) + "/robots/hrp4like/module.yaml");
  // Joints held still by their velocity limits yet too weak to carry the robot's weight: no
  // acceleration satisfies both (without the velocity limits the robot could just fall).
  robot.model.tau_max.setConstant(1e-3);
  robot.model.v_max.setConstant(1e-6);
  const model::Model& model = robot.model;
  model::Data data(model);
  RobotState state{robot.half_sitting, Eigen::VectorXd::Zero(model.nv)};
  model::forwardKinematics(model, data, state.q, state.v);
  state.q[2] -= model::framePlacement(model, data, robot.left_foot.frame).p.z();
  state.v.tail(model.njoints()).setConstant(0.2);  // moving when the failure starts

  WholeBodyController controller(robot, {});
  controller.reset(state, 0.0);
  double speed = controller.integratedVelocity().norm();
  for (int k = 0; k < 40; ++k) {
    const Command& command = controller.tick(state, k * 0.005);
    ASSERT_NE(controller.lastStatus(), qp::Status::kOptimal);
    EXPECT_TRUE(command.fallback);
    EXPECT_TRUE(command.q_desired.allFinite());
    EXPECT_TRUE(command.v_desired.allFinite());
    EXPECT_TRUE(command.tau.allFinite());
    // The integrated motion is damped towards rest, never driven.
    EXPECT_LT(controller.integratedVelocity().norm(), speed);
    speed = controller.integratedVelocity().norm();
  }
  EXPECT_EQ(controller.qpFailures(), 40);
}

}  // namespace
}  // namespace servowalk::wbc
