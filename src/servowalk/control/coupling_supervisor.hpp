#pragma once

#include <Eigen/Core>
#include <numbers>
#include <optional>

#include "servowalk/control/gait_average.hpp"
#include "servowalk/control/head_scan.hpp"
#include "servowalk/control/visual_servo.hpp"
#include "servowalk/control/walking_bridge.hpp"
#include "servowalk/coupling/visual_walking_coupling.hpp"

namespace servowalk::control {

// What the coupling's yaw error θ_gaze is measured as.
enum class HeadingError {
  // The yaw of the target's direction from the swayless walking frame (its origin the planned
  // CoM averaged over a gait cycle, GaitAverage): the yaw the gaze has when it centres the
  // target, without the head's sway and the gaze's lag.
  kBearing,
  // The paper's: the yaw of the camera's optical axis as it is. Near the goal the body's sway
  // (a few cm at each step) turns it by a tenth of a radian, which the yaw loop follows.
  kGaze,
};

// Settings of the coupled walk around Agravante & Chaumette's coupling law (docs/scenario.md,
// tasks.coupling).
struct CouplingSupervisorSettings {
  coupling::CouplingSettings law;  // gains, bounds and the start/stop dead zones
  // m: the forward distance from the CoM at which the hand's goal is comfortably within reach.
  // The law sees t_x = (forward distance of the hand's goal from the walking frame's origin) −
  // reach_distance: the paper's PBVS t_x with the arm's reach taken out, measured from the body
  // so that the arm's own motion does not drive the walk.
  double reach_distance = 0.35;
  // Rate limits on the velocity reference sent to the pattern generator (m/s², rad/s²): the
  // law's output changes as fast as the visual errors do, the walk takes steps.
  double max_acceleration = 0.1;
  double max_yaw_acceleration = 0.2;
  // Looking for a target not seen yet: the head scans (`scan`), then the body turns in place at
  // search_yaw_rate (rad/s, positive to the left, the scan ending on that side; 0: no search,
  // the robot stands) up to search_angle (rad) of turn, the head still scanning.
  double search_yaw_rate = 0.0;
  double search_angle = 2.0 * std::numbers::pi;
  HeadScanSettings scan;
  HeadingError heading_error = HeadingError::kBearing;
  // m/s²: near the goal the forward gain rises to √(2 a / |t_x|), the speed from which the walk
  // stops in |t_x| braking at a, instead of k_v's exponential creep (0: k_v throughout).
  double braking_deceleration = 0.05;
  // m: the hand task may start while the robot still walks, once |t_x| is within this and
  // |θ_gaze| within stop_theta (0: only once the walk stands).
  double reach_while_walking = 0.15;
  // Gain (0–1) of the target's estimated velocity fed forward into the walk while walking and
  // the target moves (moving_speed): its forward and sideways components into (vx, vy) and,
  // with kBearing, the rate at which its motion turns the bearing into the yaw rate (0: the
  // paper's feedback only).
  double target_velocity_feedforward = 1.0;
  // m/s: a target estimated faster than twice this (on the floor) makes the robot walk, and it
  // keeps walking until the target is slower than this (0: only the errors decide).
  double moving_speed = 0.02;
  // The walk sideways onto the line through the target along its face's normal, seen from the
  // face's side, so that the robot ends in front of the face, where the grasp is within the
  // arm's range: vy += gain × (the walking frame's sideways offset from the line), at most
  // `limit` (1/s, m/s; gain 0: off, the paper's vy = 0). An offset beyond twice `tolerance` (m)
  // makes the robot walk, and it walks on until the offset is within it.
  struct FaceAlignment {
    double gain = 0.5;
    double limit = 0.1;
    double tolerance = 0.04;
  } face_alignment;
};

// Agravante & Chaumette's coupling of visual servoing and walking as a state machine, run every
// tick after the visual servo's update and before the walk's references are set. The visual errors
// — t_x, the forward distance of the tracker's desired hand pose from the walking frame's origin
// (the planned CoM on the floor) less reach_distance, and θ_gaze, the gaze's yaw, both in the
// walking frame (the generator's heading) of the controller's world, or θ_gaze as the target's
// bearing (HeadingError), with t_x from the swayless origin — go through
// coupling::couplingLaw (bounded, direction kept) into the walk's velocity reference, gated by
// coupling::WalkDecision (a moving target or an offset from its face's normal also keeps the robot
// walking) and rate-limited; a moving target's velocity is fed forward and the walk steps
// sideways onto the face's normal. The hand task is on while the target is tracked and the
// generator stands and the decision is not to walk, or from reach_while_walking on. A target
// lost stops the walk and the reach (the robot then stands, gazing at the last estimate); one never
// seen yet is searched for: the head scans (HeadScan), then the robot turns in place at
// search_yaw_rate, up to search_angle, then stands.
class CouplingSupervisor {
 public:
  // `gait_samples`: control periods in a gait cycle (two steps), over which the walking frame's
  // origin is averaged.
  CouplingSupervisor(const CouplingSupervisorSettings& settings, int gait_samples);

