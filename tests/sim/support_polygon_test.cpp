#include "servowalk/sim/support_polygon.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace servowalk::sim {
namespace {

constexpr double kRoundOff = 1e-12;

model::SE3 soleAt(double x, double y, double yaw) {
  model::SE3 X_world_sole;
  X_world_sole.R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X_world_sole.p = Eigen::Vector3d(x, y, 0.0);
  return X_world_sole;
}

TEST(SupportPolygonTest, MarginInsideOneSoleIsTheDistanceToItsNearestEdge) {
  SupportPolygon polygon;
  polygon.addSole(soleAt(0.0, 0.0, 0.0), 0.2, 0.1);
  polygon.build();
  EXPECT_NEAR(polygon.signedDistance({0.0, 0.0}), 0.05, kRoundOff);
  EXPECT_NEAR(polygon.signedDistance({0.08, 0.0}), 0.02, kRoundOff);
}

TEST(SupportPolygonTest, MarginOutsideIsMinusTheDistanceToThePolygon) {
  SupportPolygon polygon;
  polygon.addSole(soleAt(0.0, 0.0, std::numbers::pi / 2.0), 0.2, 0.1);  // turned: 0.1 along x
  polygon.build();
  EXPECT_NEAR(polygon.signedDistance({0.08, 0.0}), -0.03, kRoundOff);
  EXPECT_NEAR(polygon.signedDistance({0.08, 0.14}), -0.05, kRoundOff);  // nearest: a corner
}

TEST(SupportPolygonTest, TwoSolesSpanTheGapBetweenThem) {
  SupportPolygon polygon;
  polygon.addSole(soleAt(0.0, 0.1, 0.0), 0.2, 0.1);
  polygon.addSole(soleAt(0.0, -0.1, 0.0), 0.2, 0.1);
  polygon.build();
  EXPECT_NEAR(polygon.signedDistance({0.0, 0.0}), 0.1, kRoundOff);  // 0.1 to the toe and heel
  EXPECT_NEAR(polygon.signedDistance({0.0, 0.2}), -0.05, kRoundOff);
}

}  // namespace
}  // namespace servowalk::sim
