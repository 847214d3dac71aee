#pragma once

#include <Eigen/Core>

namespace servowalk::wbc {

// The measured state of a robot, as a state estimator or a simulator bridge provides it, in
// the free-flyer convention of model::Model: q = [p_world_base; quat (x, y, z, w); joints]
// (nq), v = [v_base; ω_base in the base frame; joint rates] (nv).
struct RobotState {
  Eigen::VectorXd q;
  Eigen::VectorXd v;
};

// How the joints are driven.
enum class ControlMode {
  kPosition,  // joint position targets for the robot's PD servos (how HRP-4 is driven)
  kTorque,    // joint torques, and a low-gain joint impedance the drives run around the
              // integrated state
};

// What the controller sends to the actuated joints, in joint order (size njoints).
struct Command {
  Eigen::VectorXd q_desired;  // rad, the controller's integrated joint positions
  Eigen::VectorXd v_desired;  // rad/s, the integrated joint rates
  Eigen::VectorXd tau;        // N m, the QP's joint torques
  // The joint impedance the drives run around (q_desired, v_desired) at their own servo rate,
  // τ_drive = tau + stiffness (q_desired − q) + damping (v_desired − q̇): in torque mode
  // ControllerSettings::torque_feedback_ratio of the module's gains, in position mode the
  // module's gains (the servos' own; with the torque fed forward, a position-controlled drive
  // applies them to q_desired + tau / stiffness). 0 for a joint without a drive.
  Eigen::VectorXd stiffness;  // N m / rad
  Eigen::VectorXd damping;    // N m s / rad
  bool fallback = false;      // the QP failed this tick and this is the safe command
};

}  // namespace servowalk::wbc
