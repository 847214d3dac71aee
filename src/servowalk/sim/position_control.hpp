#pragma once

#include <Eigen/Core>

#include "servowalk/sim/drive_loop.hpp"
#include "servowalk/sim/position_servo.hpp"
#include "servowalk/sim/simulation.hpp"

namespace servowalk::sim {

// A robot in position mode: between two control ticks, its servos track the tick's targets,
// held constant, with torques recomputed from the fresh MuJoCo state before every physics step,
// as a robot's motor drivers run their PD faster than the controller (DriveLoop). Holding
// allocates nothing.
class PositionControl {
 public:
  explicit PositionControl(const model::RobotModule& module);

  // Runs `steps` physics steps toward (q_ref, v_ref) (per actuated joint, rad and rad/s); stops
  // at the first step that diverges.
  HoldResult hold(Simulation& simulation, const Eigen::Ref<const Eigen::VectorXd>& q_ref,
                  const Eigen::Ref<const Eigen::VectorXd>& v_ref, int steps);
  // The same with a feed-forward torque added to the PD (N m, per actuated joint):
  // τ = kp (q_ref - q) + kd (q̇_ref - q̇) + τ_ff, which a position servo realises as the
  // offset target q_ref + τ_ff / kp.
  HoldResult hold(Simulation& simulation, const Eigen::Ref<const Eigen::VectorXd>& q_ref,
                  const Eigen::Ref<const Eigen::VectorXd>& v_ref,
                  const Eigen::Ref<const Eigen::VectorXd>& tau_feedforward, int steps);

  // Joint torques (N m) applied at the first step of the last hold.
  [[nodiscard]] const Eigen::VectorXd& firstStepTorque() const { return loop_.firstStepTorque(); }
  [[nodiscard]] const PositionServo& servo() const { return servo_; }

 private:
  PositionServo servo_;
  DriveLoop loop_;
  Eigen::VectorXd q_offset_ref_;  // q_ref + τ_ff / kp
};

}  // namespace servowalk::sim
