// The rigid-body algorithms of the model layer against MuJoCo: the same robot, written as an oracle
// scene (no armature, damping, actuators or contacts), must give the same mass matrix, nonlinear
// effects, frame Jacobians, CoM and CoM Jacobian at random states. A mimic joint is a MuJoCo
// joint of its own, so MuJoCo's quantities are mapped to our dofs by qvel = T v, whose rows of a
// mimic joint are its multiplier times its leader's.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <random>
#include <string>

#include "servowalk/model/center_of_mass.hpp"
#include "servowalk/model/configuration.hpp"
#include "servowalk/model/crba.hpp"
#include "servowalk/model/forward_kinematics.hpp"
#include "servowalk/model/frames.hpp"
#include "servowalk/model/rnea.hpp"
#include "servowalk/model/urdf_loader.hpp"
#include "servowalk/sim/mjcf_writer.hpp"
#include "servowalk/sim/simulation.hpp"
#include "servowalk/sim/state_bridge.hpp"

namespace servowalk::sim {
namespace {

using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

constexpr unsigned kSeed = 20240611;
constexpr int kSamples = 20;
// Both sides compute the same quantities in double precision by different recursions; they
// agree to round-off. 1e-8 is far above round-off and far below any modelling error.
constexpr double kRelativeTolerance = 1e-8;

// max |ours - mujoco| / max |mujoco|: the error relative to the quantity's own scale.
double relativeError(const Eigen::MatrixXd& ours, const Eigen::MatrixXd& mujoco) {
  const double scale = mujoco.cwiseAbs().maxCoeff();
  return (ours - mujoco).cwiseAbs().maxCoeff() / (scale > 0.0 ? scale : 1.0);
}

// One robot in both worlds, put in the same random state sample after sample.
class OracleTest : public ::testing::TestWithParam<std::string> {
 protected:
  OracleTest()
      : model_(model::loadUrdf(std::string(SERVOWALK_SOURCE_DIR) + "/" + GetParam())),
        data_(model_),
        simulation_(writeOracleMjcf(model_), "oracle scene of " + GetParam()),
        rng_(kSeed),
        T_base_(model_.nv, model_.nv) {}

  // Draws the next state, sets it on both sides and runs both sides' algorithms.
  void nextSample(int sample) {
    std::normal_distribution<double> normal(0.0, 1.0);
    q_ = model::randomConfiguration(model_, rng_);
    v_ = Eigen::VectorXd::NullaryExpr(model_.nv, [&] { return normal(rng_); });
    simulation_.setState(q_, v_);  // runs mj_forward: kinematics, CRB, RNE, subtree CoM
    mujocoVelocityMap(q_, T_base_);
    T_ = mimicMap() * T_base_;
    model::forwardKinematics(model_, data_, q_, v_);
    model::crba(model_, data_);
    model::nonLinearEffects(model_, data_);
    model::centerOfMass(model_, data_);
    trace_ = "robot " + GetParam() + ", seed " + std::to_string(kSeed) + ", sample " +
             std::to_string(sample);
  }

  int mujocoNv() const { return simulation_.mujocoModel()->nv; }

  // G (MuJoCo's nv x our nv): MuJoCo's dof of body i's joint moves at multiplier_i v[idx_v[i]].
  Eigen::MatrixXd mimicMap() const {
    const mjModel* m = simulation_.mujocoModel();
    Eigen::MatrixXd G = Eigen::MatrixXd::Zero(m->nv, model_.nv);
    G.topLeftCorner<6, 6>().setIdentity();
    for (int body = 1; body < model_.nbodies; ++body) {
      const int dof = m->jnt_dofadr[m->body_jntadr[body + 1]];
      G(dof, model_.idx_v[body]) = model_.mimic_multiplier[body];
    }
    return G;
  }

  Eigen::MatrixXd mujocoMassMatrix() const {
    RowMajorMatrix M(mujocoNv(), mujocoNv());
    mj_fullM(simulation_.mujocoModel(), M.data(), simulation_.mujocoData()->qM);
    return M;
  }

