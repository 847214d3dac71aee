#include "servowalk/coupling/visual_walking_coupling.hpp"

#include <cmath>

namespace servowalk::coupling {

Eigen::Vector2d boundPreservingDirection(const Eigen::Vector2d& e, const Eigen::Vector2d& limits) {
  const double worst = e.cwiseAbs().cwiseQuotient(limits).maxCoeff();
  return worst > 1.0 ? Eigen::Vector2d(e / worst) : e;
}

WalkingReference couplingLaw(const VisualErrors& errors, const CouplingSettings& settings) {
  const Eigen::Vector2d bounded = boundPreservingDirection(
      {errors.t_x, errors.theta_gaze}, {settings.t_x_limit, settings.theta_limit});
  return {settings.k_v * bounded.x(), 0.0, -settings.k_theta * bounded.y()};
}

VisualErrors visualErrors(const model::SE3& X_world_walk, const Eigen::Vector3d& p_world_hand,
                          const Eigen::Vector3d& p_world_hand_desired,
                          const model::SE3& X_world_camera) {
  const Eigen::Matrix3d R_walk_world = X_world_walk.R.transpose();
  const Eigen::Vector3d t_walk = R_walk_world * (p_world_hand_desired - p_world_hand);
  const Eigen::Vector3d optical_axis = R_walk_world * X_world_camera.R.col(2);
  // Heading of the optical axis in the walking frame, positive to the left (about +z); the
  // gaze yaw about the optical frame's downward y is its opposite.
  const double heading = std::atan2(optical_axis.y(), optical_axis.x());
  return {t_walk.x(), -heading};
}

double bearingError(const model::SE3& X_world_walk, const Eigen::Vector3d& p_world_target) {
  const Eigen::Vector3d p_walk_target = X_world_walk.actInvPoint(p_world_target);
  return -std::atan2(p_walk_target.y(), p_walk_target.x());
}

bool WalkDecision::update(const VisualErrors& errors) {
  const double t_x = std::abs(errors.t_x);
  const double theta = std::abs(errors.theta_gaze);
  if (walking_) {
    walking_ = !(t_x < settings_.stop_t_x && theta < settings_.stop_theta);
  } else {
    walking_ = t_x > settings_.start_t_x || theta > settings_.start_theta;
  }
  return walking_;
}

}  // namespace servowalk::coupling
