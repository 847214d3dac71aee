#pragma once

#include <Eigen/Core>

namespace servowalk::qp {

// The Householder reflection P = I − τ v vᵀ with v(0) = 1 and P x = β e₀ (Golub & Van Loan
// 2013, §5.1.2), in Eigen's convention (makeHouseholder): β = −sign(x(0))‖x‖, and no
// reflection (τ = 0, β = x(0)) when x's tail below x(0) is zero. `below` is that tail's
// squared norm, which the callers have from their own tests; x becomes v, its tail scaled by
// one reciprocal of x(0) − β where Eigen divides each entry. Returns β.
double makeReflection(Eigen::Ref<Eigen::VectorXd> x, double below, double& tau);

}  // namespace servowalk::qp
