// CRBA and RNEA against identities that hold for any correct rigid-body dynamics: inverse
// dynamics equals M q̈ + h, ½ vᵀ M v equals the bodies' kinetic energy, g(q) is the gradient
// of the potential energy, and energy conservation vᵀ h = ½ vᵀ Ṁ v without gravity.
#include <gtest/gtest.h>

#include "servowalk/model/center_of_mass.hpp"
#include "servowalk/model/configuration.hpp"
#include "servowalk/model/crba.hpp"
#include "servowalk/model/forward_kinematics.hpp"
#include "servowalk/model/rnea.hpp"
#include "test_models.hpp"

namespace servowalk::model {
namespace {

// Central differences: truncation ~1e-12, round-off ~1e-10 relative to the magnitudes here.
constexpr double kStep = 1e-6;
constexpr double kFdTolerance = 1e-6;

Model withRandomArmature(Model model, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 0.2);
  for (int i = 6; i < model.nv; ++i) {
    model.armature[i] = u(rng);
  }
  return model;
}

using DynamicsTest = testing::ModelsTest;

TEST_P(DynamicsTest, RneaEqualsMassMatrixTimesAccelerationPlusNonlinearEffects) {
  std::mt19937 rng(21);
  const Model model = withRandomArmature(named().model, rng);
  Data data(model);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = randomConfiguration(model, rng);
    const Eigen::VectorXd v = testing::gaussianVector(model.nv, rng);
    const Eigen::VectorXd a = testing::gaussianVector(model.nv, rng);
    forwardKinematics(model, data, q, v);
    crba(model, data);
    nonLinearEffects(model, data);
    const Eigen::VectorXd expected = data.M * a + data.nle;
    rnea(model, data, q, v, a);
    EXPECT_LT((data.tau - expected).norm(), 1e-10 * (1.0 + expected.norm())) << "trial " << trial;
  }
}

TEST_P(DynamicsTest, MassMatrixIsSymmetricPositiveDefinite) {
  const Model& model = named().model;
  Data data(model);
  std::mt19937 rng(22);
  for (int trial = 0; trial < 10; ++trial) {
    forwardKinematics(model, data, randomConfiguration(model, rng),
                      Eigen::VectorXd::Zero(model.nv));
    crba(model, data);
    EXPECT_LT((data.M - data.M.transpose()).norm(), 1e-12 * data.M.norm());
    EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(data.M).info(), Eigen::Success);
  }
}

TEST_P(DynamicsTest, KineticEnergyEqualsSumOverBodies) {
  std::mt19937 rng(23);
  const Model model = withRandomArmature(named().model, rng);
  Data data(model);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd v = testing::gaussianVector(model.nv, rng);
    forwardKinematics(model, data, randomConfiguration(model, rng), v);
    crba(model, data);
    double energy = 0.5 * v.dot(model.armature.cwiseProduct(v));
    for (int i = 0; i < model.nbodies; ++i) {
      const Inertia& inertia = model.inertias[i];
      const Eigen::Vector3d c = data.oMi[i].actPoint(inertia.com);
      const Eigen::Vector3d w = data.ov[i].tail<3>();
      const Eigen::Vector3d v_com = data.ov[i].head<3>() + w.cross(c);
      const Eigen::Matrix3d R = data.oMi[i].R;
      energy += 0.5 * inertia.mass * v_com.squaredNorm() +
                0.5 * w.dot(R * inertia.I_com * R.transpose() * w);
    }
    EXPECT_NEAR(0.5 * v.dot(data.M * v), energy, 1e-10 * (1.0 + energy)) << "trial " << trial;
  }
}

double potentialEnergy(const Model& model, Data& data, const Eigen::VectorXd& q) {
  forwardKinematics(model, data, q, Eigen::VectorXd::Zero(model.nv));
  centerOfMass(model, data);
  return -model.totalMass() * model.gravity.dot(data.p_world_com);
}

TEST_P(DynamicsTest, GravityTermIsGradientOfPotentialEnergy) {
  const Model& model = named().model;
  Data data(model);
  std::mt19937 rng(24);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd q = randomConfiguration(model, rng);
    forwardKinematics(model, data, q, Eigen::VectorXd::Zero(model.nv));
    nonLinearEffects(model, data);
    const Eigen::VectorXd g = data.nle;
    for (int k = 0; k < model.nv; ++k) {
      const Eigen::VectorXd e = Eigen::VectorXd::Unit(model.nv, k);
      const double expected =
          (potentialEnergy(model, data, testing::stepped(model, q, e, kStep)) -
           potentialEnergy(model, data, testing::stepped(model, q, e, -kStep))) /
          (2 * kStep);
      ASSERT_NEAR(g[k], expected, kFdTolerance * (1.0 + std::abs(expected)))
          << named().name << " trial " << trial << " dof " << k;
    }
  }
}

TEST_P(DynamicsTest, VelocityTermsConserveEnergy) {
  Model model = named().model;
  model.gravity.setZero();
  Data data(model);
  std::mt19937 rng(25);
  auto quadratic = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
    forwardKinematics(model, data, q, v);
    crba(model, data);
    return v.dot(data.M * v);
  };
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = randomConfiguration(model, rng);
    const Eigen::VectorXd v = testing::gaussianVector(model.nv, rng);
    const double vMdot_v = (quadratic(testing::stepped(model, q, v, kStep), v) -
                            quadratic(testing::stepped(model, q, v, -kStep), v)) /
                           (2 * kStep);
    forwardKinematics(model, data, q, v);
    nonLinearEffects(model, data);
    EXPECT_NEAR(v.dot(data.nle), 0.5 * vMdot_v, kFdTolerance * (1.0 + std::abs(vMdot_v)))
        << "trial " << trial;
  }
}

INSTANTIATE_TEST_SUITE_P(Models, DynamicsTest, ::testing::Range(0, 7), testing::modelName);

}  // namespace
}  // namespace servowalk::model
