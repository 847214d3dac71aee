// Every Jacobian and J̇q̇ of the model layer against central finite differences of the
// kinematics along q ⊕ t v (constant body-frame velocity), on the shipped robots and on random
// trees with non-aligned axes, prismatic and fused fixed joints.
#include <gtest/gtest.h>

#include "servowalk/model/center_of_mass.hpp"
#include "servowalk/model/configuration.hpp"
#include "servowalk/model/forward_kinematics.hpp"
#include "servowalk/model/frames.hpp"
#include "test_models.hpp"

namespace servowalk::model {
namespace {

// Central differences with this step have truncation error ~1e-12 and round-off ~1e-10 on
// these quantities, so agreement to 1e-6 leaves a wide margin yet catches any wrong term.
constexpr double kStep = 1e-6;
constexpr double kTolerance = 1e-6;

// The frame's velocity (in `reference`) estimated from its placements at q ⊖ εv and q ⊕ εv.
Vector6d velocityByDifferences(const Model& model, Data& data, int frame, Reference reference,
                               const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.nv);
  forwardKinematics(model, data, testing::stepped(model, q, v, kStep), zero);
  const SE3 plus = framePlacement(model, data, frame);
  forwardKinematics(model, data, testing::stepped(model, q, v, -kStep), zero);
  const SE3 minus = framePlacement(model, data, frame);
  forwardKinematics(model, data, q, zero);
  const SE3 now = framePlacement(model, data, frame);
  const Eigen::Vector3d p_dot = (plus.p - minus.p) / (2 * kStep);
  Vector6d out;
  if (reference == Reference::kLocal) {
    const Eigen::AngleAxisd dR(minus.R.transpose() * plus.R);
    out.head<3>() = now.R.transpose() * p_dot;
    out.tail<3>() = dR.angle() * dR.axis() / (2 * kStep);
  } else {
    const Eigen::AngleAxisd dR(plus.R * minus.R.transpose());
    out.head<3>() = p_dot;
    out.tail<3>() = dR.angle() * dR.axis() / (2 * kStep);
  }
  return out;
}

Vector6d jacobianTimes(const Model& model, Data& data, int frame, Reference reference,
                       const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  forwardKinematics(model, data, q, v);
  Matrix6Xd J(6, model.nv);
  frameJacobian(model, data, frame, reference, J);
  return J * v;
}

using KinematicsTest = testing::ModelsTest;

TEST_P(KinematicsTest, FrameJacobiansMatchFiniteDifferences) {
  const Model& model = named().model;
  Data data(model);
  const std::uint32_t seed = 11;
  std::mt19937 rng(seed);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd q = randomConfiguration(model, rng);
    for (int k = 0; k < model.nv; ++k) {
      const Eigen::VectorXd e = Eigen::VectorXd::Unit(model.nv, k);
      for (int f = 0; f < static_cast<int>(model.frames.size()); ++f) {
        for (Reference ref : {Reference::kLocal, Reference::kLocalWorldAligned}) {
          const Vector6d expected = velocityByDifferences(model, data, f, ref, q, e);
          const Vector6d actual = jacobianTimes(model, data, f, ref, q, e);
          ASSERT_LT((actual - expected).norm(), kTolerance * (1.0 + expected.norm()))
              << named().name << " seed " << seed << " trial " << trial << " frame "
              << model.frames[f].name << " column " << k << "\nactual   " << actual.transpose()
              << "\nexpected " << expected.transpose();
        }
      }
    }
  }
}

TEST_P(KinematicsTest, FrameVelocityIsJacobianTimesVelocity) {
  const Model& model = named().model;
  Data data(model);
  std::mt19937 rng(12);
  const Eigen::VectorXd q = randomConfiguration(model, rng);
  const Eigen::VectorXd v = testing::gaussianVector(model.nv, rng);
  for (int f = 0; f < static_cast<int>(model.frames.size()); ++f) {
    for (Reference ref : {Reference::kLocal, Reference::kLocalWorldAligned}) {
      const Vector6d Jv = jacobianTimes(model, data, f, ref, q, v);
      EXPECT_LT((frameVelocity(model, data, f, ref) - Jv).norm(), 1e-10 * (1.0 + Jv.norm()));
    }
  }
}

TEST_P(KinematicsTest, FrameJdotQdotMatchesFiniteDifferences) {
  const Model& model = named().model;
  Data data(model);
  const std::uint32_t seed = 13;
  std::mt19937 rng(seed);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd q = randomConfiguration(model, rng);
    const Eigen::VectorXd v = testing::gaussianVector(model.nv, rng);
    for (int f = 0; f < static_cast<int>(model.frames.size()); ++f) {
      for (Reference ref : {Reference::kLocal, Reference::kLocalWorldAligned}) {
        const Vector6d expected =
            (jacobianTimes(model, data, f, ref, testing::stepped(model, q, v, kStep), v) -
             jacobianTimes(model, data, f, ref, testing::stepped(model, q, v, -kStep), v)) /
            (2 * kStep);
        forwardKinematics(model, data, q, v);
        const Vector6d actual = frameJdotQdot(model, data, f, ref);
        ASSERT_LT((actual - expected).norm(), kTolerance * (1.0 + expected.norm()))
            << named().name << " seed " << seed << " trial " << trial << " frame "
            << model.frames[f].name << "\nactual   " << actual.transpose() << "\nexpected "
            << expected.transpose();
      }
    }
  }
}

