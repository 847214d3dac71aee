#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace servowalk::model {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Matrix6Xd = Eigen::Matrix<double, 6, Eigen::Dynamic>;

// Skew-symmetric matrix [a]x such that [a]x b = a x b.
inline Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d S;
  S << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return S;
}

// Spatial cross product of two motion vectors [v; w] (Featherstone 2008, eq. 2.31, with the
// linear part first): m1 x m2.
inline Vector6d crossMotion(const Vector6d& m1, const Vector6d& m2) {
  Vector6d out;
  out.head<3>() = m1.tail<3>().cross(m2.head<3>()) + m1.head<3>().cross(m2.tail<3>());
  out.tail<3>() = m1.tail<3>().cross(m2.tail<3>());
  return out;
}

// Spatial cross product of a motion [v; w] with a force [f; tau]: m x* f (Featherstone eq. 2.32).
inline Vector6d crossForce(const Vector6d& m, const Vector6d& f) {
  Vector6d out;
  out.head<3>() = m.tail<3>().cross(f.head<3>());
  out.tail<3>() = m.tail<3>().cross(f.tail<3>()) + m.head<3>().cross(f.head<3>());
  return out;
}

// Rigid-body inertia in a body's frame: mass (kg), centre of mass (m, in the body frame) and the
// rotational inertia about the centre of mass (kg m^2, axes of the body frame).
struct Inertia {
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d I_com = Eigen::Matrix3d::Zero();

  // The sum of two inertias expressed in the same frame (parallel-axis theorem).
  [[nodiscard]] Inertia plus(const Inertia& other) const;
  // The 6x6 spatial inertia about the frame origin, acting on motions [v; w].
  [[nodiscard]] Matrix6d matrix() const;
};

}  // namespace servowalk::model
