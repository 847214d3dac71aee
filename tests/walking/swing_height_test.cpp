// The swing sole's height profile: without a landing phase the classic 64 h s³ (1 − s)³; with
// one, at rest at lift-off, at the apex at mid-phase, continuous in height, velocity and
// acceleration into a landing at constant deceleration that comes to rest on the floor at the
// swing's end.
#include "servowalk/walking/swing_height.hpp"

#include <gtest/gtest.h>

namespace servowalk::walking {
namespace {

constexpr double kApex = 0.05;
constexpr double kDuration = 0.7;

// The closed form, written out: 64 h s³ (1 − s)³ and its rate 192 h s² (1 − s)² (1 − 2 s) / T.
TEST(SwingHeight, WithoutALandingPhaseItIsTheClassicProfile) {
  const SwingHeight profile(kApex, kDuration, 0.0, 0.005);
  for (double t = 0.0; t <= kDuration; t += 0.01) {
    const double s = t / kDuration;
    const double u = 1.0 - s;
    EXPECT_NEAR(profile.position(t), 64.0 * kApex * s * s * s * u * u * u, 1e-15) << t;
    EXPECT_NEAR(profile.velocity(t), 192.0 * kApex * s * s * u * u * (1.0 - 2.0 * s) / kDuration,
                1e-13)
        << t;
  }
}

TEST(SwingHeight, LandsDeceleratingToRestAfterASmoothArc) {
  constexpr double kLanding = 0.001;  // m
  constexpr double kSpeed = 0.01;     // m/s: 0.2 s of landing
  const SwingHeight profile(kApex, kDuration, kLanding, kSpeed);
  const double t_l = kDuration - 2 * kLanding / kSpeed;
  EXPECT_EQ(profile.position(0.0), 0.0);
  EXPECT_EQ(profile.velocity(0.0), 0.0);
  EXPECT_EQ(profile.acceleration(0.0), 0.0);
  EXPECT_NEAR(profile.position(t_l / 2), kApex, 1e-15);
  EXPECT_NEAR(profile.position(t_l), kLanding, 1e-15);
  EXPECT_NEAR(profile.velocity(t_l), -kSpeed, 1e-15);
  EXPECT_NEAR(profile.position(kDuration), 0.0, 1e-15);
  EXPECT_EQ(profile.velocity(kDuration), 0.0);
  // A quarter of the landing height above the floor, it descends at half the entry speed.
  const double t_quarter = kDuration - kLanding / kSpeed;
  EXPECT_NEAR(profile.position(t_quarter), kLanding / 4, 1e-15);
  EXPECT_NEAR(profile.velocity(t_quarter), -kSpeed / 2, 1e-15);
  // Continuous at the landing's start.
  constexpr double kEps = 1e-9;
  EXPECT_NEAR(profile.position(t_l - kEps), profile.position(t_l + kEps), 1e-9);
  EXPECT_NEAR(profile.velocity(t_l - kEps), profile.velocity(t_l + kEps), 1e-6);
  EXPECT_NEAR(profile.acceleration(t_l - kEps), profile.acceleration(t_l + kEps), 1e-4);
  // Derivatives by central differences, and never below the floor before the end.
  constexpr double h = 1e-6;
  for (double t = h; t < kDuration - h; t += 0.005) {
    EXPECT_NEAR(profile.velocity(t), (profile.position(t + h) - profile.position(t - h)) / (2 * h),
                1e-7)
        << "t = " << t;
    EXPECT_NEAR(profile.acceleration(t),
                (profile.velocity(t + h) - profile.velocity(t - h)) / (2 * h), 1e-4)
        << "t = " << t;
    EXPECT_GT(profile.position(t), 0.0) << "t = " << t;
  }
}

}  // namespace
}  // namespace servowalk::walking
