#include "servowalk/model/so3.hpp"

#include <cmath>

#include "servowalk/model/spatial.hpp"

namespace servowalk::model {

namespace {

constexpr double kSeriesBelow = 0.01;  // rad; the series' next terms are below 1e-18 there

}  // namespace

Eigen::Matrix3d so3LeftJacobian(const Eigen::Vector3d& r) {
  const double theta2 = r.squaredNorm();
  const Eigen::Matrix3d W = skew(r);
  double a = 0.0;
  double b = 0.0;
  if (theta2 < kSeriesBelow * kSeriesBelow) {
    a = 0.5 - theta2 / 24.0 + theta2 * theta2 / 720.0;
    b = 1.0 / 6.0 - theta2 / 120.0 + theta2 * theta2 / 5040.0;
  } else {
    const double theta = std::sqrt(theta2);
    a = (1.0 - std::cos(theta)) / theta2;
    b = (theta - std::sin(theta)) / (theta2 * theta);
  }
  return Eigen::Matrix3d::Identity() + a * W + b * W * W;
}

double so3InverseCoefficient(double theta) {
  const double t2 = theta * theta;
  if (theta < kSeriesBelow) {
    return 1.0 / 12.0 + t2 / 720.0 + t2 * t2 / 30240.0;
  }
  return (1.0 - theta * std::sin(theta) / (2.0 * (1.0 - std::cos(theta)))) / t2;
}

double so3InverseCoefficientRateOverTheta(double theta) {
  const double t2 = theta * theta;
  if (theta < kSeriesBelow) {
    return 1.0 / 360.0 + t2 / 7560.0;
  }
  // g = (θ/2) cot(θ/2), c = (1 - g)/θ², c' = -g'/θ² - 2 (1 - g)/θ³.
  const double half = 0.5 * theta;
  const double cot = std::cos(half) / std::sin(half);
  const double g = half * cot;
  const double g_rate = 0.5 * cot - half * 0.5 / (std::sin(half) * std::sin(half));
  return (-g_rate / t2 - 2.0 * (1.0 - g) / (t2 * theta)) / theta;
}

Eigen::Matrix3d so3LeftJacobianInverse(const Eigen::Vector3d& r) {
  const Eigen::Matrix3d W = skew(r);
  return Eigen::Matrix3d::Identity() - 0.5 * W + so3InverseCoefficient(r.norm()) * W * W;
}

}  // namespace servowalk::model
