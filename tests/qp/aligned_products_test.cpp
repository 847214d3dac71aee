// The products on aligned column and row blocks against Eigen's own, at every length (a
// multiple of 8) up to 176 entries: those up to 160 have a compile-time length, the others not.
#include "servowalk/qp/aligned_products.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "random_problems.hpp"

namespace servowalk::qp {
namespace {

// A block of an aligned matrix: rows r..r+h (r and h multiples of 8), columns c..c+k. The
// first trial takes every row, so that each length up to 176 is met (past 160 the kernels'
// length is known at run time only).
struct Block {
  int r, c, h, k;
};

Block randomBlock(std::mt19937& rng, int rows, int cols, int trial) {
  const int c = std::uniform_int_distribution<int>(0, cols - 1)(rng);
  if (trial == 0) {
    return {0, c, rows, cols - c};
  }
  const int r = 8 * std::uniform_int_distribution<int>(0, rows / 8 - 1)(rng);
  const int h = 8 * std::uniform_int_distribution<int>(1, (rows - r) / 8)(rng);
  return {r, c, h, cols - c};
}

// Calls check(rng, rows, cols, block, where) for 4 random blocks of matrices of every padded
// height from 8 to 176 and 1–40 columns, `where` naming the case for a failure's message.
template <typename Check>
void forEachBlock(unsigned seed, Check check) {
  std::mt19937 rng(seed);
  for (int rows = 8; rows <= 176; rows += 8) {
    for (int trial = 0; trial < 4; ++trial) {
      const int cols = std::uniform_int_distribution<int>(1, 40)(rng);
      const Block b = randomBlock(rng, rows, cols, trial);
      const std::string where = std::to_string(rows) + "x" + std::to_string(cols) + " from (" +
                                std::to_string(b.r) + ", " + std::to_string(b.c) + "), " +
                                std::to_string(b.h) + " long";
      check(rng, rows, cols, b, where);
    }
  }
}

// Each entry is one multiply-subtract either way (fused or not), a few eps apart; the bound,
// 1e-15·(1 + ‖expected‖_F), is far below the O(1) error of a column skipped or misplaced.
TEST(AlignedProductsTest, OuterProductMatchesEigensOnTheBlockAndLeavesTheRestAlone) {
  forEachBlock(11, [](std::mt19937& rng, int rows, int cols, Block b, const std::string& where) {
    Eigen::MatrixXd M = testing::gaussian(rng, rows, cols);
    const Eigen::VectorXd w = testing::gaussian(rng, rows, 1);
    const Eigen::VectorXd v = testing::gaussian(rng, b.k, 1);
    Eigen::MatrixXd expected = M;
    expected.block(b.r, b.c, b.h, b.k).noalias() -= w.head(b.h) * v.transpose();
    subtractAlignedOuterProduct(w, v, M, b.r, b.c, b.h);
    EXPECT_LT((M - expected).lpNorm<Eigen::Infinity>(), 1e-15 * (1.0 + expected.norm())) << where;
  });
}

// Sums of up to 176 products in another order than Eigen's: within 1e-14·(1 + ‖M‖_F‖x‖).
TEST(AlignedProductsTest, ColumnProductsMatchEigens) {
  forEachBlock(12, [](std::mt19937& rng, int rows, int cols, Block b, const std::string& where) {
    const Eigen::MatrixXd M = testing::gaussian(rng, rows, cols);
    const auto block = M.block(b.r, b.c, b.h, b.k);
    const Eigen::VectorXd x_rows = testing::gaussian(rng, b.h, 1);
    const Eigen::VectorXd x_cols = testing::gaussian(rng, b.k, 1);
    const double s = std::normal_distribution<double>()(rng);
    Eigen::VectorXd y_cols(b.k);
    multiplyAlignedTranspose(M, b.r, b.c, b.h, x_rows.data(), s, y_cols);
    Eigen::VectorXd y_rows(b.h);
    multiplyAligned(M, b.r, b.c, b.h, x_cols, y_rows.data());
    const Eigen::VectorXd expected_cols = s * (block.transpose() * x_rows);
    const Eigen::VectorXd expected_rows = block * x_cols;
    const double scale = 1.0 + M.norm() * (x_rows.norm() + x_cols.norm()) * (1.0 + std::abs(s));
    EXPECT_LT((y_cols - expected_cols).lpNorm<Eigen::Infinity>(), 1e-14 * scale) << where;
    EXPECT_LT((y_rows - expected_rows).lpNorm<Eigen::Infinity>(), 1e-14 * scale) << where;
  });
}

// The same on the rows of a row-major matrix: the block is drawn transposed, its rows being
// M's columns.
TEST(AlignedProductsTest, RowProductsMatchEigens) {
  forEachBlock(13, [](std::mt19937& rng, int cols, int rows, Block b, const std::string& where) {
    const RowMajorMatrix M = testing::gaussian(rng, rows, cols);
    const Eigen::VectorXd x = testing::gaussian(rng, cols, 1);
    Eigen::VectorXd y(b.k);
    multiplyAlignedRows(M, b.c, b.r, b.h, &x(b.r), y);
    const Eigen::VectorXd expected = M.block(b.c, b.r, b.k, b.h) * x.segment(b.r, b.h);
    EXPECT_LT((y - expected).lpNorm<Eigen::Infinity>(), 1e-14 * (1.0 + M.norm() * x.norm()))
        << where;
  });
}

// Single precision: each entry of y is within the rounding error bound of an h-term dot
// product whose terms are rounded too, γ_{h+2} Σ|f_j x_j| (Higham 2002, §3.1, with
// γ_k = ku/(1 − ku), u = 2⁻²⁴), whatever the order of the sums, plus what underflow may add: at
// most η = 2⁻¹⁵⁰ to each rounding of a product or sum (§2.1). F and x are exact here (the
// rounding of C happens before), so that the bound is on the products and sums alone; a row
// read at a wrong offset or a sum lost is off by O(‖f‖‖x‖).
TEST(AlignedProductsTest, SingleRowProductsAreWithinTheRoundingBound) {
  constexpr double kUnitRoundoff = 0x1p-24;
  constexpr double kUnderflow = 0x1p-150;
  forEachBlock(14, [&](std::mt19937& rng, int cols, int rows, Block b, const std::string& where) {
    const SingleRowMajorMatrix F = testing::gaussian(rng, rows, cols).cast<float>();
    const Eigen::VectorXf x = testing::gaussian(rng, cols, 1).cast<float>();
    Eigen::VectorXf y = Eigen::VectorXf::Constant(b.k, 1e30F);
    multiplyAlignedRows(F, b.c, b.r, b.h, &x(b.r), y);
    const double h = b.h;
    const double gamma = (h + 2.0) * kUnitRoundoff / (1.0 - (h + 2.0) * kUnitRoundoff);
    for (int i = 0; i < b.k; ++i) {
      const Eigen::VectorXd f = F.row(b.c + i).segment(b.r, b.h).cast<double>().transpose();
      const Eigen::VectorXd xs = x.segment(b.r, b.h).cast<double>();
      const double bound = gamma * f.cwiseAbs().dot(xs.cwiseAbs()) + kUnderflow * 2.0 * h;
      EXPECT_LE(std::abs(static_cast<double>(y(i)) - f.dot(xs)), bound) << where << " " << i;
    }
  });
}

TEST(AlignedProductsTest, EmptyProductsWriteZeros) {
  const Eigen::MatrixXd M = Eigen::MatrixXd::Ones(16, 4);
  Eigen::VectorXd y = Eigen::VectorXd::Constant(16, 7.0);
  multiplyAligned(M, 0, 4, 16, Eigen::VectorXd(0), y.data());
  EXPECT_EQ(y, Eigen::VectorXd::Zero(16));
  Eigen::VectorXd d = Eigen::VectorXd::Constant(4, 7.0);
  const Eigen::VectorXd x = Eigen::VectorXd::Ones(16);
  multiplyAlignedTranspose(M, 0, 0, 0, x.data(), 1.0, d);
  EXPECT_EQ(d, Eigen::VectorXd::Zero(4));
}

}  // namespace
}  // namespace servowalk::qp
