// The swayless walking position against its closed form: a CoM at a constant velocity plus a
// sway periodic in the gait cycle.
#include "servowalk/control/gait_average.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace servowalk::control {
namespace {

constexpr double kDt = 0.005;  // s, the sampling period
constexpr int kSamples = 320;  // a 1.6 s gait cycle
constexpr double kPeriod = kDt * kSamples;

Eigen::Vector2d swayingCom(double t, const Eigen::Vector2d& v) {
  const double phase = 2.0 * std::numbers::pi * t / kPeriod;
  // A lateral sway of 6 cm with a harmonic, and a forward surge at twice the gait frequency.
  const Eigen::Vector2d sway(0.01 * std::sin(2.0 * phase),
                             0.06 * std::sin(phase) + 0.01 * std::sin(3.0 * phase));
  return Eigen::Vector2d(0.3, -0.2) + v * t + sway;
}

TEST(GaitAverage, RemovesThePeriodicSwayWithoutLaggingASteadyWalk) {
  const Eigen::Vector2d v(0.2, -0.05);
  GaitAverage average(kSamples);
  average.reset(swayingCom(0.0, v));
  double largest_after_a_cycle = 0.0;
  for (int k = 1; k <= 4 * kSamples; ++k) {
    const double t = k * kDt;
    average.add(swayingCom(t, v));
    if (k >= kSamples) {
      const Eigen::Vector2d swayless = Eigen::Vector2d(0.3, -0.2) + v * t;
      // Exact up to half a sample of the velocity (the window's N samples span N − 1 periods).
      largest_after_a_cycle =
          std::max(largest_after_a_cycle, (average.position() - swayless).norm());
    }
  }
  EXPECT_LT(largest_after_a_cycle, 0.5 * v.norm() * kDt + 1e-9);
}

TEST(GaitAverage, StandsStillWhereItWasResetAndSettlesWithinACycleOfAMove) {
  GaitAverage average(kSamples);
  average.reset({1.0, 2.0});
  EXPECT_EQ(average.position(), Eigen::Vector2d(1.0, 2.0));
  for (int k = 0; k < kSamples; ++k) {
    average.add({1.0, 2.0});
  }
  EXPECT_NEAR((average.position() - Eigen::Vector2d(1.0, 2.0)).norm(), 0.0, 1e-12);
  // A step of 10 cm: a cycle later the window and the sample that left it hold only the new
  // position.
  for (int k = 0; k <= kSamples; ++k) {
    average.add({1.1, 2.0});
  }
  EXPECT_NEAR((average.position() - Eigen::Vector2d(1.1, 2.0)).norm(), 0.0, 1e-12);
}

TEST(GaitAverage, AWindowOfOneIsTheLatestSampleMovedOnByHalfItsStep) {
  GaitAverage average(0);  // at least one sample
  average.reset({0.0, 0.0});
  average.add({0.2, 0.0});
  EXPECT_NEAR(average.position().x(), 0.2 + 0.1, 1e-15);
}

}  // namespace
}  // namespace servowalk::control
