// Outcomes of standing still in the simulator: the floor carries the robot's weight, the ZMP
// measured from the contact forces sits under the CoM, and nothing but the feet touches the floor.
#include <gtest/gtest.h>

#include "allocation_counter.hpp"
#include "servowalk/model/center_of_mass.hpp"
#include "servowalk/model/forward_kinematics.hpp"
#include "servowalk/model/robot_module.hpp"
#include "servowalk/model/standing_pose.hpp"
#include "servowalk/sim/foot_contacts.hpp"
#include "servowalk/sim/mjcf_writer.hpp"
#include "servowalk/sim/position_control.hpp"
#include "servowalk/sim/simulation.hpp"
#include "servowalk/sim/torque_control.hpp"

namespace servowalk::sim {
namespace {

// A robot module's robot set in half-sitting on the floor of a scene built with `options`,
// with its servos and its floor-contact sensor.
struct StandingScene {
  explicit StandingScene(const std::string& module_file, const SceneOptions& options = {})
      : module(model::loadRobotModule(std::string(SERVOWALK_SOURCE_DIR) + "/" + module_file)),
        simulation(writeSceneMjcf(module, options), "scene"),
        control(module),
        q0(model::halfSittingOnFloor(module)),
        sensor(simulation, module.model.frames[module.left_foot.frame].body,
               module.model.frames[module.right_foot.frame].body) {
    simulation.setState(q0, Eigen::VectorXd::Zero(module.model.nv));
  }

  model::RobotModule module;
  Simulation simulation;
  PositionControl control;
  Eigen::VectorXd q0;
  FootContactSensor sensor;
};

class StandingContactTest : public ::testing::TestWithParam<std::string> {};

TEST_P(StandingContactTest, FloorCarriesTheWeightWithTheZmpUnderTheCom) {
  StandingScene scene(GetParam());
  const model::Model& model = scene.module.model;
  const int n = model.njoints();
  const HoldResult held =
      scene.control.hold(scene.simulation, scene.q0.tail(n), Eigen::VectorXd::Zero(n), 1000);
  ASSERT_EQ(held.status, StepStatus::kOk);  // 1 s
  EXPECT_LT(held.max_torque_ratio, 1.0);
  const FloorContacts contacts = scene.sensor.measure(scene.simulation);
  const double weight = model.totalMass() * -model.gravity.z();
  // Standing still: the vertical force balances the weight up to the robot's residual sway.
  EXPECT_NEAR(contacts.total_normal_force, weight, 0.02 * weight);
  EXPECT_GT(contacts.left.normalForce(), 0.25 * weight);
  EXPECT_GT(contacts.right.normalForce(), 0.25 * weight);
  EXPECT_EQ(contacts.other_contacts, 0);
  ASSERT_TRUE(contacts.zmp_valid);
  Eigen::VectorXd q(model.nq), v(model.nv);
  scene.simulation.state(q, v);
  model::Data data(model);
  model::forwardKinematics(model, data, q, v);
  model::centerOfMass(model, data);
  // Quasi-static: the ZMP is the CoM's ground projection up to its acceleration's share.
  EXPECT_LT((contacts.p_world_zmp - data.p_world_com.head<2>()).norm(), 0.01);
}

// The simulator's side of a tick (state read, servo torques, physics step, contact sensing)
// runs inside the control loop, so it must not allocate once built, whichever geoms meet the
// floor in MuJoCo.
TEST(SimulationLoopTest, HoldingTargetsAndSensingContactsDoNotAllocate) {
  for (const FloorCollision collision : {FloorCollision::kAllGeoms, FloorCollision::kFeetOnly}) {
    SceneOptions options;
    options.floor_collision = collision;
    StandingScene scene("robots/hrp4like/module.yaml", options);
    const model::Model& model = scene.module.model;
    const int n = model.njoints();
    const Eigen::VectorXd v_ref = Eigen::VectorXd::Zero(n);
    const Eigen::VectorXd q_ref = scene.q0.tail(n);
    Eigen::VectorXd q(model.nq), v(model.nv);
    double total_normal_force = 0.0;
    const testing::AllocationCounter allocations;
    for (int tick = 0; tick < 20; ++tick) {
      scene.simulation.state(q, v);
      (void)scene.control.hold(scene.simulation, q_ref, v_ref, 5);
      total_normal_force += scene.sensor.measure(scene.simulation).total_normal_force;
    }
    EXPECT_EQ(allocations.count(), 0U);
    EXPECT_GT(total_normal_force, 0.0);
  }
}

// A torque drive runs its impedance before every physics step, as a position servo runs its PD:
// with the servo's gains and the same feed-forward, τ_ff + kp (q_ref − q) + kd (q̇_ref − q̇) is
// the servo's kp (q_ref + τ_ff / kp − q) + kd (q̇_ref − q̇), so both drive the robot along the same
// path. A drive that held its first step's torque over the period would not.
TEST(TorqueControlTest, RunsItsImpedanceAtEveryPhysicsStep) {
  StandingScene position("robots/hrp4like/module.yaml");
  StandingScene torque("robots/hrp4like/module.yaml");
  const model::Model& model = position.module.model;
  const int n = model.njoints();
  TorqueControl drive(torque.module);
  const Eigen::VectorXd q_ref = position.q0.tail(n);
  const Eigen::VectorXd v_ref = Eigen::VectorXd::Constant(n, 0.01);
  const Eigen::VectorXd tau = Eigen::VectorXd::LinSpaced(n, -2.0, 2.0);
  const Eigen::VectorXd& kp = position.control.servo().kp();
  const Eigen::VectorXd& kd = position.control.servo().kd();
  Eigen::VectorXd tau_first_tick;
  for (int tick = 0; tick < 40; ++tick) {
    ASSERT_EQ(position.control.hold(position.simulation, q_ref, v_ref, tau, 5).status,
              StepStatus::kOk);
    ASSERT_EQ(drive.hold(torque.simulation, {tau, q_ref, v_ref, kp, kd}, 5).status,
              StepStatus::kOk);
    if (tick == 0) {
      tau_first_tick = drive.firstStepTorque();
    }
  }
  Eigen::VectorXd q_position(model.nq), v_position(model.nv), q_torque(model.nq),
      v_torque(model.nv);
  position.simulation.state(q_position, v_position);
  torque.simulation.state(q_torque, v_torque);
  EXPECT_LT((q_position - q_torque).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((v_position - v_torque).cwiseAbs().maxCoeff(), 1e-7);
  EXPECT_LT((drive.firstStepTorque() - position.control.firstStepTorque()).cwiseAbs().maxCoeff(),
            1e-6);
  // The robot moved (the test is not of a robot at rest): the impedance's torque changed.
  EXPECT_GT((drive.firstStepTorque() - tau_first_tick).cwiseAbs().maxCoeff(), 1.0);
  // Allocation-free, as the control loop needs.
  const testing::AllocationCounter allocations;
  (void)drive.hold(torque.simulation, {tau, q_ref, v_ref, kp, kd}, 5);
  EXPECT_EQ(allocations.count(), 0U);
}

INSTANTIATE_TEST_SUITE_P(Robots, StandingContactTest,
                         ::testing::Values("robots/hrp4like/module.yaml",
                                           "robots/biped12/module.yaml"),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param.substr(7, info.param.find('/', 7) - 7);
                         });

}  // namespace
}  // namespace servowalk::sim
