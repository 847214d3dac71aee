#include "servowalk/vision/image_point_task.hpp"

#include "servowalk/model/frames.hpp"

namespace servowalk::vision {

ImagePointTask::ImagePointTask(const model::Model& model, int camera_frame, double min_depth)
    : wbc::Task(2, model.nv),
      frame_(camera_frame),
      min_depth_(min_depth),
      J_camera_(Eigen::MatrixXd::Zero(6, model.nv)) {}

void ImagePointTask::setTarget(const Eigen::Vector3d& p_world_target,
                               const Eigen::Vector3d& v_world_target) {
  p_world_target_ = p_world_target;
  v_world_target_ = v_world_target;
}

void ImagePointTask::makeInert() {
  in_front_ = false;
  e_.setZero();
  e_dot_.setZero();
  J_.setZero();
  Jdot_qdot_.setZero();
}

void ImagePointTask::update(const model::Model& model, const model::Data& data,
                            const Eigen::VectorXd& /*q*/, const Eigen::VectorXd& /*v*/) {
  using model::Reference;
  const model::SE3 X_world_camera = model::framePlacement(model, data, frame_);
  const Eigen::Vector3d P = X_world_camera.actInvPoint(p_world_target_);
  Z_ = P.z();
  if (Z_ < min_depth_) {
    makeInert();
    return;
  }
  in_front_ = true;
  const double x = P.x() / Z_;
  const double y = P.y() / Z_;
  s_ << x, y;
  // Motion of the point in the camera frame: Ṗ = -v - ω x P + w, w the target's velocity.
  const model::Vector6d v_camera = model::frameVelocity(model, data, frame_, Reference::kLocal);
  const Eigen::Vector3d omega = v_camera.tail<3>();
  const Eigen::Vector3d w = X_world_camera.R.transpose() * v_world_target_;
  const Eigen::Vector3d P_dot = -v_camera.head<3>() - omega.cross(P) + w;
  const double x_dot = (P_dot.x() - x * P_dot.z()) / Z_;
  const double y_dot = (P_dot.y() - y * P_dot.z()) / Z_;
  const double Z_dot = P_dot.z();

  const Matrix26d L = pointInteractionMatrix(x, y, Z_);
  const Matrix26d L_dot = pointInteractionMatrixRate(x, y, Z_, x_dot, y_dot, Z_dot);
  model::frameJacobian(model, data, frame_, Reference::kLocal, J_camera_);
  e_ = s_ - s_desired_;
  e_dot_ << x_dot, y_dot;
  J_.noalias() = L * J_camera_;
  // The target's term of ṡ is (1/Z) B w with B = [1 0 -x; 0 1 -y]; its rate at constant
  // world velocity adds (1/Z)(Ḃ w - (Ż/Z) B w - B (ω x w)).
  Eigen::Matrix<double, 2, 3> B;
  B << 1.0, 0.0, -x, 0.0, 1.0, -y;
  Eigen::Matrix<double, 2, 3> B_dot;
  B_dot << 0.0, 0.0, -x_dot, 0.0, 0.0, -y_dot;
  const Eigen::Vector2d target_term =
      (B_dot * w - (Z_dot / Z_) * (B * w) - B * omega.cross(w)) / Z_;
  Jdot_qdot_ = L * model::frameJdotQdot(model, data, frame_, Reference::kLocal) + L_dot * v_camera +
               target_term;
}

}  // namespace servowalk::vision
