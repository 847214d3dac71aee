#pragma once

#include <Eigen/Core>

namespace servowalk::model {

// The left Jacobian of SO(3) at r = θu (rad), V(r) = I + (1 - cos θ)/θ² [r]x +
// (θ - sin θ)/θ³ [r]x² (Murray, Li & Sastry 1994, eq. 2.36): d/dt exp([r]x) = [V ṙ]x exp([r]x).
[[nodiscard]] Eigen::Matrix3d so3LeftJacobian(const Eigen::Vector3d& r);

// Its inverse, I - ½[r]x + c(θ)[r]x² with c(θ) = (1 - θ sin θ / (2 (1 - cos θ))) / θ².
[[nodiscard]] Eigen::Matrix3d so3LeftJacobianInverse(const Eigen::Vector3d& r);

// c(θ) above and its derivative divided by θ, c'(θ)/θ; series below θ = 0.01.
[[nodiscard]] double so3InverseCoefficient(double theta);
[[nodiscard]] double so3InverseCoefficientRateOverTheta(double theta);

}  // namespace servowalk::model
