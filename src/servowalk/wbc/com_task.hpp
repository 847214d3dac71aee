#pragma once

#include "servowalk/wbc/task.hpp"

namespace servowalk::wbc {

// Centre of mass: e = c - c_ref (m, world frame), ė = ċ - ċ_ref, J = J_com, J̇q̇ = the CoM
// acceleration at q̈ = 0; ë_ref = c̈_ref.
class ComTask : public Task {
 public:
  explicit ComTask(const model::Model& model);

  void setReference(const Eigen::Vector3d& p_world_com, const Eigen::Vector3d& v_world_com,
                    const Eigen::Vector3d& a_world_com);
  [[nodiscard]] const Eigen::Vector3d& referencePosition() const { return p_ref_; }

  void update(const model::Model& model, const model::Data& data, const Eigen::VectorXd& q,
              const Eigen::VectorXd& v) override;

 private:
  Eigen::Vector3d p_ref_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_ref_ = Eigen::Vector3d::Zero();
};

}  // namespace servowalk::wbc
