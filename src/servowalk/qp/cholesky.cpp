#include "servowalk/qp/cholesky.hpp"

#include <Eigen/Cholesky>
#include <algorithm>

namespace servowalk::qp {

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
  Eigen::Ref<Eigen::MatrixXd> leading = H.topLeftCorner(dense, dense);
  const Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>, Eigen::Lower> llt(leading);
  return llt.info() == Eigen::Success ? dense : -1;
}

void solveLowerInPlace(const Eigen::Ref<const Eigen::MatrixXd>& L, Eigen::Index dense,
                       Eigen::Ref<Eigen::MatrixXd> X) {
  constexpr Eigen::Index kBlock = 32;
  for (Eigen::Index k = 0; k < dense; k += kBlock) {
    const Eigen::Index b = std::min(kBlock, dense - k);
    L.block(k, k, b, b).triangularView<Eigen::Lower>().solveInPlace(X.middleRows(k, b));
    const Eigen::Index rest = dense - k - b;
    if (rest > 0) {
      X.middleRows(k + b, rest).noalias() -= L.block(k + b, k, rest, b) * X.middleRows(k, b);
    }
  }
  const Eigen::Index n = L.rows();
  X.bottomRows(n - dense).array().colwise() /= L.diagonal().tail(n - dense).array();
}

}  // namespace servowalk::qp
