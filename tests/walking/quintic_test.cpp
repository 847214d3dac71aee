#include "servowalk/walking/quintic.hpp"

#include <gtest/gtest.h>

#include <random>

namespace servowalk::walking {
namespace {

TEST(Quintic, MeetsItsBoundaryConditions) {
  std::mt19937 rng(81);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int trial = 0; trial < 100; ++trial) {
    const double p0 = g(rng), v0 = g(rng), a0 = g(rng), p1 = g(rng), v1 = g(rng), a1 = g(rng);
    const double T = 0.2 + std::abs(g(rng));
    const Quintic q(p0, v0, a0, p1, v1, a1, T);
    EXPECT_NEAR(q.position(0), p0, 1e-12);
    EXPECT_NEAR(q.velocity(0), v0, 1e-12);
    EXPECT_NEAR(q.acceleration(0), a0, 1e-12);
    EXPECT_NEAR(q.position(T), p1, 1e-9);
    EXPECT_NEAR(q.velocity(T), v1, 1e-9);
    EXPECT_NEAR(q.acceleration(T), a1, 1e-9);
  }
}

TEST(Quintic, DerivativesMatchFiniteDifferences) {
  const Quintic q(0.1, -0.3, 2.0, 0.5, 0.2, -1.0, 0.7);
  const double h = 1e-6;
  for (double t = 0.05; t < 0.7; t += 0.05) {
    EXPECT_NEAR(q.velocity(t), (q.position(t + h) - q.position(t - h)) / (2 * h), 1e-7);
    EXPECT_NEAR(q.acceleration(t), (q.velocity(t + h) - q.velocity(t - h)) / (2 * h), 1e-6);
  }
}

TEST(SwingHeight, PeaksAtMidSwingAndStartsAndEndsAtRest) {
  const double apex = 0.05;
  EXPECT_NEAR(swingHeight(0.5, apex), apex, 1e-15);
  for (double s : {0.0, 1.0}) {
    EXPECT_EQ(swingHeight(s, apex), 0.0);
    EXPECT_EQ(swingHeightRate(s, apex), 0.0);
    EXPECT_EQ(swingHeightSecondRate(s, apex), 0.0);
  }
  const double h = 1e-6;
  for (double s = 0.05; s < 1.0; s += 0.05) {
    EXPECT_LE(swingHeight(s, apex), apex + 1e-15);
    EXPECT_NEAR(swingHeightRate(s, apex),
                (swingHeight(s + h, apex) - swingHeight(s - h, apex)) / (2 * h), 1e-8);
    EXPECT_NEAR(swingHeightSecondRate(s, apex),
                (swingHeightRate(s + h, apex) - swingHeightRate(s - h, apex)) / (2 * h), 1e-6);
  }
}

}  // namespace
}  // namespace servowalk::walking
