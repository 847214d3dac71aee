#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <numbers>

#include "servowalk/config/load_error.hpp"
#include "servowalk/model/crba.hpp"
#include "servowalk/model/forward_kinematics.hpp"
#include "servowalk/model/robot_module.hpp"
#include "servowalk/sim/mjcf_writer.hpp"
#include "servowalk/sim/position_servo.hpp"
#include "servowalk/sim/simulation.hpp"
#include "servowalk/sim/state_bridge.hpp"

namespace servowalk::sim {
namespace {

using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

model::RobotModule loadHrp4like() {
  return model::loadRobotModule(std::string(SERVOWALK_SOURCE_DIR) + "/robots/hrp4like/module.yaml");
}

TEST(SceneTest, EveryJointHasATorqueMotorLimitedToItsTauMax) {
  const model::RobotModule module = loadHrp4like();
  const Simulation simulation(writeSceneMjcf(module, {}), "hrp4like scene");
  const mjModel* m = simulation.mujocoModel();
  ASSERT_EQ(simulation.nu(), module.model.njoints());
  for (int joint = 0; joint < module.model.njoints(); ++joint) {
    EXPECT_EQ(m->actuator_trnid[2 * joint], joint + 1);  // MuJoCo joint 0 is the free joint
    EXPECT_EQ(m->actuator_ctrlrange[2 * joint + 1], module.model.tau_max[joint]);
  }
  EXPECT_EQ(simulation.timestep(), 0.001);
  EXPECT_EQ(m->opt.integrator, mjINT_EULER);
}

// The scene's joints carry the module's armature, which the model's CRBA also adds: the
// simulated robot and the controller's model have the same inertia.
TEST(SceneTest, SceneMassMatrixIncludesTheModuleArmatureLikeOurModel) {
  const model::RobotModule module = loadHrp4like();
  const model::Model& model = module.model;
  Simulation simulation(writeSceneMjcf(module, {}), "hrp4like scene");
  const Eigen::VectorXd q = module.half_sitting;
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(model.nv);
  simulation.setState(q, v);
  RowMajorMatrix M_mujoco(model.nv, model.nv);
  mj_fullM(simulation.mujocoModel(), M_mujoco.data(), simulation.mujocoData()->qM);
  Eigen::MatrixXd T(model.nv, model.nv);
  mujocoVelocityMap(q, T);
  model::Data data(model);
  model::forwardKinematics(model, data, q, v);
  model::crba(model, data);
  EXPECT_GT(model.armature.tail(model.njoints()).minCoeff(), 0.0);
  EXPECT_LT((T.transpose() * M_mujoco * T - data.M).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(SceneTest, HeadCameraHasTheModulesVerticalFieldOfView) {
  const model::RobotModule module = loadHrp4like();
  const Simulation simulation(writeSceneMjcf(module, {}), "hrp4like scene");
  const mjModel* m = simulation.mujocoModel();
  const int camera = mj_name2id(m, mjOBJ_CAMERA, kHeadCameraName);
  ASSERT_GE(camera, 0);
  const double aspect = static_cast<double>(module.camera.height) / module.camera.width;
  const double fovy_deg =
      2.0 * std::atan(std::tan(module.camera.hfov / 2.0) * aspect) * 180.0 / std::numbers::pi;
  EXPECT_NEAR(m->cam_fovy[camera], fovy_deg, 1e-9);
  EXPECT_EQ(m->vis.global.offwidth, 640);
}

TEST(SceneTest, OptionsChooseTimestepAndIntegrator) {
  const model::RobotModule module = loadHrp4like();
  SceneOptions options;
  options.timestep = 0.0005;
  options.integrator = Integrator::kImplicit;
  const Simulation simulation(writeSceneMjcf(module, options), "hrp4like scene");
  EXPECT_EQ(simulation.timestep(), 0.0005);
  EXPECT_EQ(simulation.mujocoModel()->opt.integrator, mjINT_IMPLICIT);
}

TEST(SceneTest, SceneMuJoCoRejectsIsALoadErrorNamingTheScene) {
  try {
    const Simulation simulation("<mujoco><worldbody><bogus/></worldbody></mujoco>", "x.xml");
    FAIL() << "no error";
  } catch (const config::LoadError& error) {
    const std::string message = error.what();
    EXPECT_EQ(message.rfind("x.xml: ", 0), 0U) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(PositionServoTest, TorqueIsPdSaturatedAtTauMax) {
  const model::RobotModule module = loadHrp4like();
  const PositionServo servo(module);
  const int n = module.model.njoints();
  Eigen::VectorXd q_ref = Eigen::VectorXd::Zero(n);
  q_ref[0] = 0.001;
  q_ref[1] = 10.0;
  Eigen::VectorXd demanded(n), applied(n);
  servo.torque(Eigen::VectorXd::Zero(n), Eigen::VectorXd::Ones(n), q_ref, Eigen::VectorXd::Zero(n),
               demanded, applied);
  EXPECT_DOUBLE_EQ(demanded[0], servo.kp()[0] * 0.001 - servo.kd()[0]);
  EXPECT_DOUBLE_EQ(applied[0], demanded[0]);
  EXPECT_GT(demanded[1], servo.tauMax()[1]);
  EXPECT_DOUBLE_EQ(applied[1], servo.tauMax()[1]);
}

TEST(PositionServoTest, ExplicitPdStabilityNeedsEnoughJointInertia) {
  const model::RobotModule module = loadHrp4like();
  const PositionServo servo(module);
  const double h = 0.001;
  const Eigen::VectorXd needed = h * servo.kd() / 2.0 + h * h * servo.kp() / 4.0;
  EXPECT_FALSE(servo.firstUnstableJoint(2.0 * needed, h).has_value());
  Eigen::VectorXd inertia = 2.0 * needed;
  inertia[5] = 0.5 * needed[5];
  EXPECT_EQ(servo.firstUnstableJoint(inertia, h), 5);
}

}  // namespace
}  // namespace servowalk::sim
