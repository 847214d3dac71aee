#include "servowalk/vision/interaction_matrix.hpp"

#include <Eigen/Geometry>

#include "servowalk/model/so3.hpp"
#include "servowalk/model/spatial.hpp"

namespace servowalk::vision {

Matrix26d pointInteractionMatrix(double x, double y, double Z) {
  Matrix26d L;
  L << -1.0 / Z, 0.0, x / Z, x * y, -(1.0 + x * x), y,  //
      0.0, -1.0 / Z, y / Z, 1.0 + y * y, -x * y, -x;
  return L;
}

Matrix26d pointInteractionMatrixRate(double x, double y, double Z, double x_dot, double y_dot,
                                     double Z_dot) {
  const double inv_Z_dot = -Z_dot / (Z * Z);
  const double xy_dot = x_dot * y + x * y_dot;
  Matrix26d L_dot;
  L_dot << -inv_Z_dot, 0.0, x_dot / Z + x * inv_Z_dot, xy_dot, -2.0 * x * x_dot, y_dot,  //
      0.0, -inv_Z_dot, y_dot / Z + y * inv_Z_dot, 2.0 * y * y_dot, -xy_dot, -x_dot;
  return L_dot;
}

Eigen::Vector3d thetaU(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd angle_axis(R);
  return angle_axis.angle() * angle_axis.axis();
}

Eigen::Matrix3d thetaUInteractionMatrix(const Eigen::Vector3d& theta_u) {
  return model::so3LeftJacobianInverse(theta_u);
}

Eigen::Matrix3d thetaUInteractionMatrixRate(const Eigen::Vector3d& theta_u,
                                            const Eigen::Vector3d& theta_u_dot) {
  // L = I - ½[r]x + c(θ)[r]x², so L̇ = -½[ṙ]x + c'(θ) θ̇ [r]x² + c(θ) ([ṙ]x[r]x + [r]x[ṙ]x)
  // with θ̇ = rᵀṙ / θ.
  const double theta = theta_u.norm();
  const Eigen::Matrix3d W = model::skew(theta_u);
  const Eigen::Matrix3d W_dot = model::skew(theta_u_dot);
  const double c = model::so3InverseCoefficient(theta);
  const double c_rate_over_theta = model::so3InverseCoefficientRateOverTheta(theta);
  return -0.5 * W_dot + c_rate_over_theta * theta_u.dot(theta_u_dot) * W * W +
         c * (W_dot * W + W * W_dot);
}

}  // namespace servowalk::vision
