// L⁻ᵀ by columns against Eigen's triangular solve of L X = I.
#include "servowalk/qp/triangular_inverse.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <random>

#include "random_problems.hpp"

namespace servowalk::qp {
namespace {

// L from H = BBᵀ/n + 0.1·I, so cond(L) ≤ about 10² and both inverses agree to cond·eps,
// far below 1e-12 relative; the strict upper triangle of L (NaN here) is never read.
TEST(TriangularInverseTest, MatchesEigensSolveOnEverySizeUpTo150) {
  std::mt19937 rng(9);
  for (int n = 1; n <= 150; ++n) {
    const Eigen::MatrixXd B = testing::gaussian(rng, n, n);
    const Eigen::MatrixXd H = B * B.transpose() / n + 0.1 * Eigen::MatrixXd::Identity(n, n);
    Eigen::MatrixXd L = Eigen::LLT<Eigen::MatrixXd>(H).matrixL();
    const Eigen::MatrixXd expected =
        L.triangularView<Eigen::Lower>().solve(Eigen::MatrixXd::Identity(n, n)).transpose();
    L.triangularView<Eigen::StrictlyUpper>().setConstant(std::nan(""));
    Eigen::MatrixXd U = Eigen::MatrixXd::Constant(n, n, 7.0);
    invertTransposedLower(L, U);
    EXPECT_LT((U - expected).norm(), 1e-12 * expected.norm()) << n;
    EXPECT_TRUE(U.triangularView<Eigen::StrictlyLower>().toDenseMatrix().isZero(0.0)) << n;
  }
}

}  // namespace
}  // namespace servowalk::qp
