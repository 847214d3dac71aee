#pragma once

#include <array>

#include "servowalk/walking/quintic.hpp"
#include "servowalk/walking/swing_height.hpp"
#include "servowalk/walking/walking_mpc.hpp"

namespace servowalk::walking {

// Settings of the walking pattern generator around the MPC; defaults for an HRP-4-class robot.
struct PatternSettings {
  WalkingMpcSettings mpc;
  double step_height = 0.05;      // m, swing apex above the ground
  int stop_steps = 2;             // steps taken after the reference falls to zero
  double max_relative_yaw = 0.4;  // rad between consecutive feet
  double zero_velocity = 1e-3;    // a reference below this (m/s, rad/s) counts as zero
  double ending_time = 1.0;       // s to centre the CoM between the feet when stopping
  // The swing's last landing_height (m) entered at landing_speed (m/s) and descended decelerating
  // to rest at the floor (SwingHeight); 0: the classic profile, also at rest at the floor.
  double landing_height = 0.0;
  double landing_speed = 0.005;
};

// The reference of one foot's sole frame: position (m, world; z above the ground), yaw (rad),
// their first and second time derivatives, and its contact state.
struct FootReference {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
  double yaw = 0.0;
  double yaw_rate = 0.0;
  double yaw_acceleration = 0.0;
  bool in_contact = true;
  bool releasing = false;  // in contact, lifting off at the end of this double support
};

// What the whole-body controller follows: the CoM (world; its height constant) and the feet,
// indexed by Side (0 left, 1 right), and the walking frame's heading (rad).
struct WalkingReferences {
  Eigen::Vector3d com_position = Eigen::Vector3d::Zero();
  Eigen::Vector3d com_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d com_acceleration = Eigen::Vector3d::Zero();
  std::array<FootReference, 2> feet;
  double heading = 0.0;
};

// The walking state machine around the Herdt MPC: stands in double support, starts with a
// double-support step that moves the ZMP onto the first support foot once the velocity
// reference leaves zero, walks (MPC every sample, CoM at constant jerk in between, swing feet
// re-planned as quintics towards the latest footstep, frozen near touchdown), takes
// `stop_steps` more steps once the reference is zero and ends centring the CoM between the
// feet. Steps last step_samples samples: single support, then one sample of double support.
class WalkingPatternGenerator {
 public:
  enum class Phase { kStanding, kStarting, kWalking, kEnding };

  // Both feet on the ground and the CoM at rest at `p_world_com`.
  WalkingPatternGenerator(const PatternSettings& settings, const Footstep& left,
                          const Footstep& right, const Eigen::Vector3d& p_world_com);

  // The reference velocity in the walking frame: (vx, vy) m/s and yaw rate rad/s.
  void setVelocity(const Eigen::Vector3d& velocity) { velocity_ = velocity; }
  // The controller's CoM position and velocity (world x-y), which replace the plan's at the
  // next MPC sample so that disturbances are absorbed.
  void setMeasuredCom(const Eigen::Vector2d& p, const Eigen::Vector2d& v);

  // Advances by dt (s, a divisor of the MPC period); kOptimal unless an MPC solve failed.
  qp::Status tick(double dt);

  [[nodiscard]] const WalkingReferences& references() const { return references_; }
  [[nodiscard]] Phase phase() const { return phase_; }
  [[nodiscard]] int steps() const { return steps_; }
  [[nodiscard]] const Footstep& support() const { return support_; }
  [[nodiscard]] const WalkingMpc& mpc() const { return mpc_; }

 private:
  bool velocityIsZero() const;
  qp::Status sample();
  qp::Status solveMpc();
  void startWalking();
  void endStep();
  void startEnding();
  void planSwing();
  [[nodiscard]] double stepTime() const;
  [[nodiscard]] double swingDuration() const;
  [[nodiscard]] bool willStepAgain() const;
  void updateCom();
  void updateFeet();
  void updateSwingFoot(FootReference& foot) const;

  PatternSettings settings_;
  WalkingMpc mpc_;
  Phase phase_ = Phase::kStanding;
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();
  std::array<Footstep, 2> feet_;  // where each foot stands (or last stood)
  Footstep support_;
  Footstep next_;                                    // the next footstep, as last planned
  Eigen::Vector3d com_x_ = Eigen::Vector3d::Zero();  // (c, ċ, c̈) at the last sample
  Eigen::Vector3d com_y_ = Eigen::Vector3d::Zero();
  double com_height_ = 0.0;
  double jerk_x_ = 0.0;
  double jerk_y_ = 0.0;
  double heading_ = 0.0;
  int samples_in_step_ = 0;
  int steps_ = 0;
  int zero_steps_ = 0;
  double tau_ = 0.0;  // s since the last sample
  SwingHeight swing_height_;
  std::array<Quintic, 3> swing_;   // x, y, yaw of the swing foot, from swing_plan_time_ on
  double swing_plan_time_ = 0.0;   // s into the step when swing_ was planned
  std::array<Quintic, 2> ending_;  // CoM x, y towards the centre when ending
  double ending_elapsed_ = 0.0;
  bool pending_measurement_ = false;
  Eigen::Vector2d measured_p_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d measured_v_ = Eigen::Vector2d::Zero();
  WalkingReferences references_;
};

}  // namespace servowalk::walking
