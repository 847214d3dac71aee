#include "servowalk/qp/hessian_product.hpp"

namespace servowalk::qp {

void multiplyHessian(const Eigen::MatrixXd& H_full, Eigen::Index dense, const Eigen::VectorXd& x,
                     Eigen::Ref<Eigen::VectorXd> y) {
  const Eigen::Index tail = H_full.rows() - dense;
  y.head(dense).noalias() = H_full.topLeftCorner(dense, dense) * x.head(dense);
  y.tail(tail) = H_full.diagonal().tail(tail).cwiseProduct(x.tail(tail));
}

void symmetrizeFromLower(const Eigen::MatrixXd& H, Eigen::Index dense, Eigen::MatrixXd& H_full) {
  const auto block = H.topLeftCorner(dense, dense);
  H_full.topLeftCorner(dense, dense).triangularView<Eigen::Lower>() = block;
  H_full.topLeftCorner(dense, dense).triangularView<Eigen::StrictlyUpper>() = block.transpose();
  const Eigen::Index tail = H.rows() - dense;
  H_full.diagonal().tail(tail) = H.diagonal().tail(tail);
}

}  // namespace servowalk::qp
