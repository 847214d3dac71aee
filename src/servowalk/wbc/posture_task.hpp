#pragma once

#include "servowalk/wbc/task.hpp"

namespace servowalk::wbc {

// Joint posture: e = q_joints - q_ref (rad), ė = q̇_joints - q̇_ref, J = [0 I] (njoints x nv),
// J̇q̇ = 0.
class PostureTask : public Task {
 public:
  explicit PostureTask(const model::Model& model);

  // Reference joint positions (size njoints, rad); its velocity and acceleration are zero.
  void setReference(const Eigen::Ref<const Eigen::VectorXd>& q_ref);
  [[nodiscard]] const Eigen::VectorXd& reference() const { return q_ref_; }

  void update(const model::Model& model, const model::Data& data, const Eigen::VectorXd& q,
              const Eigen::VectorXd& v) override;

 private:
  Eigen::VectorXd q_ref_;
};

}  // namespace servowalk::wbc
