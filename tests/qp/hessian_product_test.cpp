// The product with H's dense block and diagonal tail, against Eigen's product with the
// selfadjoint view of all of H's lower triangle.
#include "servowalk/qp/hessian_product.hpp"

#include <gtest/gtest.h>

#include <random>

#include "random_problems.hpp"

namespace servowalk::qp {
namespace {

// Both are sums of the same n products in a different order: 1e-13 relative to ‖H‖‖x‖ is
// n·eps with room.
TEST(HessianProductTest, MatchesTheSelfadjointProductOnEverySizeUpTo150) {
  std::mt19937 rng(7);
  for (int n = 1; n <= 150; ++n) {
    const int dense = std::uniform_int_distribution<int>(0, n)(rng);
    Eigen::MatrixXd H = testing::gaussian(rng, n, n);
    H.bottomLeftCorner(n - dense, dense).setZero();
    for (int i = dense; i < n; ++i) {
      H.row(i).segment(dense, i - dense).setZero();
    }
    // The strict upper triangle is never read.
    H.triangularView<Eigen::StrictlyUpper>().setConstant(std::nan(""));
    const Eigen::VectorXd x = testing::gaussian(rng, n, 1);
    Eigen::VectorXd y(n);
    multiplyHessian(H, dense, x, y);
    const Eigen::VectorXd expected = H.selfadjointView<Eigen::Lower>() * x;
    const Eigen::MatrixXd H_lower = H.triangularView<Eigen::Lower>();
    EXPECT_LT((y - expected).norm(), 1e-13 * H_lower.norm() * x.norm()) << n << " " << dense;
  }
}

}  // namespace
}  // namespace servowalk::qp
