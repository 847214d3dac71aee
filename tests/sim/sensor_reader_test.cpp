// The robot module's sensors as MuJoCo simulates them, against the simulator's own state: the
// encoders and the IMU read the state the last step started from, and the feet's force/torque
// sensors, with the feet's weight, carry what the floor's contacts push.
#include "servowalk/sim/sensor_reader.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "servowalk/model/forward_kinematics.hpp"
#include "servowalk/model/frames.hpp"
#include "servowalk/model/standing_pose.hpp"
#include "servowalk/sim/foot_contacts.hpp"
#include "servowalk/sim/mjcf_writer.hpp"
#include "servowalk/sim/position_control.hpp"
#include "shipped_robots.hpp"

namespace servowalk::sim {
namespace {

struct Standing {
  explicit Standing(const std::string& module_file)
      : module(model::loadRobotModule(std::string(SERVOWALK_SOURCE_DIR) + "/" + module_file)),
        simulation(writeSceneMjcf(module, {}), "scene"),
        control(module),
        reader(simulation, module),
        readings(reader.makeReadings()),
        q(model::halfSittingOnFloor(module)),
        v(Eigen::VectorXd::Zero(module.model.nv)) {
    simulation.setState(q, v);
  }
  // Holds half-sitting for `steps` physics steps, then takes one more from (q, v).
  void holdThenStep(int steps) {
    const int n = module.model.njoints();
    const Eigen::VectorXd q_ref = model::halfSittingOnFloor(module).tail(n);
    ASSERT_EQ(control.hold(simulation, q_ref, Eigen::VectorXd::Zero(n), steps).status,
              StepStatus::kOk);
    simulation.state(q, v);
    ASSERT_EQ(control.hold(simulation, q_ref, Eigen::VectorXd::Zero(n), 1).status, StepStatus::kOk);
    reader.read(simulation, readings);
  }

  model::RobotModule module;
  Simulation simulation;
  PositionControl control;
  SensorReader reader;
  wbc::SensorReadings readings;
  Eigen::VectorXd q;  // the state the last step started from
  Eigen::VectorXd v;
};

class SensorReaderTest : public ::testing::TestWithParam<std::string> {};

TEST_P(SensorReaderTest, EncodersAndImuReadTheStateTheLastStepStartedFrom) {
  Standing scene(GetParam());
  scene.holdThenStep(300);
  const model::Model& model = scene.module.model;
  const wbc::SensorReadings& r = scene.readings;
  EXPECT_DOUBLE_EQ(r.stamp, scene.simulation.time() - scene.simulation.timestep());
  EXPECT_LT((r.joint_positions - scene.q.tail(model.njoints())).norm(), 1e-12);
  EXPECT_LT((r.joint_velocities - scene.v.tail(model.njoints())).norm(), 1e-12);
  model::Data data(model);
  model::forwardKinematics(model, data, scene.q, scene.v);
  const model::SE3 X_world_imu = model::framePlacement(model, data, scene.module.sensors.imu);
  EXPECT_LT(
      Eigen::AngleAxisd(r.imu.orientation.toRotationMatrix().transpose() * X_world_imu.R).angle(),
      1e-9);
  const model::Vector6d v_imu =
      model::frameVelocity(model, data, scene.module.sensors.imu, model::Reference::kLocal);
  EXPECT_LT((r.imu.angular_velocity - v_imu.tail<3>()).norm(), 1e-9);
  // Nearly at rest: the specific force is gravity's opposite, in the IMU's axes.
  const Eigen::Vector3d up = X_world_imu.R.transpose() * -model.gravity;
  EXPECT_LT((r.imu.linear_acceleration - up).norm(), 0.05 * up.norm());
  const BaseTruth truth = scene.reader.truth(scene.simulation);
  EXPECT_LT((truth.p_world_base - scene.q.head<3>()).norm(), 1e-12);
  EXPECT_LT(truth.quat_world_base.angularDistance(Eigen::Quaterniond(scene.q.segment<4>(3))), 1e-9);
}

// Standing still, each foot is in equilibrium: the floor's push on it (MuJoCo's contact forces)
// balances the leg's push (the sensor) and the foot's weight.
TEST_P(SensorReaderTest, EachFootsSensorAndWeightBalanceTheFloor) {
  Standing scene(GetParam());
  scene.holdThenStep(1000);
  const model::Model& model = scene.module.model;
  const FootContactSensor contacts(scene.simulation,
                                   model.frames[scene.module.left_foot.frame].body,
                                   model.frames[scene.module.right_foot.frame].body);
  const FloorContacts floor = contacts.measure(scene.simulation);
  model::Data data(model);
  model::forwardKinematics(model, data, scene.q, scene.v);
  double total = 0.0;
  for (int side = 0; side < 2; ++side) {
    const int frame = scene.module.sensors.force_torque[side];
    const Eigen::Matrix3d& R_world_sensor = model::framePlacement(model, data, frame).R;
    const Eigen::Vector3d f_leg_world =
        R_world_sensor * scene.readings.foot_wrenches[side].head<3>();
    const double foot_weight = model.inertias[model.frames[frame].body].mass * -model.gravity.z();
    const FootContact& foot = side == 0 ? floor.left : floor.right;
    const Eigen::Vector3d balance =
        foot.force_world + f_leg_world + model.gravity / -model.gravity.z() * foot_weight;
    EXPECT_LT(balance.norm(), 0.01 * foot.normalForce() + 0.5) << "side " << side;
    EXPECT_LT(f_leg_world.z(), 0.0) << "the leg pushes its foot down";
    total += foot.normalForce();
  }
  EXPECT_NEAR(total, model.totalMass() * -model.gravity.z(), 0.02 * total);
}

INSTANTIATE_TEST_SUITE_P(Robots, SensorReaderTest,
                         ::testing::Values("robots/hrp4like/module.yaml",
                                           "robots/biped12/module.yaml"));

TEST(SensorReader, ASceneWithoutTheSensorsIsAnError) {
  const model::RobotModule& module = servowalk::testing::hrp4like();
  const Simulation oracle(writeOracleMjcf(module.model), "oracle");
  EXPECT_THROW(SensorReader(oracle, module), std::invalid_argument);
}

}  // namespace
}  // namespace servowalk::sim
