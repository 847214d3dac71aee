#pragma once

#include "servowalk/model/se3.hpp"
#include "servowalk/wbc/task.hpp"

namespace servowalk::vision {

// PBVS (Agravante & Chaumette's position-based task, for the right hand by default): the pose
// of a robot frame h relative to its desired frame d = target ∘ grasp offset, e = (t, θu) with
// t = p_d_h (m, in d) and θu = log(R_d_h) (rad). For the frame's local twist (v, ω):
//   ė = L (v, ω),  L = blockdiag(R_d_h, L_θu R_d_h)   (Chaumette & Hutchinson 2006, §4),
//   J = L J_h, J̇q̇ = L J̇_h q̇ + L̇ J_h q̇, L̇ = blockdiag(R_d_h [ω]x, L̇_θu R_d_h + L_θu R_d_h [ω]x).
// A moving target's velocity enters ė (feed-forward); J̇q̇ is exact for a static target.
class PbvsTask : public wbc::Task {
 public:
  PbvsTask(const model::Model& model, int frame);

  // Target pose (world) and its velocity [ṗ; ω] (m/s, rad/s, world axes at the target).
  void setTarget(const model::SE3& X_world_target, const model::Vector6d& v_world_target);
  // Desired pose of the controlled frame in the target's frame.
  void setGraspOffset(const model::SE3& X_target_desired) { X_target_desired_ = X_target_desired; }
  [[nodiscard]] model::SE3 desiredPose() const { return X_world_target_ * X_target_desired_; }

  void update(const model::Model& model, const model::Data& data, const Eigen::VectorXd& q,
              const Eigen::VectorXd& v) override;

  [[nodiscard]] int frame() const { return frame_; }

 private:
  int frame_;
  model::SE3 X_world_target_;
  model::Vector6d v_world_target_ = model::Vector6d::Zero();
  model::SE3 X_target_desired_;
  Eigen::MatrixXd J_frame_;  // 6 x nv scratch
};

}  // namespace servowalk::vision
