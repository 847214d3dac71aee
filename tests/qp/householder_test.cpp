// makeReflection against Eigen's makeHouseholder, and P x = β e₀ with P orthogonal.
#include "servowalk/qp/householder.hpp"

#include <gtest/gtest.h>

#include <Eigen/Householder>
#include <random>
#include <string>

#include "random_problems.hpp"

namespace servowalk::qp {
namespace {

// Sizes 1–80, a random x and one with a zero tail (no reflection), each with either sign of
// x(0): β, τ and v as Eigen makes them, to a few eps (a reciprocal against a division).
TEST(HouseholderTest, MatchesEigensReflectionAndTakesXToBetaE0) {
  std::mt19937 rng(21);
  for (int size = 1; size <= 80; ++size) {
    for (const bool zero_tail : {false, true}) {
      for (const double head_sign : {1.0, -1.0}) {
        Eigen::VectorXd x = testing::gaussian(rng, size, 1);
        x(0) = head_sign * std::abs(x(0));
        if (zero_tail) {
          x.tail(size - 1).setZero();
        }
        Eigen::VectorXd expected_v = x;
        double expected_tau = 0.0;
        double expected_beta = 0.0;
        expected_v.makeHouseholderInPlace(expected_tau, expected_beta);
        expected_v(0) = 1.0;
        Eigen::VectorXd v = x;
        double tau = -1.0;
        const double beta = makeReflection(v, x.tail(size - 1).squaredNorm(), tau);
        const std::string where = std::to_string(size) + (zero_tail ? ", zero tail" : "");
        EXPECT_NEAR(beta, expected_beta, 1e-14 * x.norm()) << where;
        EXPECT_NEAR(tau, expected_tau, 1e-14) << where;
        EXPECT_LT((v - expected_v).lpNorm<Eigen::Infinity>(), 1e-14) << where;
        const Eigen::VectorXd reflected = x - tau * v.dot(x) * v;
        EXPECT_NEAR(reflected(0), beta, 1e-14 * x.norm()) << where;
        EXPECT_LT(reflected.tail(size - 1).lpNorm<Eigen::Infinity>(), 1e-14 * x.norm()) << where;
      }
    }
  }
}

}  // namespace
}  // namespace servowalk::qp
