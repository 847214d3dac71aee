// The rank-one update on aligned column blocks against Eigen's outer product.
#include "servowalk/qp/aligned_outer_product.hpp"

#include <gtest/gtest.h>

#include <random>

#include "random_problems.hpp"

namespace servowalk::qp {
namespace {

// Each entry is one multiply-subtract either way (fused or not), a few eps apart; the bound,
// 1e-15·(1 + ‖expected‖_F), is far below the O(1) error of a column skipped or misplaced.
TEST(AlignedOuterProductTest, MatchesEigensOuterProductOnTheBlockAndLeavesTheRestAlone) {
  std::mt19937 rng(11);
  for (int rows = 8; rows <= 160; rows += 8) {
    for (int trial = 0; trial < 4; ++trial) {
      const int cols = std::uniform_int_distribution<int>(1, 40)(rng);
      const int r = 8 * std::uniform_int_distribution<int>(0, rows / 8 - 1)(rng);
      const int c = std::uniform_int_distribution<int>(0, cols - 1)(rng);
      const int h = 8 * std::uniform_int_distribution<int>(1, (rows - r) / 8)(rng);
      Eigen::MatrixXd M = testing::gaussian(rng, rows, cols);
      const Eigen::VectorXd w = testing::gaussian(rng, rows, 1);
      const Eigen::VectorXd v = testing::gaussian(rng, cols - c, 1);
      Eigen::MatrixXd expected = M;
      expected.block(r, c, h, cols - c).noalias() -= w.head(h) * v.transpose();
      subtractAlignedOuterProduct(w, v, M, r, c, h);
      EXPECT_LT((M - expected).lpNorm<Eigen::Infinity>(), 1e-15 * (1.0 + expected.norm()))
          << rows << " " << cols << " " << r << " " << c << " " << h;
    }
  }
}

}  // namespace
}  // namespace servowalk::qp
