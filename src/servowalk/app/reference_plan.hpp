#pragma once

#include <Eigen/Core>
#include <vector>

#include "servowalk/app/scenario.hpp"
#include "servowalk/model/se3.hpp"
#include "servowalk/wbc/controller.hpp"

namespace servowalk::app {

// A smooth 0 → 1 blend and its first two time derivatives (1/s, 1/s^2).
struct Blend {
  double s = 0.0;
  double ds = 0.0;
  double dds = 0.0;
};

// Minimum-jerk blend s(t) = 10τ³ − 15τ⁴ + 6τ⁵, τ = t / T clamped to [0, 1] (Flash & Hogan
// 1985): zero velocity and acceleration at both ends.
[[nodiscard]] Blend minimumJerk(double t, double T);

// The end of one reach target's window, and the pose the hand must then hold.
struct ReachCheckpoint {
  double time = 0.0;  // s
  model::SE3 X_world_target;
};

// The scripted references of a scenario's tasks (com_sway, reach, foot_lift) as functions of
// time, applied to a WholeBodyController before each of its ticks. Every reference is smooth
// (minimum-jerk or a faded sinusoid) and comes with its velocity and acceleration as feed
// forward: a step of several cm under CoM stiffness 1000 asks for accelerations the QP cannot
// give without breaking its contacts. Allocates only in start().
class ReferencePlan {
 public:
  ReferencePlan(const Tasks& tasks, const model::RobotModule& module);

  // Captures the initial references of a controller just reset (CoM, feet, hands) and gives
  // the reaching hand its weight `hand_weight`; the reach checkpoints are built here.
  void start(wbc::WholeBodyController& controller, double hand_weight);
  // Sets every reference for time t (s) and adds or removes contacts on schedule.
  void apply(wbc::WholeBodyController& controller, double t);

  // The CoM reference of the last apply() (world, m).
  [[nodiscard]] const Eigen::Vector3d& comReference() const { return p_world_com_ref_; }
  // True while the CoM sways (fades included): the window of the RMS tracking error.
  [[nodiscard]] bool swaying(double t) const;
  [[nodiscard]] const std::vector<ReachCheckpoint>& reachCheckpoints() const {
    return checkpoints_;
  }
  // End of the scripted motions (s): after it every reference stays constant.
  [[nodiscard]] double end() const { return end_; }

 private:
  void applyCom(wbc::WholeBodyController& controller, double t);
  void applyReach(wbc::WholeBodyController& controller, double t);
  void applyFootLift(wbc::WholeBodyController& controller, double t);
  // Offset, velocity and acceleration of the CoM's shift over the support foot at t.
  void supportShift(double t, Eigen::Vector3d& p, Eigen::Vector3d& v, Eigen::Vector3d& a) const;

  Tasks tasks_;
  const model::RobotModule& module_;
  double ramp_time_ = 0.1;  // s, the controller's contact ramp
  Eigen::Vector3d p_world_com0_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_world_com_ref_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d shift_ = Eigen::Vector3d::Zero();  // CoM offset over the support foot, m
  model::SE3 X_world_foot0_;
  model::SE3 X_world_hand0_;
  std::vector<ReachCheckpoint> checkpoints_;
  bool contact_removed_ = false;
  bool contact_added_ = false;
  double end_ = 0.0;
};

}  // namespace servowalk::app
