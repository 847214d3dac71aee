#include "servowalk/qp/cholesky.hpp"

#include <algorithm>
#include <cmath>

#include "servowalk/qp/aligned_products.hpp"
#include "servowalk/qp/padding.hpp"

namespace servowalk::qp {
namespace {

// A = L Lᵀ in place on the lower triangle, left-looking (Golub & Van Loan 2013, §4.2, the
// gaxpy Cholesky): column j is A(j:n, j) − L(j:n, 0:j) L(j, 0:j)ᵀ, one matrix-vector product,
// scaled by its first entry's square root. At n ≤ 70 it is about twice as fast as Eigen's
// blocked LLT. False if a pivot is not positive (or NaN).
bool factorDenseInPlace(Eigen::Ref<Eigen::MatrixXd> A) {
  const Eigen::Index n = A.rows();
  for (Eigen::Index j = 0; j < n; ++j) {
    auto column = A.col(j).tail(n - j);
    if (j > 0) {
      column.noalias() -= A.block(j, 0, n - j, j) * A.row(j).head(j).transpose();
    }
    const double pivot = column(0);
    if (!(pivot > 0.0)) {
      return false;
    }
    column /= std::sqrt(pivot);
  }
  return true;
}

}  // namespace

Eigen::Index denseLeadingSize(const Eigen::Ref<const Eigen::MatrixXd>& H) {
  // 1 + the last row with an entry left of its diagonal, found column by column from the
  // bottom (contiguous in memory), each column's scan stopping at that row.
  const Eigen::Index n = H.rows();
  Eigen::Index last = -1;
  for (Eigen::Index j = 0; j + 1 < n; ++j) {
    for (Eigen::Index i = n - 1; i > std::max(j, last); --i) {
      if (H(i, j) != 0.0) {
        last = i;
        break;
      }
    }
  }
  return last + 1;
}

Eigen::Index choleskyInPlace(Eigen::Ref<Eigen::MatrixXd> H) {
  const Eigen::Index dense = denseLeadingSize(H);
  const Eigen::Index n = H.rows();
  auto tail = H.diagonal().tail(n - dense);
  if (!(tail.array() > 0.0).all()) {
    return -1;
  }
  tail = tail.cwiseSqrt();
  return factorDenseInPlace(H.topLeftCorner(dense, dense)) ? dense : -1;
}

void solveLowerInPlace(const Eigen::Ref<const Eigen::MatrixXd>& L, Eigen::Index dense,
                       Eigen::MatrixXd& X, Eigen::Index q, Eigen::VectorXd& w, Eigen::VectorXd& v) {
  // Column-oriented forward substitution (Golub & Van Loan 2013, §3.1): row k of X is final
  // once divided by L(k, k), and then leaves L(k+1:, k) times itself in the rows below, one
  // rank-one update on whole packets from the aligned start of row k + 1.
  const Eigen::Index end = paddedSize(static_cast<int>(dense));
  for (Eigen::Index k = 0; k < dense; ++k) {
    const double inverse_pivot = 1.0 / L(k, k);
    for (Eigen::Index j = 0; j < q; ++j) {
      v(j) = X(k, j) * inverse_pivot;
      X(k, j) = v(j);
    }
    const Eigen::Index below = dense - k - 1;
    if (below == 0) {
      continue;
    }
    const Eigen::Index r = alignedStart(static_cast<int>(k + 1));
    w.head(end - r).setZero();
    w.segment(k + 1 - r, below) = L.col(k).segment(k + 1, below);
    subtractAlignedOuterProduct(w, v.head(q), X, r, 0, end - r);
  }
  const Eigen::Index n = L.rows();
  X.block(dense, 0, n - dense, q).array().colwise() /= L.diagonal().tail(n - dense).array();
}

void solveLowerVectorInPlace(const Eigen::Ref<const Eigen::MatrixXd>& L, Eigen::Index dense,
                             Eigen::Ref<Eigen::VectorXd> x) {
  const Eigen::Index tail = L.rows() - dense;
  L.topLeftCorner(dense, dense).triangularView<Eigen::Lower>().solveInPlace(x.head(dense));
  x.tail(tail).array() /= L.diagonal().tail(tail).array();
}

void solveLowerTransposedVectorInPlace(const Eigen::Ref<const Eigen::MatrixXd>& L,
                                       Eigen::Index dense, Eigen::Ref<Eigen::VectorXd> x) {
  const Eigen::Index tail = L.rows() - dense;
  L.topLeftCorner(dense, dense)
      .triangularView<Eigen::Lower>()
      .transpose()
      .solveInPlace(x.head(dense));
  x.tail(tail).array() /= L.diagonal().tail(tail).array();
}

}  // namespace servowalk::qp
