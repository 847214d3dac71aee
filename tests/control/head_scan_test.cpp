// The head scan's path against its corners: piecewise linear in (yaw, raise), travelled at unit
// rate in the 1-norm, then the turn's triangle wave.
#include "servowalk/control/head_scan.hpp"

#include <gtest/gtest.h>

namespace servowalk::control {
namespace {

constexpr double kYaw = 1.1;
constexpr double kUp = 0.4;

void expectPoint(const ScanPoint& p, double yaw, double raise, double yaw_rate, double raise_rate) {
  EXPECT_NEAR(p.direction.yaw, yaw, 1e-12);
  EXPECT_NEAR(p.direction.raise, raise, 1e-12);
  EXPECT_DOUBLE_EQ(p.rate.yaw, yaw_rate);
  EXPECT_DOUBLE_EQ(p.rate.raise, raise_rate);
}

TEST(HeadScan, SweepsToTheTurnsSideAcrossUpAndBack) {
  const HeadScan left({kYaw, kUp, 1.0}, 1.0);
  EXPECT_DOUBLE_EQ(left.sweepLength(), 5.0 * kYaw + kUp);
  expectPoint(left.at(0.0), 0.0, 0.0, 1.0, 0.0);  // ahead, turning left
  expectPoint(left.at(0.5 * kYaw), 0.5 * kYaw, 0.0, 1.0, 0.0);
  expectPoint(left.at(kYaw), kYaw, 0.0, -1.0, 0.0);              // the corner: the next leg's rate
  expectPoint(left.at(2.0 * kYaw), 0.0, 0.0, -1.0, 0.0);         // back across
  expectPoint(left.at(3.0 * kYaw + 0.1), -kYaw, 0.1, 0.0, 1.0);  // looking up on the far side
  expectPoint(left.at(4.0 * kYaw + kUp), 0.0, kUp, 1.0, 0.0);    // across, up
  // The sweep ends on the turn's side.
  expectPoint(left.at(5.0 * kYaw + kUp - 1e-3), kYaw - 1e-3, kUp, 1.0, 0.0);
  // Turning right mirrors the yaws.
  const HeadScan right({kYaw, kUp, 1.0}, -1.0);
  expectPoint(right.at(0.5 * kYaw), -0.5 * kYaw, 0.0, -1.0, 0.0);
}

TEST(HeadScan, LeadsTheTurnSwingingBetweenBothElevations) {
  const HeadScan scan({kYaw, kUp, 1.0}, 1.0);
  const double end = scan.sweepLength();
  expectPoint(scan.at(end), kYaw, kUp, 0.0, -1.0);
  expectPoint(scan.at(end + 0.25 * kUp), kYaw, 0.75 * kUp, 0.0, -1.0);
  expectPoint(scan.at(end + 1.5 * kUp), kYaw, 0.5 * kUp, 0.0, 1.0);
  expectPoint(scan.at(end + 2.0 * kUp + 0.1), kYaw, kUp - 0.1, 0.0, -1.0);  // a period on
  // Without looking up, it holds the turn's side at the standing view.
  const HeadScan flat({kYaw, 0.0, 1.0}, 1.0);
  expectPoint(flat.at(flat.sweepLength() + 3.0), kYaw, 0.0, 0.0, 0.0);
}

}  // namespace
}  // namespace servowalk::control
