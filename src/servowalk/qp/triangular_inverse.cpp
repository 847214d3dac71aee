#include "servowalk/qp/triangular_inverse.hpp"

namespace servowalk::qp {
namespace {

// Below this size the blocks are solved column by column: Lᵀ(0:j, 0:j) U(0:j, j) = e_j.
constexpr Eigen::Index kBaseSize = 16;

void invertColumns(const Eigen::Ref<const Eigen::MatrixXd>& L, Eigen::Ref<Eigen::MatrixXd> U) {
  U.setZero();
  for (Eigen::Index j = 0; j < L.rows(); ++j) {
    auto column = U.col(j).head(j + 1);
    column(j) = 1.0;
    L.topLeftCorner(j + 1, j + 1).triangularView<Eigen::Lower>().transpose().solveInPlace(column);
  }
}

}  // namespace

void invertTransposedLower(const Eigen::Ref<const Eigen::MatrixXd>& L,
                           Eigen::Ref<Eigen::MatrixXd> U, Eigen::Ref<Eigen::MatrixXd> workspace) {
  const Eigen::Index n = L.rows();
  if (n <= kBaseSize) {
    invertColumns(L, U);
    return;
  }
  const Eigen::Index h = n / 2;
  const Eigen::Index k = n - h;
  invertTransposedLower(L.topLeftCorner(h, h), U.topLeftCorner(h, h), workspace);
  invertTransposedLower(L.bottomRightCorner(k, k), U.bottomRightCorner(k, k), workspace);
  U.bottomLeftCorner(k, h).setZero();
  auto product = workspace.topLeftCorner(h, k);
  product.noalias() = L.bottomLeftCorner(k, h).transpose() *
                      U.bottomRightCorner(k, k).triangularView<Eigen::Upper>();
  auto corner = U.topRightCorner(h, k);
  corner.noalias() = U.topLeftCorner(h, h).triangularView<Eigen::Upper>() * product;
  corner = -corner;
}

}  // namespace servowalk::qp
