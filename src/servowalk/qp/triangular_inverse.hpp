#pragma once

#include <Eigen/Core>

namespace servowalk::qp {

// U = L⁻ᵀ for a lower triangular L (n×n), written to the upper triangle of U (its strict
// lower triangle is zeroed). Column i of U is row i of L⁻¹, which forward substitution gives
// from the rows before it: U(0:i, i) = −U(0:i, 0:i) L(i, 0:i)ᵀ / L(i, i), U(i, i) = 1/L(i, i)
// (from L⁻¹L = I, row i), one matrix-vector product per column, which at the solver's sizes
// beats Eigen's triangular solve of the identity (BM_Inverse* in bench/qp/kernel_bench.cpp).
// Nothing is allocated.
void invertTransposedLower(const Eigen::Ref<const Eigen::MatrixXd>& L,
                           Eigen::Ref<Eigen::MatrixXd> U);

}  // namespace servowalk::qp
