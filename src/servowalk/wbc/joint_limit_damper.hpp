#pragma once

#include "servowalk/model/model.hpp"

namespace servowalk::wbc {

// Joint position and velocity limits as bounds on the joint accelerations of one control step
// of length dt, after the velocity damper of the Tasks library (Kanoun 2011; Vaillant et al.
// 2016): inside an interval d_i of a position limit the velocity is bounded by
// ξ (d - d_s) / (d_i - d_s), which falls to zero at the safety distance d_s, where ξ is the
// joint speed when it entered the interval plus an offset. Velocity limits bound q̇ + q̈ dt.
class JointLimitDamper {
 public:
  struct Settings {
    double interval = 0.1;        // d_i as a fraction of the joint range
    double safety = 0.01;         // d_s as a fraction of the joint range
    double damping_offset = 0.5;  // added to the entry speed, rad/s
  };

  JointLimitDamper(const model::Model& model, const Settings& settings);

  // Writes the bounds (size njoints, rad/s^2) for joint positions q_joints and rates
  // v_joints. Bounds are always ordered lower <= upper: when the limits conflict, the upper
  // one (moving away from the limit being broken) wins.
  void bounds(const Eigen::Ref<const Eigen::VectorXd>& q_joints,
              const Eigen::Ref<const Eigen::VectorXd>& v_joints, double dt,
              Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper);

 private:
  Settings settings_;
  Eigen::VectorXd q_lower_;
  Eigen::VectorXd q_upper_;
  Eigen::VectorXd v_max_;
  Eigen::VectorXd xi_lower_;  // entry speed captured per joint, 0 while outside the interval
  Eigen::VectorXd xi_upper_;
};

}  // namespace servowalk::wbc
