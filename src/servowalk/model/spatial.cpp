#include "servowalk/model/spatial.hpp"

namespace servowalk::model {

namespace {

// Inertia about the point at offset d from the centre of mass (parallel-axis theorem).
Eigen::Matrix3d shifted(const Eigen::Matrix3d& I_com, double mass, const Eigen::Vector3d& d) {
  return I_com + mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
}

}  // namespace

Inertia Inertia::plus(const Inertia& other) const {
  Inertia out;
  out.mass = mass + other.mass;
  if (out.mass <= 0.0) {
    return out;
  }
  out.com = (mass * com + other.mass * other.com) / out.mass;
  out.I_com =
      shifted(I_com, mass, com - out.com) + shifted(other.I_com, other.mass, other.com - out.com);
  return out;
}

Matrix6d Inertia::matrix() const {
  const Eigen::Matrix3d C = skew(com);
  Matrix6d Y;
  Y.topLeftCorner<3, 3>() = mass * Eigen::Matrix3d::Identity();
  Y.topRightCorner<3, 3>() = -mass * C;
  Y.bottomLeftCorner<3, 3>() = mass * C;
  Y.bottomRightCorner<3, 3>() = I_com - mass * C * C;
  return Y;
}

}  // namespace servowalk::model
