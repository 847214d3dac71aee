// The G&I factors' fused step: appendThenSetNormal against append() then setNormal().
#include "servowalk/qp/active_set_factor.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <random>

#include "random_problems.hpp"
#include "servowalk/qp/nonzero_span.hpp"

namespace servowalk::qp {
namespace {

// Two factors from the same L⁻ᵀ take the same normals, the second appending each with the
// next one's products: the directions of every candidate (z, r and ‖d₂‖²) and the solution on
// the final active set agree to rounding. The rows are zero outside random spans (some not
// from column 0, so that the fused products read J from the span's first row), of either
// sign, and one is dependent on those before it, which is not appended.
TEST(ActiveSetFactorTest, AppendThenSetNormalMatchesAppendThenSetNormalInTurn) {
  std::mt19937 rng(21);
  for (const int n : {5, 8, 24, 70, 150}) {
    // Dense on a leading block and diagonal after it, as the controller's H: J's columns past
    // the block stay unit columns until a normal reaches them, so that a reflection leaves
    // those past its candidate's last nonzero.
    const int dense = (n + 1) / 2;
    const Eigen::MatrixXd M = testing::gaussian(rng, dense, dense);
    Eigen::MatrixXd H = Eigen::MatrixXd::Identity(n, n);
    H.topLeftCorner(dense, dense) += M * M.transpose();
    const Eigen::MatrixXd L = H.llt().matrixL();
    const Eigen::MatrixXd L_inverse_transpose =
        L.triangularView<Eigen::Lower>().solve(Eigen::MatrixXd::Identity(n, n)).transpose();
    const int q = std::min(n, 12);
    Eigen::MatrixXd rows = testing::gaussianInSpans(rng, q, n);
    rows.row(q / 2) = rows.row(0) - 2.0 * rows.row(1);
    ActiveSetFactor in_turn(n);
    ActiveSetFactor fused(n);
    in_turn.reset(L_inverse_transpose);
    fused.reset(L_inverse_transpose);
    const auto sign_of = [](int j) { return j % 3 == 0 ? -1.0 : 1.0; };
    const auto set = [&](ActiveSetFactor& factor, int j, bool append_first) {
      const Eigen::VectorXd row = rows.row(j).transpose();
      const NonzeroSpan span = alignedNonzeroSpan(rows.row(j));
      if (append_first) {
        factor.appendThenSetNormal(row, sign_of(j), span);
      } else {
        factor.setNormal(row, sign_of(j), span);
      }
    };
    set(in_turn, 0, false);
    set(fused, 0, false);
    for (int j = 0; j < q; ++j) {
      const double scale = 1.0 + in_turn.squaredNorm();
      ASSERT_NEAR(fused.nullSpaceSquaredNorm(), in_turn.nullSpaceSquaredNorm(), 1e-12 * scale)
          << n << " " << j;
      Eigen::VectorXd r_in_turn(j);
      Eigen::VectorXd r_fused(j);
      in_turn.dualDirection(r_in_turn);
      fused.dualDirection(r_fused);
      EXPECT_LT((r_fused - r_in_turn).lpNorm<Eigen::Infinity>(), 1e-10 * (1.0 + r_in_turn.norm()))
          << n << " " << j;
      const Eigen::VectorXd z = in_turn.primalDirection();
      EXPECT_LT((fused.primalDirection() - z).lpNorm<Eigen::Infinity>(), 1e-12 * (1.0 + z.norm()))
          << n << " " << j;
      if (j + 1 == q) {
        break;
      }
      const bool dependent = in_turn.nullSpaceSquaredNorm() < 1e-20 * scale;
      if (!dependent) {
        in_turn.append();
      }
      set(in_turn, j + 1, false);
      set(fused, j + 1, !dependent);
    }
    const int active = in_turn.activeCount();
    ASSERT_EQ(fused.activeCount(), active) << n;
    const Eigen::VectorXd g = testing::gaussian(rng, n, 1);
    const Eigen::VectorXd b = testing::gaussian(rng, active, 1);
    Eigen::VectorXd x_in_turn(n);
    Eigen::VectorXd x_fused(n);
    Eigen::VectorXd u_in_turn(active);
    Eigen::VectorXd u_fused(active);
    in_turn.solveOnActiveSet(g, b, x_in_turn, u_in_turn);
    fused.solveOnActiveSet(g, b, x_fused, u_fused);
    EXPECT_LT((x_fused - x_in_turn).lpNorm<Eigen::Infinity>(), 1e-10 * (1.0 + x_in_turn.norm()))
        << n;
    EXPECT_LT((u_fused - u_in_turn).lpNorm<Eigen::Infinity>(), 1e-10 * (1.0 + u_in_turn.norm()))
        << n;
  }
}

}  // namespace
}  // namespace servowalk::qp
