#pragma once

#include <Eigen/Core>

#include "servowalk/sim/position_servo.hpp"
#include "servowalk/sim/simulation.hpp"

namespace servowalk::sim {

// Outcome of holding joint targets over the physics steps of one control period.
struct HoldResult {
  StepStatus status = StepStatus::kOk;
  double max_torque_ratio = 0.0;  // largest demanded |τ| / τ_max over the steps
};

// A robot in position mode: between two control ticks, its servos track the tick's targets,
// held constant, with torques recomputed from the fresh MuJoCo state before every physics step,
// as a robot's motor drivers run their PD faster than the controller. Owns its buffers, so
// holding allocates nothing. MuJoCo's sensors are computed in the last step of a hold only
// (the readings of the control tick that follows).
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
  [[nodiscard]] const Eigen::VectorXd& firstStepTorque() const { return tau_first_; }
  [[nodiscard]] const PositionServo& servo() const { return servo_; }

 private:
  PositionServo servo_;
  Eigen::VectorXd q_;  // nq, our convention
  Eigen::VectorXd v_;  // nv
  Eigen::VectorXd tau_demanded_;
  Eigen::VectorXd tau_applied_;
  Eigen::VectorXd tau_first_;
  Eigen::VectorXd q_offset_ref_;  // q_ref + τ_ff / kp
};

}  // namespace servowalk::sim