  // J = [jacp; jacr] of the point p_world_point fixed to our body `body`, MuJoCo's coordinates.
  Eigen::MatrixXd mujocoPointJacobian(const Eigen::Vector3d& p_world_point, int body) const {
    RowMajorMatrix J(6, mujocoNv());
    mj_jac(simulation_.mujocoModel(), simulation_.mujocoData(), J.data(), J.data() + 3 * mujocoNv(),
           p_world_point.data(), body + 1);
    return J;
  }

  model::Model model_;
  model::Data data_;
  Simulation simulation_;
  std::mt19937 rng_;
  Eigen::VectorXd q_;
  Eigen::VectorXd v_;
  Eigen::MatrixXd T_base_;  // the free flyer's part of T
  Eigen::MatrixXd T_;       // qvel = T v
  std::string trace_;
};

TEST_P(OracleTest, MassMatrixMatchesMuJoCoOnRandomStates) {
  for (int sample = 0; sample < kSamples; ++sample) {
    nextSample(sample);
    SCOPED_TRACE(trace_);
    const Eigen::MatrixXd M_mujoco = T_.transpose() * mujocoMassMatrix() * T_;
    EXPECT_LT(relativeError(data_.M, M_mujoco), kRelativeTolerance);
  }
}

// With qvel = T v, MuJoCo's q̈ = T v̇ + Ṫ v; projecting M_mj q̈ + h_mj = τ_mj by Tᵀ gives
// h = Tᵀ (h_mj + M_mj Ṫ v), where Ṫ v = [Ṙ v_base; 0] = [R (ω_base x v_base); 0].
TEST_P(OracleTest, NonlinearEffectsMatchMuJoCoOnRandomStates) {
  for (int sample = 0; sample < kSamples; ++sample) {
    nextSample(sample);
    SCOPED_TRACE(trace_);
    const mjData* d = simulation_.mujocoData();
    Eigen::VectorXd Tdot_v = Eigen::VectorXd::Zero(mujocoNv());
    Tdot_v.head<3>() = T_.topLeftCorner<3, 3>() * v_.segment<3>(3).cross(v_.head<3>());
    const Eigen::VectorXd h_mujoco =
        T_.transpose() *
        (Eigen::Map<const Eigen::VectorXd>(d->qfrc_bias, mujocoNv()) + mujocoMassMatrix() * Tdot_v);
    EXPECT_LT(relativeError(data_.nle, h_mujoco), kRelativeTolerance);
  }
}

TEST_P(OracleTest, FrameJacobiansMatchMuJoCoOnRandomStates) {
  model::Matrix6Xd J_world(6, model_.nv);
  model::Matrix6Xd J_local(6, model_.nv);
  for (int sample = 0; sample < kSamples; ++sample) {
    nextSample(sample);
    for (int frame = 0; frame < static_cast<int>(model_.frames.size()); ++frame) {
      SCOPED_TRACE(trace_ + ", frame " + model_.frames[frame].name);
      const model::SE3 X_world_frame = model::framePlacement(model_, data_, frame);
      const Eigen::MatrixXd J_mujoco =
          mujocoPointJacobian(X_world_frame.p, model_.frames[frame].body) * T_;
      model::frameJacobian(model_, data_, frame, model::Reference::kLocalWorldAligned, J_world);
      EXPECT_LT(relativeError(J_world, J_mujoco), kRelativeTolerance);

      Eigen::MatrixXd J_mujoco_local(6, model_.nv);
      J_mujoco_local.topRows<3>() = X_world_frame.R.transpose() * J_mujoco.topRows<3>();
      J_mujoco_local.bottomRows<3>() = X_world_frame.R.transpose() * J_mujoco.bottomRows<3>();
      model::frameJacobian(model_, data_, frame, model::Reference::kLocal, J_local);
      EXPECT_LT(relativeError(J_local, J_mujoco_local), kRelativeTolerance);
    }
  }
}

TEST_P(OracleTest, CenterOfMassMatchesMuJoCoOnRandomStates) {
  for (int sample = 0; sample < kSamples; ++sample) {
    nextSample(sample);
    SCOPED_TRACE(trace_);
    // subtree_com of MuJoCo's body 1, the robot's root.
    const Eigen::Vector3d p_world_com_mujoco(simulation_.mujocoData()->subtree_com + 3);
    EXPECT_LT(relativeError(data_.p_world_com, p_world_com_mujoco), kRelativeTolerance);
  }
}

TEST_P(OracleTest, CenterOfMassJacobianMatchesMuJoCoOnRandomStates) {
  for (int sample = 0; sample < kSamples; ++sample) {
    nextSample(sample);
    SCOPED_TRACE(trace_);
    RowMajorMatrix J_com(3, mujocoNv());
    mj_jacSubtreeCom(simulation_.mujocoModel(), simulation_.mujocoData(), J_com.data(), 1);
    EXPECT_LT(relativeError(data_.J_com, J_com * T_), kRelativeTolerance);
  }
}

TEST_P(OracleTest, OracleSceneHasOurBodiesInOurOrderWithOurMass) {
  const mjModel* m = simulation_.mujocoModel();
  ASSERT_EQ(m->nbody, model_.nbodies + 1);
  ASSERT_EQ(simulation_.nq(), model_.nq);
  ASSERT_EQ(simulation_.nv(), model_.nv);
  ASSERT_EQ(m->nv, 6 + model_.nbodies - 1);  // one MuJoCo joint per body, mimic ones included
  EXPECT_EQ(m->nu, 0);
  for (int body = 0; body < model_.nbodies; ++body) {
    EXPECT_EQ(mj_id2name(m, mjOBJ_BODY, body + 1), model_.body_names[body]);
  }
  EXPECT_NEAR(m->body_subtreemass[1], model_.totalMass(), 1e-12 * model_.totalMass());
}

// The scene's joint equalities make MuJoCo's mimic joints follow their leaders while the robot
// falls and its joints swing: q_mimic = offset + multiplier · q_leader, a mimic of a mimic
// through its composed multiplier and offset.
TEST(MimicScene, MuJoCoKeepsMimicJointsOnTheirLeaders) {
  const model::Model model =
      model::loadUrdf(std::string(SERVOWALK_SOURCE_DIR) + "/tests/sim/data/mimic_gripper.urdf");
  Simulation simulation(writeOracleMjcf(model), "mimic scene");
  ASSERT_EQ(simulation.nv(), model.nv);
  Eigen::VectorXd q = model::neutralConfiguration(model);
  Eigen::VectorXd v = Eigen::VectorXd::Zero(model.nv);
  v.tail(model.njoints()).setConstant(1.0);
  simulation.setState(q, v);
  const mjModel* m = simulation.mujocoModel();
  const mjData* d = simulation.mujocoData();
  const auto qpos = [&](int body) { return d->qpos[m->jnt_qposadr[m->body_jntadr[body + 1]]]; };
  double worst = 0.0;
  for (int step = 0; step < 500; ++step) {
    ASSERT_EQ(simulation.step(Eigen::VectorXd::Zero(0)), StepStatus::kOk);
    for (int body = 1; body < model.nbodies; ++body) {
      const int leader = model.mimic_leader[body];
      if (leader >= 0) {
        worst = std::max(worst, std::abs(qpos(body) - model.mimic_offset[body] -
                                         model.mimic_multiplier[body] * qpos(leader)));
      }
    }
  }
  // MuJoCo's soft constraint (default solref: 0.02 s time constant) lets it lag a little.
  EXPECT_LT(worst, 2e-3);
  simulation.state(q, v);
  EXPECT_TRUE(q.allFinite());
}

INSTANTIATE_TEST_SUITE_P(Robots, OracleTest,
                         ::testing::Values("robots/hrp4like/hrp4like.urdf",
                                           "robots/biped12/biped12.urdf",
                                           "tests/sim/data/tiny.urdf",
                                           "tests/sim/data/mimic_gripper.urdf"),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           const std::string& path = info.param;
                           const std::size_t slash = path.find_last_of('/');
                           return path.substr(slash + 1, path.find('.', slash) - slash - 1);
                         });

}  // namespace
}  // namespace servowalk::sim
