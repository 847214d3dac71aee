// Outcomes of standing still in the simulator: the floor carries the robot's weight, the ZMP
// measured from the contact forces sits under the CoM, and nothing but the feet touches the floor.
#include <gtest/gtest.h>

#include "allocation_counter.hpp"
#include "servowalk/model/center_of_mass.hpp"
#include "servowalk/model/forward_kinematics.hpp"
#include "servowalk/model/robot_module.hpp"
#include "servowalk/sim/foot_contacts.hpp"
#include "servowalk/sim/mjcf_writer.hpp"
#include "servowalk/sim/position_control.hpp"
#include "servowalk/sim/simulation.hpp"
#include "servowalk/sim/standing_pose.hpp"

namespace servowalk::sim {
namespace {

class StandingContactTest : public ::testing::TestWithParam<std::string> {};

TEST_P(StandingContactTest, FloorCarriesTheWeightWithTheZmpUnderTheCom) {
  const model::RobotModule module =
      model::loadRobotModule(std::string(SERVOWALK_SOURCE_DIR) + "/" + GetParam());
  const model::Model& model = module.model;
  Simulation simulation(writeSceneMjcf(module, {}), "scene");
  PositionControl control(module);
  const Eigen::VectorXd q0 = halfSittingOnFloor(module);
  simulation.setState(q0, Eigen::VectorXd::Zero(model.nv));
  const FootContactSensor sensor(simulation, model.frames[module.left_foot.frame].body,
                                 model.frames[module.right_foot.frame].body);
  const int n = model.njoints();
  const HoldResult held = control.hold(simulation, q0.tail(n), Eigen::VectorXd::Zero(n), 1000);
  ASSERT_EQ(held.status, StepStatus::kOk);  // 1 s
  EXPECT_LT(held.max_torque_ratio, 1.0);
  const FloorContacts contacts = sensor.measure(simulation);
  const double weight = model.totalMass() * -model.gravity.z();
  // Standing still: the vertical force balances the weight up to the robot's residual sway.
  EXPECT_NEAR(contacts.total_normal_force, weight, 0.02 * weight);
  EXPECT_GT(contacts.left.normalForce(), 0.25 * weight);
  EXPECT_GT(contacts.right.normalForce(), 0.25 * weight);
  EXPECT_EQ(contacts.other_contacts, 0);
  ASSERT_TRUE(contacts.zmp_valid);
  Eigen::VectorXd q(model.nq), v(model.nv);
  simulation.state(q, v);
  model::Data data(model);
  model::forwardKinematics(model, data, q, v);
  model::centerOfMass(model, data);
  // Quasi-static: the ZMP is the CoM's ground projection up to its acceleration's share.
  EXPECT_LT((contacts.p_world_zmp - data.p_world_com.head<2>()).norm(), 0.01);
}

// The simulator's side of a tick (state read, servo torques, physics step, contact sensing)
// runs inside the control loop, so it must not allocate once built.
TEST(SimulationLoopTest, HoldingTargetsAndSensingContactsDoNotAllocate) {
  const model::RobotModule module =
      model::loadRobotModule(std::string(SERVOWALK_SOURCE_DIR) + "/robots/hrp4like/module.yaml");
  const model::Model& model = module.model;
  Simulation simulation(writeSceneMjcf(module, {}), "scene");
  PositionControl control(module);
  const Eigen::VectorXd q0 = halfSittingOnFloor(module);
  simulation.setState(q0, Eigen::VectorXd::Zero(model.nv));
  const FootContactSensor sensor(simulation, model.frames[module.left_foot.frame].body,
                                 model.frames[module.right_foot.frame].body);
  const int n = model.njoints();
  const Eigen::VectorXd v_ref = Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd q_ref = q0.tail(n);
  Eigen::VectorXd q(model.nq), v(model.nv);
  double total_normal_force = 0.0;
  const testing::AllocationCounter allocations;
  for (int tick = 0; tick < 20; ++tick) {
    simulation.state(q, v);
    (void)control.hold(simulation, q_ref, v_ref, 5);
    total_normal_force += sensor.measure(simulation).total_normal_force;
  }
  EXPECT_EQ(allocations.count(), 0U);
  EXPECT_GT(total_normal_force, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Robots, StandingContactTest,
                         ::testing::Values("robots/hrp4like/module.yaml",
                                           "robots/biped12/module.yaml"),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param.substr(7, info.param.find('/', 7) - 7);
                         });

}  // namespace
}  // namespace servowalk::sim
