// The whole-body controller on its own integrated model (no simulator): the QP's solution
// against the equations it must satisfy, equilibrium, tracking, contact ramps, allocation.
#include "servowalk/wbc/controller.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

#include "allocation_counter.hpp"
#include "servowalk/model/forward_kinematics.hpp"
#include "servowalk/model/frames.hpp"
#include "servowalk/model/rnea.hpp"
#include "servowalk/wbc/contact_zmp.hpp"
#include "shipped_robots.hpp"

namespace servowalk::wbc {
namespace {

const model::RobotModule& robot() {
  return servowalk::testing::hrp4like();
}

// Half-sitting with the base raised so that the soles touch z = 0.
RobotState standingState() {
  const model::Model& model = robot().model;
  model::Data data(model);
  RobotState state{robot().half_sitting, Eigen::VectorXd::Zero(model.nv)};
  model::forwardKinematics(model, data, state.q, state.v);
  state.q[2] -= model::framePlacement(model, data, robot().left_foot.frame).p.z();
  return state;
}

// The force along the sole's normal (N), the quantity the contact ramp bounds.
double normalForce(const WholeBodyController& controller, Foot foot) {
  const int c = static_cast<int>(foot);
  const WholeBodyQp& qp = controller.qp();
  const Eigen::Vector3d normal =
      model::framePlacement(controller.model(), controller.data(), qp.contactSurface(c).frame())
          .R.col(2);
  return normal.dot(qp.contactWrench(c).head<3>());
}

TEST(WholeBodyController, HalfSittingIsAnEquilibrium) {
  WholeBodyController controller(robot(), {});
  const RobotState state = standingState();
  controller.reset(state, 0.0);
  const Eigen::Vector3d com0 = controller.com().referencePosition();
  for (int k = 0; k < 400; ++k) {
    controller.tick(state, k * 0.005);
    ASSERT_EQ(controller.lastStatus(), qp::Status::kOptimal) << "tick " << k;
  }
  EXPECT_LT((controller.data().p_world_com - com0).norm(), 1e-4);
  EXPECT_LT(controller.integratedVelocity().norm(), 1e-3);
  const double weight = robot().model.totalMass() * 9.81;
  const double vertical = controller.qp().contactWrench(0)[2] + controller.qp().contactWrench(1)[2];
  EXPECT_NEAR(vertical, weight, 1e-6 * weight);
}

// At rest the contact forces' ZMP is the CoM's ground projection (static balance). While the
// CoM accelerates it is that of the net wrench the whole body's motion needs, which RNEA gives
// independently of the QP: [f; τ] at the world origin, p = (−τ_y / f_z, τ_x / f_z).
TEST(WholeBodyController, TheContactZmpIsTheNetWrenchsOfTheMotion) {
  WholeBodyController controller(robot(), {});
  const RobotState state = standingState();
  controller.reset(state, 0.0);
  controller.tick(state, 0.0);
  const std::optional<Eigen::Vector2d> at_rest =
      contactZmp(controller.qp(), controller.model(), controller.data(), 1.0);
  ASSERT_TRUE(at_rest.has_value());
  EXPECT_LT((*at_rest - controller.data().p_world_com.head<2>()).norm(), 1e-6);
  const Eigen::Vector3d c0 = controller.com().referencePosition();
  controller.com().setReference(c0, Eigen::Vector3d::Zero(), Eigen::Vector3d(0.0, 0.5, 0.0));
  controller.tick(state, 0.005);
  ASSERT_EQ(controller.lastStatus(), qp::Status::kOptimal);
  const std::optional<Eigen::Vector2d> moving =
      contactZmp(controller.qp(), controller.model(), controller.data(), 1.0);
  ASSERT_TRUE(moving.has_value());
  model::Data data(controller.model());
  model::rnea(controller.model(), data, state.q, state.v, controller.qp().jointSpaceAcceleration());
  const model::Vector6d& wrench = data.of[0];
  const Eigen::Vector2d newton_euler(-wrench[4] / wrench[2], wrench[3] / wrench[2]);
  EXPECT_LT((*moving - newton_euler).norm(), 1e-6);
  EXPECT_GT(std::abs(moving->y() - at_rest->y()), 0.02);  // the acceleration moved it
  controller.removeContact(Foot::kLeft, 0.01);
  controller.removeContact(Foot::kRight, 0.01);
  for (int k = 2; k < 40; ++k) {
    controller.tick(state, k * 0.005);
  }
  EXPECT_FALSE(contactZmp(controller.qp(), controller.model(), controller.data(), 1.0));
}

TEST(WholeBodyController, SolutionSatisfiesDynamicsContactsAndLimits) {
  WholeBodyController controller(robot(), {});
  const RobotState state = standingState();
  controller.reset(state, 0.0);
  controller.com().setReference(
      controller.com().referencePosition() + Eigen::Vector3d(0.02, 0.03, -0.02),
      Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  controller.tick(state, 0.0);
  ASSERT_EQ(controller.lastStatus(), qp::Status::kOptimal);
  const model::Model& model = controller.model();
  const model::Data& data = controller.data();
  const WholeBodyQp& qp = controller.qp();
  const Eigen::VectorXd& qdd = qp.jointSpaceAcceleration();
  // M q̈ + h = [0; τ] + Σ J_cᵀ w_c, with J_c the world-aligned contact Jacobians.
  Eigen::VectorXd residual = data.M * qdd + data.nle;
  residual.tail(model.njoints()) -= qp.torques();
  Eigen::MatrixXd J(6, model.nv);
  for (int c = 0; c < qp.contactCount(); ++c) {
    model::frameJacobian(model, data, qp.contactSurface(c).frame(),
                         model::Reference::kLocalWorldAligned, J);
    residual -= J.transpose() * qp.contactWrench(c);
    const model::Vector6d contact_acceleration =
        J * qdd + model::frameJdotQdot(model, data, qp.contactSurface(c).frame(),
                                       model::Reference::kLocalWorldAligned);
    EXPECT_LT(contact_acceleration.norm(), 1e-6) << "contact " << c;
  }
  EXPECT_LT(residual.norm(), 1e-6 * data.nle.norm());
  EXPECT_TRUE((qp.torques().cwiseAbs().array() <= model.tau_max.array() + 1e-9).all());
  EXPECT_GE(qp.result().x.tail(32).minCoeff(), -1e-9);
}

TEST(WholeBodyController, ComTracksAStepInTheIntegratedModel) {
  WholeBodyController controller(robot(), {});
  const RobotState state = standingState();
  controller.reset(state, 0.0);
  const Eigen::Vector3d target =
      controller.com().referencePosition() + Eigen::Vector3d(0.0, 0.03, 0.0);
  controller.com().setReference(target, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  for (int k = 0; k < 400; ++k) {
    controller.tick(state, k * 0.005);
  }
  EXPECT_EQ(controller.qpFailures(), 0);
  EXPECT_LT((controller.data().p_world_com - target).norm(), 1e-3);
}

// Minimum-jerk blend from a to b over duration T at time t: position, velocity, acceleration.
void minimumJerk(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double T, double t,
                 Eigen::Vector3d& p, Eigen::Vector3d& v, Eigen::Vector3d& acc) {
  const double s = std::clamp(t / T, 0.0, 1.0);
  const double blend = s * s * s * (10 - 15 * s + 6 * s * s);
  const double rate = s * s * (30 - 60 * s + 30 * s * s) / T;
  const double curvature = s * (60 - 180 * s + 120 * s * s) / (T * T);
  p = a + blend * (b - a);
  v = rate * (b - a);
  acc = curvature * (b - a);
}

TEST(WholeBodyController, ContactRampBoundsTheForceRate) {
  ControllerSettings settings;
  settings.contact_ramp_time = 0.2;
  WholeBodyController controller(robot(), settings);
  const RobotState state = standingState();
  controller.reset(state, 0.0);
  // Move the CoM over the left foot along a smooth trajectory, then release the right foot.
  const model::Model& model = controller.model();
  const Eigen::Vector3d left =
      model::framePlacement(model, controller.data(), robot().left_foot.frame).p;
  const Eigen::Vector3d start = controller.com().referencePosition();
  Eigen::Vector3d target = start;
  target.y() = left.y();
  double t = 0.0;
  for (; t < 2.0; t += 0.005) {
    Eigen::Vector3d p, v, a;
    minimumJerk(start, target, 1.5, t, p, v, a);
    controller.com().setReference(p, v, a);
    controller.tick(state, t);
    ASSERT_EQ(controller.lastStatus(), qp::Status::kOptimal) << "t " << t;
  }
  EXPECT_LT((controller.data().p_world_com - target).norm(), 1e-3);
  controller.removeContact(Foot::kRight, t);
  const double bound_rate = 1.5 * model.totalMass() * 9.81 / settings.contact_ramp_time;
  double previous = normalForce(controller, Foot::kRight);
  for (int k = 0; k < 100; ++k, t += 0.005) {
    controller.tick(state, t);
    ASSERT_EQ(controller.lastStatus(), qp::Status::kOptimal) << "t " << t;
    const double force = normalForce(controller, Foot::kRight);
    EXPECT_LE(std::abs(force - previous), bound_rate * 0.005 + 1e-6) << "t " << t;
    previous = force;
  }
  EXPECT_FALSE(controller.inContact(Foot::kRight));
  EXPECT_NEAR(normalForce(controller, Foot::kRight), 0.0, 1e-9);
  // Lift the free foot by 5 cm.
  model::SE3 lifted = controller.foot(Foot::kRight).reference();
  lifted.p.z() += 0.05;
  controller.foot(Foot::kRight).setReference(lifted);
  for (int k = 0; k < 400; ++k, t += 0.005) {
    controller.tick(state, t);
  }
  EXPECT_EQ(controller.qpFailures(), 0);
  const double z = model::framePlacement(model, controller.data(), robot().right_foot.frame).p.z();
  EXPECT_NEAR(z, 0.05, 2e-3);
  // Down again, and the contact back: a landing foot's bound rises to the weight only.
  lifted.p.z() -= 0.05;
  controller.foot(Foot::kRight).setReference(lifted);
  for (int k = 0; k < 400; ++k, t += 0.005) {
    controller.tick(state, t);
  }
  controller.addContact(Foot::kRight, t);
  // The CoM accelerates toward the left foot: the ZMP moves toward the right one (c̈ = ω² (c − z)),
  // which then asks a load faster than the ramp. The bound is reached and holds.
  const Eigen::Vector3d c0 = controller.com().referencePosition();
  const Eigen::Vector3d acceleration(0.0, 1.0, 0.0);  // m/s²
  const double landing_rate = model.totalMass() * 9.81 / settings.contact_ramp_time;
  bool reached = false;
  for (int k = 0; k < 40; ++k, t += 0.005) {
    const double s = k * 0.005;
    controller.com().setReference(c0 + 0.5 * s * s * acceleration, s * acceleration, acceleration);
    controller.tick(state, t);
    ASSERT_EQ(controller.lastStatus(), qp::Status::kOptimal) << "t " << t;
    const double force = normalForce(controller, Foot::kRight);
    EXPECT_LE(force, landing_rate * s + 1e-6) << "t " << t;
    reached = reached || (s > 0.0 && force > landing_rate * s - 1.0);
  }
  EXPECT_TRUE(reached);
}

// While a foot lands, the QP splits the load as the ZMP lies between the soles: with no torque
// about either sole's centre, the right foot takes the share (y_left − y_zmp) / (y_left − y_right)
// of the normal force (Kajita et al. 2010's distribution), y_zmp from the QP's own wrenches. The
// even split that ε_λ alone gives would load it at its ramp's bound from the first tick.
TEST(WholeBodyController, ALandingFootIsLoadedAsTheZmpMovesOntoIt) {
  ControllerSettings settings;
  settings.contact_ramp_time = 1.0;  // the whole transfer inside one ramp
  WholeBodyController controller(robot(), settings);
  const RobotState state = standingState();
  controller.reset(state, 0.0);
  const model::Model& model = controller.model();
  const double y_left =
      model::framePlacement(model, controller.data(), robot().left_foot.frame).p.y();
  const double y_right =
      model::framePlacement(model, controller.data(), robot().right_foot.frame).p.y();
  const double weight = model.totalMass() * 9.81;
  const Eigen::Vector3d middle = controller.com().referencePosition();
  Eigen::Vector3d over_left = middle;
  over_left.y() = y_left;
  double t = 0.0;
  // The CoM along a minimum-jerk path, `check` after each tick.
  auto moveCom = [&](const Eigen::Vector3d& from, const Eigen::Vector3d& to, double duration,
                     const std::function<void()>& check) {
    for (const double t0 = t; t < t0 + duration; t += 0.005) {
      Eigen::Vector3d p, v, a;
      minimumJerk(from, to, duration, t - t0, p, v, a);
      controller.com().setReference(p, v, a);
      controller.tick(state, t);
      ASSERT_EQ(controller.lastStatus(), qp::Status::kOptimal) << "t " << t;
      check();
    }
  };
  const auto nothing = [] {};
  moveCom(middle, over_left, 1.5, nothing);
  controller.removeContact(Foot::kRight, t);
  moveCom(over_left, over_left, 1.2, nothing);
  ASSERT_FALSE(controller.inContact(Foot::kRight));
  controller.addContact(Foot::kRight, t);
  t += 0.005;
  Eigen::Vector3d toward_right = over_left;  // within the ramp's bound all along
  toward_right.y() = y_left + 0.3 * (y_right - y_left);
  moveCom(over_left, toward_right, 0.8, [&] {
    const double left = normalForce(controller, Foot::kLeft);
    const double right = normalForce(controller, Foot::kRight);
    const std::optional<Eigen::Vector2d> zmp =
        contactZmp(controller.qp(), controller.model(), controller.data(), 1.0);
    ASSERT_TRUE(zmp);
    const double share = std::clamp((y_left - zmp->y()) / (y_left - y_right), 0.0, 1.0);
    EXPECT_NEAR(right, share * (left + right), 0.01 * weight) << "t " << t;
  });
}

// The impedance a Command asks of the drives: in torque mode torque_feedback_ratio of the
// module's PD gains, in position mode the gains themselves, per joint with a drive.
TEST(WholeBodyController, TheCommandCarriesTheDrivesImpedance) {
  for (const ControlMode mode : {ControlMode::kTorque, ControlMode::kPosition}) {
    ControllerSettings settings;
    settings.mode = mode;
    settings.torque_feedback_ratio = 0.07;
    WholeBodyController controller(robot(), settings);
    controller.reset(standingState(), 0.0);
    const Command& command = controller.tick(standingState(), 0.0);
    const double share = mode == ControlMode::kTorque ? 0.07 : 1.0;
    ASSERT_FALSE(robot().drives.empty());
    for (const model::JointDrive& drive : robot().drives) {
      EXPECT_DOUBLE_EQ(command.stiffness[drive.joint], share * drive.kp) << drive.joint;
      EXPECT_DOUBLE_EQ(command.damping[drive.joint], share * drive.kd) << drive.joint;
    }
  }
}

TEST(WholeBodyController, TickDoesNotAllocateAfterWarmUp) {
  WholeBodyController controller(robot(), {});
  const RobotState state = standingState();
  controller.reset(state, 0.0);
  controller.rightHand().setReference(controller.rightHand().reference());
  controller.gains(controller.rightHand()).weights.setConstant(100.0);
  for (int k = 0; k < 10; ++k) {
    controller.tick(state, k * 0.005);
  }
  const testing::AllocationCounter counter;
  for (int k = 10; k < 20; ++k) {
    controller.tick(state, k * 0.005);
  }
  controller.removeContact(Foot::kRight, 0.1);
  controller.tick(state, 0.105);
  EXPECT_EQ(counter.count(), 0U);
}

}  // namespace
}  // namespace servowalk::wbc