TEST_P(KinematicsTest, AccelerationPassGivesJacobianTimesAccelerationPlusBias) {
  const Model& model = named().model;
  Data data(model);
  std::mt19937 rng(14);
  const Eigen::VectorXd q = randomConfiguration(model, rng);
  const Eigen::VectorXd v = testing::gaussianVector(model.nv, rng);
  const Eigen::VectorXd a = testing::gaussianVector(model.nv, rng);
  Matrix6Xd J(6, model.nv);
  for (int f = 0; f < static_cast<int>(model.frames.size()); ++f) {
    forwardKinematics(model, data, q, v);
    frameJacobian(model, data, f, Reference::kLocal, J);
    const Vector6d expected = J * a + frameJdotQdot(model, data, f, Reference::kLocal);
    forwardKinematics(model, data, q, v, a);
    const Vector6d actual =
        framePlacement(model, data, f).actInvMotion(data.oa[model.frames[f].body]);
    EXPECT_LT((actual - expected).norm(), 1e-10 * (1.0 + expected.norm())) << model.frames[f].name;
  }
}

Eigen::Vector3d comAt(const Model& model, Data& data, const Eigen::VectorXd& q) {
  forwardKinematics(model, data, q, Eigen::VectorXd::Zero(model.nv));
  centerOfMass(model, data);
  return data.p_world_com;
}

TEST_P(KinematicsTest, ComJacobianAndBiasMatchFiniteDifferences) {
  const Model& model = named().model;
  Data data(model);
  const std::uint32_t seed = 15;
  std::mt19937 rng(seed);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd q = randomConfiguration(model, rng);
    const Eigen::VectorXd v = testing::gaussianVector(model.nv, rng);
    forwardKinematics(model, data, q, v);
    centerOfMass(model, data);
    const Eigen::Matrix3Xd J_com = data.J_com;
    const Eigen::Vector3d bias = data.Jdot_qdot_com;
    EXPECT_LT((data.v_world_com - J_com * v).norm(), 1e-10 * (1.0 + data.v_world_com.norm()));
    for (int k = 0; k < model.nv; ++k) {
      const Eigen::VectorXd e = Eigen::VectorXd::Unit(model.nv, k);
      const Eigen::Vector3d expected = (comAt(model, data, testing::stepped(model, q, e, kStep)) -
                                        comAt(model, data, testing::stepped(model, q, e, -kStep))) /
                                       (2 * kStep);
      ASSERT_LT((J_com.col(k) - expected).norm(), kTolerance * (1.0 + expected.norm()))
          << named().name << " seed " << seed << " column " << k;
    }
    auto comVelocity = [&](const Eigen::VectorXd& qq) {
      forwardKinematics(model, data, qq, v);
      centerOfMass(model, data);
      return Eigen::Vector3d(data.J_com * v);
    };
    const Eigen::Vector3d expected = (comVelocity(testing::stepped(model, q, v, kStep)) -
                                      comVelocity(testing::stepped(model, q, v, -kStep))) /
                                     (2 * kStep);
    ASSERT_LT((bias - expected).norm(), kTolerance * (1.0 + expected.norm()))
        << named().name << " seed " << seed;
  }
}

TEST_P(KinematicsTest, IntegrateThenDifferenceReturnsTheVelocity) {
  const Model& model = named().model;
  std::mt19937 rng(16);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = randomConfiguration(model, rng);
    Eigen::VectorXd v = testing::gaussianVector(model.nv, rng);
    // The logarithm inverts the exponential only for rotations of angle below π.
    if (v.segment<3>(3).norm() > 3.0) {
      v.segment<3>(3) *= 3.0 / v.segment<3>(3).norm();
    }
    Eigen::VectorXd q1(model.nq);
    Eigen::VectorXd back(model.nv);
    integrate(model, q, v, q1);
    difference(model, q, q1, back);
    EXPECT_NEAR(q1.segment<4>(3).norm(), 1.0, 1e-14);
    EXPECT_LT((back - v).norm(), 1e-9 * (1.0 + v.norm())) << "trial " << trial;
  }
}

TEST_P(KinematicsTest, IntegrateFollowsTheBodyVelocity) {
  // A small step moves the base by its body-frame velocity: p ≈ p0 + R v dt, R ≈ R0 exp(ω dt).
  const Model& model = named().model;
  std::mt19937 rng(17);
  const Eigen::VectorXd q = randomConfiguration(model, rng);
  const Eigen::VectorXd v = testing::gaussianVector(model.nv, rng);
  const double dt = 1e-7;
  Eigen::VectorXd q1(model.nq);
  integrate(model, q, dt * v, q1);
  const Eigen::Quaterniond quat(q[6], q[3], q[4], q[5]);
  const Eigen::Vector3d p_dot = (q1.head<3>() - q.head<3>()) / dt;
  EXPECT_LT((p_dot - quat * v.head<3>()).norm(), 1e-5 * (1.0 + v.norm()));
}

INSTANTIATE_TEST_SUITE_P(Models, KinematicsTest, ::testing::Range(0, 7), testing::modelName);

// The random mimic trees exercise what they are for: several mimic joints, one of them below
// its leader on the same chain (the mass matrix's diagonal then gathers cross terms).
TEST(RandomMimicTrees, HoldMimicChainsAndMimicsOnTheirLeadersChain) {
  int mimics = 0;
  bool on_own_chain = false;
  for (const auto& named : testing::testModels()) {
    const Model& model = named.model;
    for (int body = 1; body < model.nbodies; ++body) {
      const int leader = model.mimic_leader[body];
      if (leader < 0) {
        continue;
      }
      ++mimics;
      for (int b = model.parents[body]; b > 0; b = model.parents[b]) {
        on_own_chain = on_own_chain || b == leader;
      }
    }
  }
  EXPECT_GE(mimics, 4);
  EXPECT_TRUE(on_own_chain);
}

}  // namespace
}  // namespace servowalk::model
