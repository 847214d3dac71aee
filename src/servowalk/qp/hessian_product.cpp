#include "servowalk/qp/hessian_product.hpp"

namespace servowalk::qp {

void multiplyHessian(const Eigen::MatrixXd& H_full, Eigen::Index dense, const Eigen::VectorXd& x,
                     Eigen::Ref<Eigen::VectorXd> y) {
  const Eigen::Index tail = H_full.rows() - dense;
  y.head(dense).noalias() = H_full.topLeftCorner(dense, dense) * x.head(dense);
  y.tail(tail) = H_full.diagonal().tail(tail).cwiseProduct(x.tail(tail));
}

void symmetrizeFromLower(const Eigen::MatrixXd& H, Eigen::MatrixXd& H_full) {
  H_full.triangularView<Eigen::Lower>() = H;
  H_full.triangularView<Eigen::StrictlyUpper>() = H.transpose();
}

}  // namespace servowalk::qp
