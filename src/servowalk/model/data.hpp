#pragma once

#include <vector>

#include "servowalk/model/model.hpp"

namespace servowalk::model {

// The workspace of the rigid-body algorithms for one Model, allocated once by its constructor
// (after Pinocchio's Data). Spatial quantities prefixed `o` are in world Plücker coordinates:
// world axes, taken at the world origin, [linear; angular].
struct Data {
  explicit Data(const Model& model);

  // Set by forwardKinematics.
  std::vector<SE3> oMi;       // X_world_body per body
  std::vector<Vector6d> ov;   // body spatial velocity
  std::vector<Vector6d> oa;   // body spatial acceleration (for the given q̈, 0 by default)
  std::vector<Matrix6d> oYi;  // body spatial inertia
  Matrix6d J_base;            // the base's six joint motion axes (its Jacobian columns)
  // Per body: its joint's motion per unit rate of its dof, v[idx_v] (the mimic multiplier
  // included); a body's contribution to its dof's Jacobian column.
  std::vector<Vector6d> S;

  // Set by crba.
  std::vector<Matrix6d> oYcrb;  // composite inertia of each body's subtree
  Eigen::MatrixXd M;            // nv x nv joint-space inertia matrix, armature included

  // Set by rnea and nonLinearEffects.
  std::vector<Vector6d> of;  // force transmitted by each body's joint
  Eigen::VectorXd tau;       // rnea: generalised forces M q̈ + h (nv)
  Eigen::VectorXd nle;       // h = C(q, q̇) q̇ + g (nv)

  // Set by centerOfMass.
  std::vector<double> subtree_mass;                         // kg
  std::vector<Eigen::Vector3d> subtree_com;                 // world frame, m
  Eigen::Vector3d p_world_com = Eigen::Vector3d::Zero();    // m
  Eigen::Vector3d v_world_com = Eigen::Vector3d::Zero();    // m/s
  Eigen::Vector3d Jdot_qdot_com = Eigen::Vector3d::Zero();  // CoM acceleration at q̈ = 0, m/s^2
  Eigen::Matrix3Xd J_com;                                   // 3 x nv, world frame
};

}  // namespace servowalk::model
