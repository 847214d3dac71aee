// The blocked one-vector substitution against Eigen's triangular solve, in all four forms.
#include "servowalk/qp/triangular_solve.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <random>

#include "random_problems.hpp"

namespace servowalk::qp {
namespace {

// The Cholesky factor of H = BBᵀ/n + 0.1·I (cond(L) ≤ about 10²), as the lower or the upper
// (Lᵀ) triangle of the top-left n×n block of a larger matrix, so that the column stride is not
// n and the block's other triangle and the rows below it hold NaN: none of them may be read.
Eigen::MatrixXd triangleInBlock(std::mt19937& rng, int n, Triangle triangle) {
  const Eigen::MatrixXd B = testing::gaussian(rng, n, n);
  const Eigen::MatrixXd H = B * B.transpose() / n + 0.1 * Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd L = Eigen::LLT<Eigen::MatrixXd>(H).matrixL();
  Eigen::MatrixXd storage = Eigen::MatrixXd::Constant(n + 3, n + 1, std::nan(""));
  auto block = storage.topLeftCorner(n, n);
  if (triangle == Triangle::kLower) {
    block.triangularView<Eigen::Lower>() = L;
  } else {
    block.triangularView<Eigen::Upper>() = L.transpose();
  }
  return storage;
}

// Eigen's solve of the same system, from a copy of the triangle with zeros elsewhere.
Eigen::VectorXd eigensSolve(const Eigen::MatrixXd& S, Triangle triangle, bool transpose,
                            const Eigen::VectorXd& b) {
  if (triangle == Triangle::kLower) {
    const Eigen::MatrixXd L = S.triangularView<Eigen::Lower>();
    return transpose ? Eigen::VectorXd(L.transpose().triangularView<Eigen::Upper>().solve(b))
                     : Eigen::VectorXd(L.triangularView<Eigen::Lower>().solve(b));
  }
  const Eigen::MatrixXd U = S.triangularView<Eigen::Upper>();
  return transpose ? Eigen::VectorXd(U.transpose().triangularView<Eigen::Lower>().solve(b))
                   : Eigen::VectorXd(U.triangularView<Eigen::Upper>().solve(b));
}

// Every size to 100 covers one short block alone, whole blocks, and a short block at either
// end (the first for a lower triangle, the last for an upper one).
TEST(TriangularSolveTest, MatchesEigensSolveInAllFourFormsOnEverySizeUpTo100) {
  std::mt19937 rng(21);
  for (const Triangle triangle : {Triangle::kLower, Triangle::kUpper}) {
    for (const bool transpose : {false, true}) {
      for (int n = 1; n <= 100; ++n) {
        const Eigen::MatrixXd storage = triangleInBlock(rng, n, triangle);
        const auto T = storage.topLeftCorner(n, n);
        Eigen::MatrixXd S = T;
        S = S.array().isNaN().select(0.0, S);
        const Eigen::VectorXd inverse_diagonal = S.diagonal().cwiseInverse();
        const Eigen::VectorXd b = testing::gaussian(rng, n, 1);
        const Eigen::VectorXd expected = eigensSolve(S, triangle, transpose, b);
        Eigen::VectorXd z = b;
        solveTriangularVector(T, triangle, transpose, inverse_diagonal, z);
        const int form = 2 * static_cast<int>(triangle) + static_cast<int>(transpose);
        EXPECT_LT((z - expected).norm(), 1e-13 * expected.norm()) << "form " << form << " n " << n;
      }
    }
  }
}

// On a segment of a longer vector (not on a packet boundary) only the segment changes.
TEST(TriangularSolveTest, SolvesInPlaceOnASegmentAndLeavesTheRestAsItIs) {
  std::mt19937 rng(4);
  const int n = 44;
  const Eigen::MatrixXd storage = triangleInBlock(rng, n, Triangle::kUpper);
  const auto T = storage.topLeftCorner(n, n);
  const Eigen::MatrixXd S = T.triangularView<Eigen::Upper>();
  const Eigen::VectorXd inverse_diagonal = S.diagonal().cwiseInverse();
  Eigen::VectorXd v = testing::gaussian(rng, n + 5, 1);
  const Eigen::VectorXd before = v;
  solveTriangularVector(T, Triangle::kUpper, false, inverse_diagonal, v.segment(3, n));
  const Eigen::VectorXd expected = eigensSolve(S, Triangle::kUpper, false, before.segment(3, n));
  EXPECT_LT((v.segment(3, n) - expected).norm(), 1e-13 * expected.norm());
  EXPECT_EQ(v.head(3), before.head(3));
  EXPECT_EQ(v.tail(2), before.tail(2));
}

}  // namespace
}  // namespace servowalk::qp
