#include "servowalk/qp/triangular_inverse.hpp"

namespace servowalk::qp {

void invertTransposedLower(const Eigen::Ref<const Eigen::MatrixXd>& L,
                           Eigen::Ref<Eigen::MatrixXd> U) {
  // U(0:i, 0:i) has a zero strict lower triangle, so a plain product reads only its upper one.
  U.setZero();
  for (Eigen::Index i = 0; i < L.rows(); ++i) {
    const double inverse_pivot = 1.0 / L(i, i);
    if (i > 0) {
      U.col(i).head(i).noalias() = U.topLeftCorner(i, i) * L.row(i).head(i).transpose();
      U.col(i).head(i) *= -inverse_pivot;
    }
    U(i, i) = inverse_pivot;
  }
}

}  // namespace servowalk::qp
