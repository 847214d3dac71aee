#pragma once

#include "servowalk/model/data.hpp"

namespace servowalk::model {

// A revolute or prismatic joint's motion at position q (rad, or m): its child's placement in
// the joint's frame, a rotation about or a translation along the unit `axis`.
[[nodiscard]] SE3 jointMotion(JointType type, const Eigen::Vector3d& axis, double q);

// Forward kinematics to second order. Sets data.oMi (body placements), data.ov (spatial
// velocities), data.oa (spatial accelerations for joint accelerations `a`), data.J_base and
// data.S (the joint motion axes: the world-frame Jacobian columns, a mimic joint's added to
// its leader's) and data.oYi (body inertias), all in
// world Plücker coordinates. Every other algorithm of this layer reads these.
// Velocity recursion: v_i = v_parent + S_i q̇_i; acceleration: a_i = a_parent + S_i q̈_i +
// v_i x S_i q̇_i, with q̇_i the rate of body i's dof (times the multiplier for a mimic joint)
// (Featherstone 2008, eqs. 5.7 and 5.14, written in world coordinates).
void forwardKinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& v,
                       const Eigen::Ref<const Eigen::VectorXd>& a);

// The same with q̈ = 0, so that data.oa holds the velocity-product (bias) accelerations J̇ q̇.
void forwardKinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& v);

}  // namespace servowalk::model
