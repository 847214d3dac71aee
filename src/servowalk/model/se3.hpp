#pragma once

#include "servowalk/model/spatial.hpp"

namespace servowalk::model {

// A rigid transform X_a_b: the pose of frame b in frame a, with R = R_a_b and p = p_a_b
// (metres). Acting on a point of b gives the point in a; acting on a spatial motion or force
// of b ([linear; angular], Plücker coordinates at b's origin) gives it at a's origin in a's axes.
struct SE3 {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();

  static SE3 identity() { return {}; }

  [[nodiscard]] SE3 operator*(const SE3& b) const { return {R * b.R, R * b.p + p}; }
  [[nodiscard]] SE3 inverse() const { return {R.transpose(), -(R.transpose() * p)}; }

  [[nodiscard]] Eigen::Vector3d actPoint(const Eigen::Vector3d& x) const { return R * x + p; }
  [[nodiscard]] Eigen::Vector3d actInvPoint(const Eigen::Vector3d& x) const {
    return R.transpose() * (x - p);
  }

  [[nodiscard]] Vector6d actMotion(const Vector6d& m) const {
    Vector6d out;
    out.tail<3>() = R * m.tail<3>();
    out.head<3>() = R * m.head<3>() + p.cross(out.tail<3>());
    return out;
  }
  [[nodiscard]] Vector6d actInvMotion(const Vector6d& m) const {
    Vector6d out;
    out.tail<3>() = R.transpose() * m.tail<3>();
    out.head<3>() = R.transpose() * (m.head<3>() - p.cross(m.tail<3>()));
    return out;
  }
  [[nodiscard]] Vector6d actForce(const Vector6d& f) const {
    Vector6d out;
    out.head<3>() = R * f.head<3>();
    out.tail<3>() = R * f.tail<3>() + p.cross(out.head<3>());
    return out;
  }
  [[nodiscard]] Vector6d actInvForce(const Vector6d& f) const {
    Vector6d out;
    out.head<3>() = R.transpose() * f.head<3>();
    out.tail<3>() = R.transpose() * (f.tail<3>() - p.cross(f.head<3>()));
    return out;
  }
  // The inertia of a body whose frame is b, expressed in frame a.
  [[nodiscard]] Inertia actInertia(const Inertia& I) const {
    return {I.mass, actPoint(I.com), R * I.I_com * R.transpose()};
  }
};

}  // namespace servowalk::model
