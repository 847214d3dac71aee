#include "servowalk/wbc/frame_pose_task.hpp"

#include "servowalk/model/frames.hpp"

namespace servowalk::wbc {

FramePoseTask::FramePoseTask(const model::Model& model, int frame)
    : Task(6, model.nv), frame_(frame) {}

void FramePoseTask::setReference(const model::SE3& X_world_ref, const model::Vector6d& v_ref,
                                 const model::Vector6d& a_ref) {
  X_world_ref_ = X_world_ref;
  v_ref_ = v_ref;
  a_ref_ = a_ref;
}

void FramePoseTask::setReference(const model::SE3& X_world_ref) {
  setReference(X_world_ref, model::Vector6d::Zero(), model::Vector6d::Zero());
}

void FramePoseTask::update(const model::Model& model, const model::Data& data,
                           const Eigen::VectorXd& /*q*/, const Eigen::VectorXd& /*v*/) {
  using model::Reference;
  const model::SE3 X = model::framePlacement(model, data, frame_);
  const Eigen::AngleAxisd rotation_error(X.R * X_world_ref_.R.transpose());
  e_.head<3>() = X.p - X_world_ref_.p;
  e_.tail<3>() = rotation_error.angle() * rotation_error.axis();
  e_dot_ = model::frameVelocity(model, data, frame_, Reference::kLocalWorldAligned) - v_ref_;
  model::frameJacobian(model, data, frame_, Reference::kLocalWorldAligned, J_);
  Jdot_qdot_ = model::frameJdotQdot(model, data, frame_, Reference::kLocalWorldAligned);
}

}  // namespace servowalk::wbc