  // Starts anew at time t (s): not walking, nothing asked, no search done; the walking frame's
  // origin at the planned CoM `p_world_com` (x-y, m).
  void reset(double t, const Eigen::Vector2d& p_world_com);

  // At time t (s), once per control period: the walk's velocity reference and the hand's gate.
  void update(double t, VisualServo& servo, WalkingBridge& walk);

  // The last update's visual errors (zero while the target is not tracked), the law's output
  // without its bounds, what was asked before the rate limit (the bounded law while walking,
  // the search's turn while searching, else zero) and the rate-limited reference sent to the
  // walk (walking frame: vx, vy m/s, yaw rate rad/s).
  [[nodiscard]] const coupling::VisualErrors& errors() const { return errors_; }
  [[nodiscard]] const coupling::WalkingReference& unbounded() const { return unbounded_; }
  [[nodiscard]] const coupling::WalkingReference& requested() const { return requested_; }
  [[nodiscard]] const Eigen::Vector3d& commanded() const { return commanded_; }
  // The walking frame's origin's sideways offset from the target face's normal line at the last
  // update (m, walking frame y, positive to the left; 0 behind the face or untracked).
  [[nodiscard]] double faceOffset() const { return face_offset_; }
  // The walking frame's origin at the last update (world x-y, m): the planned CoM, swayless.
  [[nodiscard]] const Eigen::Vector2d& origin() const { return origin_.position(); }
  // The decision to walk at the last update, and whether it was searching.
  [[nodiscard]] bool walking() const { return walking_; }
  [[nodiscard]] bool searching() const { return searching_; }
  // Time (s) it asked to walk or, searching, to turn; yaw (rad) turned searching so far; angle
  // (rad) the head's scan travelled.
  [[nodiscard]] double walkingTime() const { return walking_time_; }
  [[nodiscard]] double searchTurn() const { return search_turn_; }
  [[nodiscard]] double scanTravel() const { return scan_travel_; }

 private:
  // The tracked target's errors, the decision to walk and the requested reference.
  void couple(double t, const VisualServo& servo, double heading,
              const Eigen::Vector3d& p_world_hand_desired);
  // Adds the target's motion, fed forward, to the requested reference.
  void followTarget(const model::SE3& X_world_walk, const Eigen::Vector3d& p_world_target,
                    const Eigen::Vector3d& v_world_target);
  // One tick of the search: the head's scan point to the gaze, then the body's turn.
  void search(double dt, VisualServo& servo, double heading);

  CouplingSupervisorSettings settings_;
  coupling::CouplingSettings unbounded_law_;  // the law without its bounds, for the record
  coupling::WalkDecision decision_;
  GaitAverage origin_;
  HeadScan scan_;
  coupling::VisualErrors errors_;
  coupling::WalkingReference unbounded_;
  coupling::WalkingReference requested_;
  Eigen::Vector3d commanded_ = Eigen::Vector3d::Zero();
  bool walking_ = false;
  bool searching_ = false;
  bool reaching_ = false;       // the hand started while walking (reach_while_walking)
  bool target_moving_ = false;  // the target moves faster than moving_speed (hysteresis)
  bool misaligned_ = false;     // off the face's normal beyond its tolerance (hysteresis)
  double face_offset_ = 0.0;    // m, the origin's sideways offset from the face's normal
  double last_t_ = 0.0;
  double walking_time_ = 0.0;
  double search_turn_ = 0.0;
  double scan_travel_ = 0.0;
  std::optional<double> standing_elevation_;  // rad: the optical axis's when the search began
};

}  // namespace servowalk::control
