#include "servowalk/wbc/posture_task.hpp"

namespace servowalk::wbc {

PostureTask::PostureTask(const model::Model& model)
    : Task(model.njoints(), model.nv), q_ref_(Eigen::VectorXd::Zero(model.njoints())) {
  J_.rightCols(model.njoints()).setIdentity();
}

void PostureTask::setReference(const Eigen::Ref<const Eigen::VectorXd>& q_ref) {
  q_ref_ = q_ref;
}

void PostureTask::update(const model::Model& model, const model::Data& /*data*/,
                         const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  const int n = model.njoints();
  e_ = q.tail(n) - q_ref_;
  e_dot_ = v.tail(n);
}

}  // namespace servowalk::wbc
