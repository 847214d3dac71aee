#include "servowalk/sim/position_servo.hpp"

namespace servowalk::sim {

PositionServo::PositionServo(const model::RobotModule& module)
    : kp_(Eigen::VectorXd::Zero(module.model.njoints())),
      kd_(Eigen::VectorXd::Zero(module.model.njoints())),
      tau_max_(module.model.tau_max) {
  for (const model::JointDrive& drive : module.drives) {
    kp_[drive.joint] = drive.kp;
    kd_[drive.joint] = drive.kd;
  }
}

void PositionServo::torque(const Eigen::Ref<const Eigen::VectorXd>& q_joints,
                           const Eigen::Ref<const Eigen::VectorXd>& v_joints,
                           const Eigen::Ref<const Eigen::VectorXd>& q_ref,
                           const Eigen::Ref<const Eigen::VectorXd>& v_ref,
                           Eigen::Ref<Eigen::VectorXd> tau_demanded,
                           Eigen::Ref<Eigen::VectorXd> tau_applied) const {
  tau_demanded = kp_.cwiseProduct(q_ref - q_joints) + kd_.cwiseProduct(v_ref - v_joints);
  tau_applied = tau_demanded.cwiseMax(-tau_max_).cwiseMin(tau_max_);
}

std::optional<int> PositionServo::firstUnstableJoint(
    const Eigen::Ref<const Eigen::VectorXd>& joint_inertia, double timestep) const {
  for (int joint = 0; joint < kp_.size(); ++joint) {
    const double needed = timestep * kd_[joint] / 2.0 + timestep * timestep * kp_[joint] / 4.0;
    if (joint_inertia[joint] <= needed) {
      return joint;
    }
  }
  return std::nullopt;
}

}  // namespace servowalk::sim
