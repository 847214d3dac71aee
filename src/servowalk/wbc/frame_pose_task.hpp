#pragma once

#include "servowalk/model/se3.hpp"
#include "servowalk/wbc/task.hpp"

namespace servowalk::wbc {

// Pose of a frame of the robot, in world-aligned axes at the frame:
//   e = [p_world_frame - p_ref; log(R_world_frame R_refᵀ)] (m, rad),
//   ė = [ṗ - ṗ_ref; ω - ω_ref], J = frame Jacobian (kLocalWorldAligned), J̇q̇ alike.
// The rotation error's rate is taken as ω - ω_ref, exact at zero error (as TSID does).
// A position-only or orientation-only task selects rows through its weights.
class FramePoseTask : public Task {
 public:
  FramePoseTask(const model::Model& model, int frame);

  // Reference pose, spatial velocity [ṗ; ω] and acceleration [p̈; ω̇], world frame.
  void setReference(const model::SE3& X_world_ref, const model::Vector6d& v_ref,
                    const model::Vector6d& a_ref);
  void setReference(const model::SE3& X_world_ref);
  [[nodiscard]] const model::SE3& reference() const { return X_world_ref_; }
  [[nodiscard]] int frame() const { return frame_; }

  void update(const model::Model& model, const model::Data& data, const Eigen::VectorXd& q,
              const Eigen::VectorXd& v) override;

 private:
  int frame_;
  model::SE3 X_world_ref_;
  model::Vector6d v_ref_ = model::Vector6d::Zero();
};

}  // namespace servowalk::wbc
