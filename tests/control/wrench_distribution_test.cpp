// The stabiliser's wrench distribution: a net wrench the feet can carry is reproduced exactly,
// each foot's CoP inside its sole and its force inside the friction pyramid; a foot off the
// floor carries nothing; a ZMP outside the support is brought back to its edge.
#include "servowalk/control/wrench_distribution.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "closed_loop.hpp"

namespace servowalk::control {
namespace {

using testing::hrp4like;

// Soles 0.2 m apart along y, the left one turned by 0.1 rad.
std::array<model::SE3, 2> soles() {
  const Eigen::Matrix3d yaw = Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return {model::SE3{yaw, Eigen::Vector3d(0.0, 0.1, 0.0)},
          model::SE3{Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.0, -0.1, 0.0)}};
}

// The net wrench of a force f through a floor point p: [f; p × f].
std::pair<Eigen::Vector3d, Eigen::Vector3d> through(const Eigen::Vector3d& p,
                                                    const Eigen::Vector3d& f) {
  return {f, p.cross(f)};
}

// The CoP of a foot's wrench in its sole frame, and its normal force.
Eigen::Vector3d copAndForce(const model::Vector6d& wrench, const model::SE3& X_world_sole) {
  const Eigen::Vector3d f = X_world_sole.R.transpose() * wrench.head<3>();
  const Eigen::Vector3d tau = X_world_sole.R.transpose() * wrench.tail<3>();
  return {-tau.y() / f.z(), tau.x() / f.z(), f.z()};
}

void expectInsideItsSole(const model::Vector6d& wrench, const model::SE3& X, double margin) {
  const Eigen::Vector3d cop = copAndForce(wrench, X);
  EXPECT_GE(cop.z(), -1e-9);
  EXPECT_LE(std::abs(cop.x()), hrp4like().left_foot.length / 2 - margin + 1e-9);
  EXPECT_LE(std::abs(cop.y()), hrp4like().left_foot.width / 2 - margin + 1e-9);
  const Eigen::Vector3d f = X.R.transpose() * wrench.head<3>();
  const double mu = hrp4like().friction / std::sqrt(2.0);
  EXPECT_LE(std::abs(f.x()), mu * f.z() + 1e-9);
  EXPECT_LE(std::abs(f.y()), mu * f.z() + 1e-9);
}

// With only the net wrench to meet (no ankle-torque or pressure preference), the distribution
// reproduces it; with the default weights, it gives up ankle torque against the net wrench's
// error in the ratio of their weights.
TEST(WrenchDistribution, ReproducesANetWrenchTheFeetCanCarry) {
  WrenchDistributionSettings settings;
  settings.ankle_torque_weight = 0.0;
  settings.pressure_weight = 0.0;
  WrenchDistribution distribution(hrp4like(), settings);
  const Eigen::Vector3d f(8.0, -5.0, 380.0);
  const auto [force, moment] = through({0.02, 0.03, 0.0}, f);
  ASSERT_TRUE(distribution.distribute(force, moment, soles(), {true, true}, 0.6));
  Eigen::Vector3d net_force = Eigen::Vector3d::Zero();
  Eigen::Vector3d net_moment = Eigen::Vector3d::Zero();
  for (int side = 0; side < 2; ++side) {
    const model::Vector6d& w = distribution.wrench(side);
    net_force += w.head<3>();
    net_moment += w.tail<3>() + soles()[side].p.cross(Eigen::Vector3d(w.head<3>()));
    expectInsideItsSole(w, soles()[side], settings.cop_margin);
  }
  // Met to the QP's regularisation (1e-6 on every wrench component).
  EXPECT_LT((net_force - force).norm(), 1e-5);
  EXPECT_LT((net_moment - moment).norm(), 1e-5);
  // The ZMP 3 cm left of the middle: more on the left foot.
  EXPECT_GT(distribution.wrench(0)[2], distribution.wrench(1)[2]);
}

// In single support the CoP under a ZMP at x from the sole's centre comes out at
// x W_net / (W_net + W_ankle): the least-squares balance of the two terms on the ankle torque.
TEST(WrenchDistribution, TheAnkleTorqueWeightShrinksTheCopAsItsShare) {
  WrenchDistributionSettings settings;
  WrenchDistribution distribution(hrp4like(), settings);
  const auto [force, moment] = through({0.01, -0.1, 0.0}, {0.0, 0.0, 380.0});
  ASSERT_TRUE(distribution.distribute(force, moment, soles(), {false, true}, 0.5));
  const Eigen::Vector3d cop = copAndForce(distribution.wrench(1), soles()[1]);
  const double share =
      settings.net_wrench_weight / (settings.net_wrench_weight + settings.ankle_torque_weight);
  EXPECT_NEAR(cop.x(), 0.01 * share, 1e-6);
  EXPECT_NEAR(cop.y(), 0.0, 1e-6);
}

TEST(WrenchDistribution, AFootOffTheFloorCarriesNothing) {
  WrenchDistribution distribution(hrp4like(), {});
  const auto [force, moment] = through({0.01, 0.1, 0.0}, {0.0, 0.0, 380.0});
  ASSERT_TRUE(distribution.distribute(force, moment, soles(), {false, true}, 0.5));
  EXPECT_LT(distribution.wrench(0).norm(), 1e-9);               // the solver's bound tolerance
  EXPECT_NEAR(distribution.wrench(1)[2], 380.0, 0.02 * 380.0);  // traded against the moment
  // The ZMP is under the other foot: the right one does what it can, its CoP at its left edge.
  const Eigen::Vector3d cop = copAndForce(distribution.wrench(1), soles()[1]);
  EXPECT_NEAR(cop.y(), hrp4like().right_foot.width / 2 - WrenchDistributionSettings{}.cop_margin,
              1e-6);
}

// A ZMP asked 10 cm in front of the single support: the CoP goes to the sole's front edge
// less the margin, which is the closest the foot can come.
TEST(WrenchDistribution, AZmpOutsideTheSupportGoesToItsEdge) {
  WrenchDistributionSettings settings;
  WrenchDistribution distribution(hrp4like(), settings);
  const auto [force, moment] = through({0.2, -0.1, 0.0}, {0.0, 0.0, 380.0});
  ASSERT_TRUE(distribution.distribute(force, moment, soles(), {false, true}, 0.5));
  const Eigen::Vector3d cop = copAndForce(distribution.wrench(1), soles()[1]);
  EXPECT_NEAR(cop.x(), hrp4like().right_foot.length / 2 - settings.cop_margin, 1e-6);
  EXPECT_NEAR(cop.z(), 380.0, 0.02 * 380.0);  // the moment's error traded against the force's
}

// The split does not depend on where the world's origin is: the same stance and net wrench
// 100 km away give the same feet's wrenches (at their soles) to 1e-4 N, the rounding of moments
// of 4e7 N m.
TEST(WrenchDistribution, DoesNotDependOnTheWorldOrigin) {
  WrenchDistribution near(hrp4like(), {});
  WrenchDistribution far(hrp4like(), {});
  const Eigen::Vector3d f(8.0, -5.0, 380.0);
  const Eigen::Vector3d zmp(0.02, 0.03, 0.0);
  const Eigen::Vector3d shift(1e5, -3e4, 0.0);
  std::array<model::SE3, 2> far_soles = soles();
  for (model::SE3& X : far_soles) {
    X.p += shift;
  }
  const auto [force, moment] = through(zmp, f);
  const auto [far_force, far_moment] = through(zmp + shift, f);
  ASSERT_TRUE(near.distribute(force, moment, soles(), {true, true}, 0.6));
  ASSERT_TRUE(far.distribute(far_force, far_moment, far_soles, {true, true}, 0.6));
  for (int side = 0; side < 2; ++side) {
    EXPECT_LT((near.wrench(side) - far.wrench(side)).cwiseAbs().maxCoeff(), 1e-4) << side;
  }
}

}  // namespace
}  // namespace servowalk::control
