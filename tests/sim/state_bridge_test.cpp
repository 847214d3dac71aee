#include "servowalk/sim/state_bridge.hpp"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <random>

#include "servowalk/model/configuration.hpp"
#include "servowalk/model/urdf_loader.hpp"
#include "servowalk/sim/mjcf_writer.hpp"
#include "servowalk/sim/simulation.hpp"

namespace servowalk::sim {
namespace {

constexpr unsigned kSeed = 7;
constexpr double kRoundOff = 1e-12;  // a few rotations of unit-size vectors

class StateBridgeTest : public ::testing::Test {
 protected:
  StateBridgeTest()
      : model_(model::loadUrdf(std::string(SERVOWALK_SOURCE_DIR) + "/tests/sim/data/tiny.urdf")),
        rng_(kSeed) {}

  void drawState() {
    std::normal_distribution<double> normal(0.0, 1.0);
    q_ = model::randomConfiguration(model_, rng_);
    v_ = Eigen::VectorXd::NullaryExpr(model_.nv, [&] { return normal(rng_); });
  }

  model::Model model_;
  std::mt19937 rng_;
  Eigen::VectorXd q_;
  Eigen::VectorXd v_;
};

TEST_F(StateBridgeTest, RoundTripThroughMuJoCoLayoutReturnsTheState) {
  SCOPED_TRACE("seed " + std::to_string(kSeed));
  Eigen::VectorXd qpos(model_.nq), qvel(model_.nv), q(model_.nq), v(model_.nv);
  for (int sample = 0; sample < 10; ++sample) {
    drawState();
    toMujocoState(q_, v_, qpos, qvel);
    fromMujocoState(qpos, qvel, q, v);
    EXPECT_LT((q - q_).cwiseAbs().maxCoeff(), kRoundOff);
    EXPECT_LT((v - v_).cwiseAbs().maxCoeff(), kRoundOff);
  }
}

TEST_F(StateBridgeTest, VelocityMapGivesMuJoCosQvel) {
  SCOPED_TRACE("seed " + std::to_string(kSeed));
  Eigen::VectorXd qpos(model_.nq), qvel(model_.nv);
  Eigen::MatrixXd T(model_.nv, model_.nv);
  drawState();
  toMujocoState(q_, v_, qpos, qvel);
  mujocoVelocityMap(q_, T);
  EXPECT_LT((T * v_ - qvel).cwiseAbs().maxCoeff(), kRoundOff);
}

// Checks the convention against MuJoCo itself, not against the bridge's own inverse: the base
// body's pose and its body-frame twist as MuJoCo computes them are our q and v.
TEST_F(StateBridgeTest, MuJoCoSeesTheBasePoseAndBodyTwistWeSet) {
  SCOPED_TRACE("seed " + std::to_string(kSeed));
  Simulation simulation(writeOracleMjcf(model_), "oracle scene");
  for (int sample = 0; sample < 5; ++sample) {
    drawState();
    simulation.setState(q_, v_);
    const mjData* d = simulation.mujocoData();
    EXPECT_LT((Eigen::Map<const Eigen::Vector3d>(d->xpos + 3) - q_.head<3>()).norm(), kRoundOff);
    const Eigen::Quaterniond quat_mujoco(d->xquat[4], d->xquat[5], d->xquat[6], d->xquat[7]);
    const Eigen::Quaterniond quat_ours(q_.segment<4>(3));
    EXPECT_NEAR(std::abs(quat_mujoco.dot(quat_ours)), 1.0, kRoundOff);
    mjtNum twist_local[6];  // [angular; linear] at the body origin, body axes
    // mjOBJ_XBODY is the body frame; mjOBJ_BODY would be its inertial frame.
    mj_objectVelocity(simulation.mujocoModel(), d, mjOBJ_XBODY, 1, twist_local, 1);
    EXPECT_LT((Eigen::Map<const Eigen::Vector3d>(twist_local + 3) - v_.head<3>()).norm(),
              kRoundOff);
    EXPECT_LT((Eigen::Map<const Eigen::Vector3d>(twist_local) - v_.segment<3>(3)).norm(),
              kRoundOff);
    Eigen::VectorXd q(model_.nq), v(model_.nv);
    simulation.state(q, v);
    EXPECT_LT((v - v_).cwiseAbs().maxCoeff(), kRoundOff);
    EXPECT_LT((q.tail(model_.njoints()) - q_.tail(model_.njoints())).cwiseAbs().maxCoeff(),
              kRoundOff);
  }
}

}  // namespace
}  // namespace servowalk::sim
