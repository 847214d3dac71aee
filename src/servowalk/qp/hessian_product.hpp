#pragma once

#include <Eigen/Core>

namespace servowalk::qp {

// y = H x (y of H's size) for a symmetric H stored in full (both triangles) whose rows from `dense`
// on are diagonal (cholesky.hpp's denseLeadingSize): a plain matrix-vector product on the leading
// block, which runs about three times as fast as Eigen's product with a selfadjoint view of
// one triangle, and a scaling on the tail.
void multiplyHessian(const Eigen::MatrixXd& H_full, Eigen::Index dense, const Eigen::VectorXd& x,
                     Eigen::Ref<Eigen::VectorXd> y);

// The part of H_full that multiplyHessian reads: H's leading dense×dense block with its strict
// upper triangle taken from the lower one, and the diagonal after it (H's lower triangle read).
void symmetrizeFromLower(const Eigen::MatrixXd& H, Eigen::Index dense, Eigen::MatrixXd& H_full);

}  // namespace servowalk::qp
