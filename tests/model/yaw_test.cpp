// Rotations about the vertical: the yaw of a rotation, its matrix, and wrapping into (−π, π].
#include "servowalk/model/yaw.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <numbers>

namespace servowalk::model {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Yaw, WrapsIntoTheHalfOpenCircle) {
  EXPECT_DOUBLE_EQ(wrapAngle(0.3), 0.3);
  EXPECT_NEAR(wrapAngle(0.3 + 4 * kPi), 0.3, 1e-12);
  EXPECT_NEAR(wrapAngle(-0.3 - 2 * kPi), -0.3, 1e-12);
  EXPECT_DOUBLE_EQ(wrapAngle(kPi), kPi);
  EXPECT_DOUBLE_EQ(wrapAngle(-kPi), kPi);  // −π is π
  EXPECT_NEAR(wrapAngle(-kPi + 0.1 - 2 * kPi), -kPi + 0.1, 1e-12);
}

TEST(Yaw, IsTheHeadingOfATiltedRotation) {
  for (double yaw = -3.0; yaw <= 3.0; yaw += 0.5) {
    const Eigen::Matrix3d R =
        rotZ(yaw) * Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()).toRotationMatrix();
    EXPECT_NEAR(yawOf(R), yaw, 1e-12);
    EXPECT_NEAR(yawOf(rotZ(yaw)), yaw, 1e-12);
  }
}

}  // namespace
}  // namespace servowalk::model
