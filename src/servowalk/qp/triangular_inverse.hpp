#pragma once

#include <Eigen/Core>

namespace servowalk::qp {

// U = L⁻ᵀ for a lower triangular L (n×n), written to the upper triangle of U (its strict
// lower triangle is zeroed). Recursive on 2×2 blocks, L = [A 0; B C]:
//   L⁻ᵀ = [A⁻ᵀ  −A⁻ᵀ Bᵀ C⁻ᵀ; 0  C⁻ᵀ],
// so that most of the n³/6 multiply-adds run as matrix products. `workspace` must be at least
// ⌈n/2⌉×⌈n/2⌉; nothing is allocated.
void invertTransposedLower(const Eigen::Ref<const Eigen::MatrixXd>& L,
                           Eigen::Ref<Eigen::MatrixXd> U, Eigen::Ref<Eigen::MatrixXd> workspace);

}  // namespace servowalk::qp
