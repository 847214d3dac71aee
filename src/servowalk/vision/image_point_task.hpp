#pragma once

#include "servowalk/vision/interaction_matrix.hpp"
#include "servowalk/wbc/task.hpp"

namespace servowalk::vision {

// IBVS gaze (Agravante & Chaumette's image-based task): the normalised image point
// s = (X/Z, Y/Z) of a target point in a camera's optical frame, driven to s* (default the image
// centre):
//   e = s - s*, ė = ṡ, J = L J_cam, J̇q̇ = L J̇_cam q̇ + L̇ J_cam q̇ (+ the target's own motion),
// with L the point interaction matrix and J_cam the camera frame's local Jacobian, so that
// ë = L J q̈ + L J̇ q̇ + L̇ J q̇ (Agravante & Chaumette). The target is given in the world as
// perception estimated it, so that s follows the camera at the control rate between images.
class ImagePointTask : public wbc::Task {
 public:
  ImagePointTask(const model::Model& model, int camera_frame, double min_depth = 0.05);

  // The target point (m, world) and its velocity (m/s, world; 0 for a static target).
  void setTarget(const Eigen::Vector3d& p_world_target, const Eigen::Vector3d& v_world_target);
  // Desired normalised image point s*.
  void setDesired(const Eigen::Vector2d& s_desired) { s_desired_ = s_desired; }

  void update(const model::Model& model, const model::Data& data, const Eigen::VectorXd& q,
              const Eigen::VectorXd& v) override;

  // False when the target is less than min_depth in front of the camera: the task is then
  // inert (e, J and J̇q̇ zero) rather than singular.
  [[nodiscard]] bool targetInFront() const { return in_front_; }
  [[nodiscard]] const Eigen::Vector2d& feature() const { return s_; }  // normalised
  [[nodiscard]] double depth() const { return Z_; }                    // m
  [[nodiscard]] int frame() const { return frame_; }

 private:
  void makeInert();

  int frame_;
  double min_depth_;
  Eigen::Vector3d p_world_target_ = Eigen::Vector3d::UnitX();
  Eigen::Vector3d v_world_target_ = Eigen::Vector3d::Zero();
  Eigen::Vector2d s_desired_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d s_ = Eigen::Vector2d::Zero();
  double Z_ = 0.0;
  bool in_front_ = false;
  Eigen::MatrixXd J_camera_;  // 6 x nv scratch
};

}  // namespace servowalk::vision
