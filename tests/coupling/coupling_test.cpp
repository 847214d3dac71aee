#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "servowalk/coupling/visual_walking_coupling.hpp"

namespace servowalk::coupling {
namespace {

TEST(BoundPreservingDirection, KeepsDirectionAndMeetsTheViolatedLimit) {
  std::mt19937 rng(61);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  const Eigen::Vector2d limits(0.4, 0.6);
  for (int trial = 0; trial < 1000; ++trial) {
    const Eigen::Vector2d e(u(rng), u(rng));
    const Eigen::Vector2d b = boundPreservingDirection(e, limits);
    // Same direction: parallel and not reversed.
    EXPECT_NEAR(e.x() * b.y() - e.y() * b.x(), 0.0, 1e-12);
    EXPECT_GE(e.dot(b), 0.0);
    const double worst = e.cwiseAbs().cwiseQuotient(limits).maxCoeff();
    if (worst > 1.0) {
      // The most violated component lands exactly on its limit; none exceeds its own.
      EXPECT_NEAR(b.cwiseAbs().cwiseQuotient(limits).maxCoeff(), 1.0, 1e-12);
    } else {
      EXPECT_EQ(b, e);
    }
  }
}

TEST(CouplingLaw, AppliesTheSeedsGainsAndSignsWithUnits) {
  CouplingSettings settings;
  settings.k_v = 0.5;
  settings.k_theta = 0.8;
  // Small errors are not bounded: 0.2 m ahead gives 0.1 m/s forward, 0.1 rad to the right
  // (gaze yaw +0.1) gives -0.08 rad/s (turning right), never any sideways walking.
  const WalkingReference ref = couplingLaw({0.2, 0.1}, settings);
  EXPECT_DOUBLE_EQ(ref.vx, 0.1);
  EXPECT_DOUBLE_EQ(ref.vy, 0.0);
  EXPECT_DOUBLE_EQ(ref.yaw_rate, -0.08);
  // A large error is bounded along its direction: (2 m, 0.6 rad) with limits (0.4, 0.6)
  // becomes (0.4, 0.12).
  const WalkingReference far = couplingLaw({2.0, 0.6}, settings);
  EXPECT_NEAR(far.vx, 0.5 * 0.4, 1e-12);
  EXPECT_NEAR(far.yaw_rate, -0.8 * 0.12, 1e-12);
}

TEST(VisualErrors, MeasureForwardDistanceAndGazeYawInTheWalkingFrame) {
  // Walking frame turned 90° left at (1, 2): its x is the world's y.
  const model::SE3 X_world_walk{
      Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix(),
      Eigen::Vector3d(1.0, 2.0, 0.0)};
  // A camera looking along the world's +y rotated 0.3 rad to the right (towards world +x),
  // optical frame z forward, x right, y down.
  const double right = 0.3;
  const Eigen::Vector3d forward(std::sin(right), std::cos(right), 0.0);
  const Eigen::Vector3d down(0.0, 0.0, -1.0);
  Eigen::Matrix3d R;
  R.col(2) = forward;
  R.col(1) = down;
  R.col(0) = down.cross(forward);
  const VisualErrors e = visualErrors(X_world_walk, {1.0, 2.0, 0.8}, {1.1, 3.5, 0.8},
                                      {R, Eigen::Vector3d(1.0, 2.0, 1.4)});
  EXPECT_NEAR(e.t_x, 1.5, 1e-12);
  EXPECT_NEAR(e.theta_gaze, right, 1e-12);
  // Looking right makes the robot turn right (negative yaw rate).
  EXPECT_LT(couplingLaw(e, {}).yaw_rate, 0.0);
}

TEST(BearingError, IsTheTargetsYawFromTheOriginPositiveToTheRight) {
  // Walking frame turned 90° left at (1, 2): its x is the world's y.
  const model::SE3 X_world_walk{
      Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix(),
      Eigen::Vector3d(1.0, 2.0, 0.0)};
  // 2 m ahead and 0.5 m to the right (world +x), at any height.
  EXPECT_NEAR(bearingError(X_world_walk, {1.5, 4.0, 0.9}), std::atan2(0.5, 2.0), 1e-12);
  EXPECT_NEAR(bearingError(X_world_walk, {0.5, 4.0, -3.0}), -std::atan2(0.5, 2.0), 1e-12);
  // Behind, a little to the left: nearly π, to the left (negative).
  EXPECT_NEAR(bearingError(X_world_walk, {0.9, 0.0, 0.9}),
              -(std::numbers::pi - std::atan2(0.1, 2.0)), 1e-12);
}

TEST(WalkDecision, StartsOutsideTheDeadZoneAndStopsInsideWithoutChatter) {
  CouplingSettings settings;
  WalkDecision decision(settings);
  EXPECT_FALSE(decision.update({0.1, 0.1}));    // inside the start dead zone
  EXPECT_TRUE(decision.update({0.5, 0.0}));     // far: walk
  EXPECT_TRUE(decision.update({0.1, 0.0}));     // between stop and start zones: keep walking
  EXPECT_TRUE(decision.update({0.03, 0.1}));    // close but still turned
  EXPECT_FALSE(decision.update({0.03, 0.02}));  // close and centred: stop
  EXPECT_FALSE(decision.update({0.1, 0.1}));    // small drift does not restart walking
  EXPECT_TRUE(decision.update({0.0, -0.3}));    // the target turned away: walk (turn)
}

}  // namespace
}  // namespace servowalk::coupling
