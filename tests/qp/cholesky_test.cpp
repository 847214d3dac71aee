// The Cholesky factorisation that factors a trailing diagonal block as a diagonal, and the
// lower-triangular solve that uses it, against Eigen's dense LLT and triangular solve.
#include "servowalk/qp/cholesky.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <random>

#include "random_problems.hpp"
#include "servowalk/qp/padding.hpp"

namespace servowalk::qp {
namespace {

// A symmetric positive definite n×n matrix whose rows from `dense` on are diagonal.
Eigen::MatrixXd structuredSpd(std::mt19937& rng, int n, int dense) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd B = Eigen::MatrixXd::NullaryExpr(dense, dense, [&] { return normal(rng); });
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
  H.topLeftCorner(dense, dense) = B * B.transpose();
  H.diagonal().array() += 0.1;
  for (int i = dense; i < n; ++i) {
    H(i, i) = 0.5 + std::abs(normal(rng));
  }
  return H;
}

TEST(CholeskyTest, FindsTheDiagonalTailAndFactorsLikeEigensLlt) {
  std::mt19937 rng(3);
  for (const auto& [n, dense] : std::vector<std::pair<int, int>>{
           {1, 1}, {1, 0}, {5, 0}, {5, 5}, {70, 38}, {72, 40}, {36, 36}, {150, 100}}) {
    const Eigen::MatrixXd H = structuredSpd(rng, n, dense);
    Eigen::MatrixXd L = testing::paddedCopy(H);
    // A dense block's last row may itself be decoupled (dense 1 is then 0).
    const Eigen::Index expected = denseLeadingSize(H);
    EXPECT_LE(expected, dense);
    EXPECT_GE(expected, dense - 1);
    ASSERT_EQ(choleskyInPlace(L, n), expected) << n << " " << dense;
    const Eigen::MatrixXd L_lower = L.topRows(n).triangularView<Eigen::Lower>();
    EXPECT_LT((L_lower * L_lower.transpose() - H).norm(), 1e-10 * H.norm()) << n << " " << dense;
    const Eigen::MatrixXd L_eigen = Eigen::LLT<Eigen::MatrixXd>(H).matrixL();
    EXPECT_LT((L_lower - L_eigen).norm(), 1e-10 * L_eigen.norm()) << n << " " << dense;
  }
}

// On every size 1…150, a diagonal matrix with up to 3 entries left of the diagonal at random
// places, one of them possibly −0 (which counts as zero), and NaN above the diagonal (which
// is not read): the size is 1 + the last row holding a nonzero, as brute force finds it.
TEST(CholeskyTest, DenseLeadingSizeIsOnePastTheLastRowWithAnOffDiagonalEntry) {
  std::mt19937 rng(8);
  for (int n = 1; n <= 150; ++n) {
    for (int trial = 0; trial < 8; ++trial) {
      Eigen::MatrixXd H = Eigen::MatrixXd::Identity(n, n);
      H.triangularView<Eigen::StrictlyUpper>().setConstant(std::nan(""));
      const int entries = std::uniform_int_distribution<int>(0, n > 1 ? 3 : 0)(rng);
      for (int e = 0; e < entries; ++e) {
        const int i = std::uniform_int_distribution<int>(1, n - 1)(rng);
        const int j = std::uniform_int_distribution<int>(0, i - 1)(rng);
        H(i, j) = e == 2 ? -0.0 : 1e-300 * (1 + e);
      }
      Eigen::Index expected = 0;
      for (Eigen::Index i = 0; i < n; ++i) {
        for (Eigen::Index j = 0; j < i; ++j) {
          if (H(i, j) != 0.0) {
            expected = i + 1;
          }
        }
      }
      EXPECT_EQ(denseLeadingSize(H), expected) << n << " " << trial;
    }
  }
}

// Every size 1…150 with a random dense block: the left-looking kernel against Eigen's LLT. With
// H = BBᵀ + 0.1·I (cond(H) ≤ about 10⁴ here) two backward-stable factorisations agree to far
// better than 1e-10, relative.
TEST(CholeskyTest, FactorsLikeEigensLltOnEverySizeUpTo150) {
  std::mt19937 rng(6);
  for (int n = 1; n <= 150; ++n) {
    const int dense = std::uniform_int_distribution<int>(0, n)(rng);
    const Eigen::MatrixXd H = structuredSpd(rng, n, dense);
    Eigen::MatrixXd L = testing::paddedCopy(H);
    ASSERT_GE(choleskyInPlace(L, n), 0) << n << " " << dense;
    const Eigen::MatrixXd L_lower = L.topRows(n).triangularView<Eigen::Lower>();
    const Eigen::MatrixXd L_eigen = Eigen::LLT<Eigen::MatrixXd>(H).matrixL();
    EXPECT_LT((L_lower - L_eigen).norm(), 1e-10 * L_eigen.norm()) << n << " " << dense;
    EXPECT_LT((L_lower * L_lower.transpose() - H).norm(), 1e-12 * H.norm()) << n << " " << dense;
  }
}

TEST(CholeskyTest, ReportsANonPositiveDefiniteBlockOrTail) {
  std::mt19937 rng(4);
  Eigen::MatrixXd tail_zero = testing::paddedCopy(structuredSpd(rng, 10, 6));
  tail_zero(8, 8) = 0.0;
  EXPECT_EQ(choleskyInPlace(tail_zero, 10), -1);
  Eigen::MatrixXd tail_negative = testing::paddedCopy(structuredSpd(rng, 10, 6));
  tail_negative(9, 9) = -1.0;
  EXPECT_EQ(choleskyInPlace(tail_negative, 10), -1);
  Eigen::MatrixXd block_indefinite = testing::paddedCopy(structuredSpd(rng, 10, 6));
  block_indefinite(2, 2) = -5.0;
  EXPECT_EQ(choleskyInPlace(block_indefinite, 10), -1);
}

// A NaN pivot is not positive, in the dense block and in the tail alike.
TEST(CholeskyTest, ReportsANanPivot) {
  std::mt19937 rng(9);
  for (const int i : {0, 5, 12, 19}) {
    Eigen::MatrixXd L = testing::paddedCopy(structuredSpd(rng, 20, 16));
    L(i, i) = std::nan("");
    EXPECT_EQ(choleskyInPlace(L, 20), -1) << i;
  }
}

// The panels work on whole blocks of kPaddedRows rows: on every size 1…40 and every dense
// block, with storage one block deeper than padded and 7 everywhere outside H's lower triangle,
// only the factor is written, and the dense block's padding rows past n (scratch); the rest keeps
// its 7s.
TEST(CholeskyTest, WritesOnlyTheFactorAndTheDenseBlocksPaddingRows) {
  std::mt19937 rng(10);
  for (int n = 1; n <= 40; ++n) {
    for (int dense = 0; dense <= n; ++dense) {
      const Eigen::MatrixXd H = structuredSpd(rng, n, dense);
      Eigen::MatrixXd L = Eigen::MatrixXd::Constant(paddedSize(n) + kPaddedRows, n, 7.0);
      L.topRows(n).triangularView<Eigen::Lower>() = H;
      const Eigen::MatrixXd before = L;
      const Eigen::Index k = choleskyInPlace(L, n);
      ASSERT_GE(k, 0) << n << " " << dense;
      const Eigen::Index scratch_end = paddedSize(static_cast<int>(k));
      for (Eigen::Index j = 0; j < n; ++j) {
        for (Eigen::Index i = 0; i < L.rows(); ++i) {
          const bool scratch = j < k && i >= n && i < scratch_end;
          if (!scratch && (i < j || i >= n)) {
            EXPECT_EQ(L(i, j), before(i, j)) << n << " " << dense << " " << i << " " << j;
          }
        }
      }
      const Eigen::MatrixXd L_lower = L.topRows(n).triangularView<Eigen::Lower>();
      EXPECT_LT((L_lower * L_lower.transpose() - H).norm(), 1e-12 * H.norm()) << n << " " << dense;
      // The zeros left of the tail's diagonal stay zero.
      EXPECT_TRUE(L.block(k, 0, n - k, k).isZero(0.0)) << n << " " << dense;
    }
  }
}

// L⁻¹X by blocks of 8 rows on every size 1…150 with a random dense block (whole and partial
// last blocks, none at all), against Eigen's triangular solve with the whole L.
TEST(CholeskyTest, SolveMatchesEigensTriangularSolveOnEverySizeUpTo150) {
  std::mt19937 rng(5);
  std::normal_distribution<double> normal;
  for (int n = 1; n <= 150; ++n) {
    const int dense = std::uniform_int_distribution<int>(0, n)(rng);
    Eigen::MatrixXd L = testing::paddedCopy(structuredSpd(rng, n, dense));
    const Eigen::Index k = choleskyInPlace(L, n);
    ASSERT_GE(k, 0);
    const Eigen::MatrixXd B = Eigen::MatrixXd::NullaryExpr(n, 44, [&] { return normal(rng); });
    // Padded columns, and more of them than the q solved, which must be left as they are.
    Eigen::MatrixXd X = Eigen::MatrixXd::Zero(paddedSize(n), 50);
    X.topLeftCorner(n, 44) = B;
    X.rightCols(6).setConstant(7.0);
    Eigen::MatrixXd panel(paddedSize(n), kPaddedRows);
    solveLowerInPlace(L.topRows(n), k, L.diagonal().cwiseInverse(), X, 44, panel);
    const Eigen::MatrixXd expected = L.topRows(n).triangularView<Eigen::Lower>().solve(B);
    EXPECT_LT((X.topLeftCorner(n, 44) - expected).norm(), 1e-10 * expected.norm())
        << n << " " << dense;
    EXPECT_TRUE(X.bottomLeftCorner(paddedSize(n) - n, 44).isZero(0.0)) << n << " " << dense;
    EXPECT_TRUE((X.rightCols(6).array() == 7.0).all()) << n << " " << dense;
  }
}

// The one-vector solves with L and Lᵀ on every size 1…150 with a random dense block, against
// Eigen's triangular solves with the whole L (same tolerance as above).
TEST(CholeskyTest, VectorSolvesMatchEigensOnEverySizeUpTo150) {
  std::mt19937 rng(8);
  std::normal_distribution<double> normal;
  for (int n = 1; n <= 150; ++n) {
    const int dense = std::uniform_int_distribution<int>(0, n)(rng);
    Eigen::MatrixXd L = testing::paddedCopy(structuredSpd(rng, n, dense));
    const Eigen::Index k = choleskyInPlace(L, n);
    ASSERT_GE(k, 0);
    const Eigen::VectorXd b = Eigen::VectorXd::NullaryExpr(n, [&] { return normal(rng); });
    const Eigen::VectorXd inverse_diagonal = L.diagonal().cwiseInverse();
    Eigen::VectorXd x = b;
    solveLowerVectorInPlace(L.topRows(n), k, inverse_diagonal, false, x);
    const Eigen::VectorXd expected = L.topRows(n).triangularView<Eigen::Lower>().solve(b);
    EXPECT_LT((x - expected).norm(), 1e-10 * expected.norm()) << n << " " << dense;
    x = b;
    solveLowerVectorInPlace(L.topRows(n), k, inverse_diagonal, true, x);
    const Eigen::VectorXd expected_transposed =
        L.topRows(n).triangularView<Eigen::Lower>().transpose().solve(b);
    EXPECT_LT((x - expected_transposed).norm(), 1e-10 * expected_transposed.norm())
        << n << " " << dense;
  }
}

}  // namespace
}  // namespace servowalk::qp
