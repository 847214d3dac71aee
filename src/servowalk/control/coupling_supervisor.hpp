#pragma once

#include <Eigen/Core>
#include <numbers>

#include "servowalk/control/visual_servo.hpp"
#include "servowalk/control/walking_bridge.hpp"
#include "servowalk/coupling/visual_walking_coupling.hpp"

namespace servowalk::control {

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
  // Turning in place to look for a target not seen yet (rad/s, positive to the left; 0: stand
  // still), up to search_angle (rad) of turn.
  double search_yaw_rate = 0.0;
  double search_angle = 2.0 * std::numbers::pi;
};

// Agravante & Chaumette's coupling of visual servoing and walking as a state machine, run every
// tick after the visual servo's update and before the walk's references are set. The visual errors
// — t_x, the forward distance of the tracker's desired hand pose from the walking frame's origin
// (the planned CoM on the floor) less reach_distance, and θ_gaze, the gaze's yaw, both in the
// walking frame (the generator's heading) of the controller's world — go through
// coupling::couplingLaw (bounded, direction kept) into the walk's velocity reference, gated by
// coupling::WalkDecision and rate-limited. The hand task is on only while the generator stands and
// the decision is not to walk. A target lost stops the walk (the robot then stands, gazing at the
// last estimate); one never seen yet makes the robot turn in place at search_yaw_rate, up to
// search_angle, then stand.
class CouplingSupervisor {
 public:
  explicit CouplingSupervisor(const CouplingSupervisorSettings& settings);

  // Starts anew at time t (s): not walking, nothing asked, no search done.
  void reset(double t);

  // At time t (s): the walk's velocity reference and the hand's gate.
  void update(double t, VisualServo& servo, WalkingBridge& walk);

  // The last update's visual errors (zero while the target is not tracked), the law's output
  // without its bounds, what was asked before the rate limit (the bounded law while walking,
  // the search's turn while searching, else zero) and the rate-limited reference sent to the
  // walk (walking frame: vx, vy m/s, yaw rate rad/s).
  [[nodiscard]] const coupling::VisualErrors& errors() const { return errors_; }
  [[nodiscard]] const coupling::WalkingReference& unbounded() const { return unbounded_; }
  [[nodiscard]] const coupling::WalkingReference& requested() const { return requested_; }
  [[nodiscard]] const Eigen::Vector3d& commanded() const { return commanded_; }
  // The decision to walk at the last update, and whether it was searching.
  [[nodiscard]] bool walking() const { return walking_; }
  [[nodiscard]] bool searching() const { return searching_; }
  // Time (s) it asked to walk or, searching, to turn; yaw (rad) turned searching so far.
  [[nodiscard]] double walkingTime() const { return walking_time_; }
  [[nodiscard]] double searchTurn() const { return search_turn_; }

 private:
  CouplingSupervisorSettings settings_;
  coupling::CouplingSettings unbounded_law_;  // the law without its bounds, for the record
  coupling::WalkDecision decision_;
  coupling::VisualErrors errors_;
  coupling::WalkingReference unbounded_;
  coupling::WalkingReference requested_;
  Eigen::Vector3d commanded_ = Eigen::Vector3d::Zero();
  bool walking_ = false;
  bool searching_ = false;
  double last_t_ = 0.0;
  double walking_time_ = 0.0;
  double search_turn_ = 0.0;
};

}  // namespace servowalk::control
