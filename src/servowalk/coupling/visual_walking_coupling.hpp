#pragma once

#include <Eigen/Core>

#include "servowalk/model/se3.hpp"

namespace servowalk::coupling {

// The walking pattern generator's velocity reference in its own (walking) frame: forward and
// lateral CoM velocity (m/s) and yaw rate (rad/s).
struct WalkingReference {
  double vx = 0.0;
  double vy = 0.0;
  double yaw_rate = 0.0;
};

// The visual errors the coupling reads, expressed in the walking frame (x forward, z up):
//   t_x:        the PBVS translation error along x, positive when the hand's desired pose lies
//               ahead of the hand (m);
//   theta_gaze: yaw of the gaze frame relative to the walking frame, measured like a
//               rotation about the optical frame's y axis (which points down), so that it is
//               positive when the camera looks to the right of the walking direction (rad).
struct VisualErrors {
  double t_x = 0.0;
  double theta_gaze = 0.0;
};

// Gains, bounds and dead zone of the coupling (scenario keys).
struct CouplingSettings {
  double k_v = 0.5;          // 1/s
  double k_theta = 0.5;      // 1/s
  double t_x_limit = 0.4;    // m, bound on |t_x| used by the law
  double theta_limit = 0.6;  // rad, bound on |theta_gaze| used by the law
  double start_t_x = 0.15;   // m: walking starts above this forward error...
  double start_theta = 0.2;  // rad: ... or above this gaze yaw
  double stop_t_x = 0.05;    // m: walking stops below this forward error...
  double stop_theta = 0.08;  // rad: ... and below this gaze yaw (the hand finishes standing)
};

// Bounds an error vector by dividing it by its largest limit violation max_i |e_i| / limit_i
// when that exceeds 1, which keeps its direction (Agravante & Chaumette's e' = e/max).
[[nodiscard]] Eigen::Vector2d boundPreservingDirection(const Eigen::Vector2d& e,
                                                       const Eigen::Vector2d& limits);

// Agravante & Chaumette's coupling: ċx_ref = k_v t_x, ċy_ref = 0, θ̇_ref = -k_θ θ_gaze, on the
// bounded errors.
[[nodiscard]] WalkingReference couplingLaw(const VisualErrors& errors,
                                           const CouplingSettings& settings);

// The errors of a hand desired pose and a gaze (camera optical) frame, in the walking frame
// X_world_walk (its z is vertical).
[[nodiscard]] VisualErrors visualErrors(const model::SE3& X_world_walk,
                                        const Eigen::Vector3d& p_world_hand,
                                        const Eigen::Vector3d& p_world_hand_desired,
                                        const model::SE3& X_world_camera);

// θ_gaze as the target's bearing: the yaw (positive to the right, as θ_gaze) of the direction
// from X_world_walk's origin to the target's position p_world_target, in the walking frame.
[[nodiscard]] double bearingError(const model::SE3& X_world_walk,
                                  const Eigen::Vector3d& p_world_target);

// Decides when to walk: starts when the errors leave the start dead zone, stops once they are
// inside the (smaller) stop zone, so that the decision does not chatter.
class WalkDecision {
 public:
  explicit WalkDecision(const CouplingSettings& settings) : settings_(settings) {}
  // Updates and returns whether the robot should be walking.
  bool update(const VisualErrors& errors);
  [[nodiscard]] bool walking() const { return walking_; }

 private:
  CouplingSettings settings_;
  bool walking_ = false;
};

}  // namespace servowalk::coupling
