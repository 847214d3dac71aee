#include "servowalk/vision/pbvs_task.hpp"

#include "servowalk/model/frames.hpp"
#include "servowalk/vision/interaction_matrix.hpp"

namespace servowalk::vision {

namespace {

using Matrix6d = model::Matrix6d;

Matrix6d blockDiagonal(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  Matrix6d out = Matrix6d::Zero();
  out.topLeftCorner<3, 3>() = a;
  out.bottomRightCorner<3, 3>() = b;
  return out;
}

}  // namespace

PbvsTask::PbvsTask(const model::Model& model, int frame)
    : wbc::Task(6, model.nv), frame_(frame), J_frame_(Eigen::MatrixXd::Zero(6, model.nv)) {}

void PbvsTask::setTarget(const model::SE3& X_world_target, const model::Vector6d& v_world_target) {
  X_world_target_ = X_world_target;
  v_world_target_ = v_world_target;
}

void PbvsTask::update(const model::Model& model, const model::Data& data,
                      const Eigen::VectorXd& /*q*/, const Eigen::VectorXd& /*v*/) {
  using model::Reference;
  const model::SE3 X_world_frame = model::framePlacement(model, data, frame_);
  const model::SE3 X_world_desired = desiredPose();
  const model::SE3 X_desired_frame = X_world_desired.inverse() * X_world_frame;
  const Eigen::Matrix3d& R = X_desired_frame.R;
  const Eigen::Vector3d t = X_desired_frame.p;
  const Eigen::Vector3d theta_u = thetaU(R);
  const Eigen::Matrix3d L_theta_u = thetaUInteractionMatrix(theta_u);
  const Matrix6d L = blockDiagonal(R, L_theta_u * R);

  const model::Vector6d v_frame = model::frameVelocity(model, data, frame_, Reference::kLocal);
  const Eigen::Vector3d omega = v_frame.tail<3>();
  // The desired frame moves with the target: its origin at ṗ + ω x (p_d - p_target).
  const Eigen::Matrix3d R_desired_world = X_world_desired.R.transpose();
  const Eigen::Vector3d w_desired = R_desired_world * v_world_target_.tail<3>();
  const Eigen::Vector3d p_dot_desired =
      R_desired_world * (v_world_target_.head<3>() +
                         v_world_target_.tail<3>().cross(X_world_desired.p - X_world_target_.p));
  model::Vector6d target_motion;
  target_motion << -p_dot_desired - w_desired.cross(t), -L_theta_u * w_desired;

  e_ << t, theta_u;
  e_dot_ = L * v_frame + target_motion;
  model::frameJacobian(model, data, frame_, Reference::kLocal, J_frame_);
  J_.noalias() = L * J_frame_;
  const Eigen::Matrix3d R_omega = R * model::skew(omega);
  const Matrix6d L_dot = blockDiagonal(
      R_omega, thetaUInteractionMatrixRate(theta_u, e_dot_.tail<3>()) * R + L_theta_u * R_omega);
  Jdot_qdot_ = L * model::frameJdotQdot(model, data, frame_, Reference::kLocal) + L_dot * v_frame;
}

}  // namespace servowalk::vision
