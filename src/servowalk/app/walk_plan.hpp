#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>

#include "servowalk/app/scenario.hpp"
#include "servowalk/model/data.hpp"
#include "servowalk/model/se3.hpp"
#include "servowalk/walking/pattern_generator.hpp"
#include "servowalk/wbc/controller.hpp"

namespace servowalk::app {

// The walk of a scenario (tasks.walk): the velocity reference as a function of time, fed to a
// walking::WalkingPatternGenerator whose references drive a WholeBodyController before each
// of its ticks: the CoM task, both foot tasks (sole poses, with velocity and acceleration fed
// forward), the contact switches (through the controller's ramps) and the torso's yaw.
// Allocates only in start().
class WalkPlan {
 public:
  WalkPlan(const Walk& walk, double control_period);

  // Captures the initial stance and CoM of a controller just reset and builds the generator:
  // the MPC's CoM height is the CoM's height above the soles unless the scenario sets it, and
  // the nearest lateral footstep distance the initial stance's unless set.
  void start(wbc::WholeBodyController& controller);
  // Sets the references for time t (s). `measured` and `solved`: kinematics and CoM of the
  // simulator's state and of the state this tick's QP solves at (the controller's integrated
  // state in position mode, the measured one in torque mode); the scenario's com_feedback
  // picks which CoM is fed back to the generator. Returns false when the MPC failed on this
  // tick (the generator then keeps its last plan).
  bool apply(wbc::WholeBodyController& controller, double t, const model::Data& measured,
             const model::Data& solved);

  // Sets the velocity reference from now on, in place of the segments' (walking frame: vx, vy
  // m/s, yaw rate rad/s); tasks.coupling calls it every tick.
  void command(const Eigen::Vector3d& velocity) { commanded_ = velocity; }
  // The reference velocity at t (walking frame: vx, vy m/s, yaw rate rad/s; the commanded one
  // once command() was called) and its segment index (-1 outside every segment).
  [[nodiscard]] Eigen::Vector3d velocityAt(double t) const;
  [[nodiscard]] int segmentAt(double t) const;
  // Seconds when segment i begins.
  [[nodiscard]] double segmentStart(int i) const;
  [[nodiscard]] const walking::WalkingPatternGenerator& generator() const { return *generator_; }
  // The MPC's settings (CoM height, soles, margins) as started.
  [[nodiscard]] const walking::PatternSettings& settings() const { return settings_; }
  // True while the generator plans foot `side` (0 left, 1 right) on the ground.
  [[nodiscard]] bool plannedContact(int side) const;
  // The external force on the torso at t (world, N): the push, or zero.
  [[nodiscard]] Eigen::Vector3d pushAt(double t) const;
  [[nodiscard]] int mpcFailures() const { return mpc_failures_; }
  // m, |ξ_measured − ξ_solved| (x-y) at the last tick, and how many times the model was
  // re-anchored on the measured base (Walk::reanchor_dcm_error).
  [[nodiscard]] double dcmDivergence() const { return dcm_divergence_; }
  [[nodiscard]] int reanchorings() const { return reanchorings_; }

 private:
  void applyFoot(wbc::WholeBodyController& controller, int side, double t);
  void reanchor(wbc::WholeBodyController& controller, const model::Data& measured,
                const model::Data& solved);
  // The DCM ξ = c + ċ/ω of a state's CoM (x-y, m), ω of the MPC's LIPM.
  [[nodiscard]] Eigen::Vector2d dcm(const model::Data& data) const;

  Walk walk_;
  double dt_;
  walking::PatternSettings settings_;
  std::optional<walking::WalkingPatternGenerator> generator_;
  std::array<model::SE3, 2> X_world_foot0_;     // initial sole poses
  std::array<Eigen::Matrix3d, 2> R_yaw0_foot_;  // initial sole orientations, yaw removed
  Eigen::Matrix3d R_yaw0_torso_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_world_torso0_ = Eigen::Vector3d::Zero();  // unweighted: orientation only
  double heading0_ = 0.0;  // the initial heading (mean of the soles' yaws), rad
  std::array<bool, 2> in_contact_{true, true};
  std::array<bool, 2> releasing_{false, false};
  int mpc_failures_ = 0;
  double omega_ = 1.0;            // 1/s, √(g/h) of the MPC's LIPM
  double base_correction_ = 0.0;  // the scenario's controller.base_correction
  double dcm_divergence_ = 0.0;
  bool reanchoring_ = false;
  int reanchorings_ = 0;
  std::optional<Eigen::Vector3d> commanded_;
};

}  // namespace servowalk::app
