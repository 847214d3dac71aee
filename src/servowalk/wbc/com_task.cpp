#include "servowalk/wbc/com_task.hpp"

namespace servowalk::wbc {

ComTask::ComTask(const model::Model& model) : Task(3, model.nv) {}

void ComTask::setReference(const Eigen::Vector3d& p_world_com, const Eigen::Vector3d& v_world_com,
                           const Eigen::Vector3d& a_world_com) {
  p_ref_ = p_world_com;
  v_ref_ = v_world_com;
  a_ref_ = a_world_com;
}

void ComTask::update(const model::Model& /*model*/, const model::Data& data,
                     const Eigen::VectorXd& /*q*/, const Eigen::VectorXd& /*v*/) {
  e_ = data.p_world_com - p_ref_;
  e_dot_ = data.v_world_com - v_ref_;
  J_ = data.J_com;
  Jdot_qdot_ = data.Jdot_qdot_com;
}

}  // namespace servowalk::wbc
