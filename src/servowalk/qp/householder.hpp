#pragma once

#include <Eigen/Core>
#include <Eigen/Householder>

namespace servowalk::qp {

// The Householder reflection P = I − τ v vᵀ with P x = β e₀ (Golub & Van Loan 2013, §5.1.2),
// made by Eigen (no reflection, τ = 0, when x's tail is zero): x becomes v, v(0) = 1 included,
// so that the factors can apply it as a whole column. Returns β.
inline double makeReflection(Eigen::Ref<Eigen::VectorXd> x, double& tau) {
  double beta = 0.0;
  x.makeHouseholderInPlace(tau, beta);
  x(0) = 1.0;
  return beta;
}

}  // namespace servowalk::qp
