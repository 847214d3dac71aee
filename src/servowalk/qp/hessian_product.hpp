#pragma once

#include <Eigen/Core>

namespace servowalk::qp {

// y = H x for a symmetric H whose lower triangle is read and whose rows from `dense` on are
// diagonal (cholesky.hpp's denseLeadingSize): Eigen's selfadjoint product on the leading block,
// a scaling on the tail.
inline void multiplyHessian(const Eigen::MatrixXd& H, Eigen::Index dense, const Eigen::VectorXd& x,
                            Eigen::Ref<Eigen::VectorXd> y) {
  const Eigen::Index tail = H.rows() - dense;
  y.head(dense).noalias() =
      H.topLeftCorner(dense, dense).selfadjointView<Eigen::Lower>() * x.head(dense);
  y.tail(tail) = H.diagonal().tail(tail).cwiseProduct(x.tail(tail));
}

}  // namespace servowalk::qp
