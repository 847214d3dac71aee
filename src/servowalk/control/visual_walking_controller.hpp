#pragma once

#include <optional>

#include "servowalk/control/coupling_supervisor.hpp"
#include "servowalk/control/floating_base_estimator.hpp"
#include "servowalk/control/stabilizer.hpp"
#include "servowalk/control/visual_servo.hpp"
#include "servowalk/control/walking_bridge.hpp"
#include "servowalk/model/data.hpp"
#include "servowalk/model/robot_module.hpp"
#include "servowalk/vision/target_observation.hpp"
#include "servowalk/wbc/controller.hpp"
#include "servowalk/wbc/robot_state.hpp"
#include "servowalk/wbc/sensor_readings.hpp"

namespace servowalk::control {

// What the controller is made of. Each optional part is absent when not set: the whole-body
// controller alone stands (its tasks' references are then the caller's to move).
struct VisualWalkingSettings {
  wbc::ControllerSettings whole_body;                  // gains, weights, control period and mode
  FloatingBaseEstimator::Settings estimator;           // ticks from sensor readings
  std::optional<WalkingSettings> walking;              // the pattern generator and its bridge
  std::optional<VisualServoSettings> visual;           // the tracker, gaze and hand tasks
  std::optional<CouplingSupervisorSettings> coupling;  // needs walking, gaze and hand
  // The walking stabiliser (needs walking and position mode); it acts in ticks from sensor
  // readings only, which give it the feet's forces.
  std::optional<StabilizerSettings> stabilizer;
};

// The controller of Agravante & Chaumette, "Combining visual servoing and walking in an
// acceleration resolved whole-body control framework": a wbc::WholeBodyController (the
// weighted QP with a floating base and contact forces), visual servoing tasks inside its QP
// (VisualServo), a Herdt et al. 2010 walking pattern generator bridged to its tasks and
// contacts (WalkingBridge), and the paper's coupling of the visual errors to the walk
// (CouplingSupervisor). It reads a measured wbc::RobotState and the latest target observation
// and writes a wbc::Command; it knows no simulator, camera driver or robot middleware, so a
// user's own loop drives it as ours does (docs/architecture.md).
//
// One tick at time t, top to bottom:
//   1. kinematics of the state the QP solves at: the integrated state in position mode (the
//      tasks and the walk live in that world; taken before step 5's base correction, which
//      is zero unless the walk re-anchors), the measured one in torque mode;
//   2. VisualServo::update: the observation into the tracker, the tasks' targets and weights;
//   3. CouplingSupervisor::update: the visual errors into the walk's velocity, the hand's gate;
//   4. WalkingBridge::apply: re-anchoring, the MPC, the CoM, feet, contacts and torso refs;
//   5. wbc::WholeBodyController::tick: the QP, the integration, the command.
// Nothing allocates in tick() (tested with a counting allocator).
class VisualWalkingController {
 public:
  // Throws std::invalid_argument when `coupling` is set without `walking` or without both
  // visual tasks, or `stabilizer` without `walking` or in torque mode. `robot` must outlive
  // the controller.
  VisualWalkingController(const model::RobotModule& robot, const VisualWalkingSettings& settings);
  VisualWalkingController(model::RobotModule&& robot, const VisualWalkingSettings&) = delete;
  VisualWalkingController(const VisualWalkingController&) = delete;
  VisualWalkingController& operator=(const VisualWalkingController&) = delete;

  // Starts from a measured state with both feet in contact at time t (s): every task's
  // reference becomes the current pose, the posture's the module's half-sitting; the walk
  // stands, the tracker has seen nothing.
  void reset(const wbc::RobotState& measured, double t);
  // One control tick at time t (s), with the latest observation perception delivered (the
  // same one again until a newer one comes; an invisible one only ages the estimate).
  const wbc::Command& tick(const wbc::RobotState& measured,
                           const vision::TargetObservation& observation, double t);
  // One tick with nothing observed.
  const wbc::Command& tick(const wbc::RobotState& measured, double t);
  // One tick from what a real robot measures: the floating base is estimated from the
  // encoders, the IMU and the feet's force/torque sensors (FloatingBaseEstimator), the tick
  // runs on that estimate and, walking in position mode with a stabiliser, the stabiliser's
  // joint offsets are added to the joint targets.
  const wbc::Command& tick(const wbc::SensorReadings& readings,
                           const vision::TargetObservation& observation, double t);

  // The parts; walking(), visualServo() and coupling() are null when not configured.
  [[nodiscard]] wbc::WholeBodyController& wholeBody() { return whole_body_; }
  [[nodiscard]] const wbc::WholeBodyController& wholeBody() const { return whole_body_; }
  [[nodiscard]] WalkingBridge* walking() { return walking_ ? &*walking_ : nullptr; }
  [[nodiscard]] const WalkingBridge* walking() const { return walking_ ? &*walking_ : nullptr; }
  [[nodiscard]] VisualServo* visualServo() { return visual_ ? &*visual_ : nullptr; }
  [[nodiscard]] const VisualServo* visualServo() const { return visual_ ? &*visual_ : nullptr; }
  [[nodiscard]] const CouplingSupervisor* coupling() const {
    return coupling_ ? &*coupling_ : nullptr;
  }
  [[nodiscard]] const Stabilizer* stabilizer() const {
    return stabilizer_ ? &*stabilizer_ : nullptr;
  }
  [[nodiscard]] const VisualWalkingSettings& settings() const { return settings_; }
  // The estimator of the ticks from sensor readings, reset with the controller.
  [[nodiscard]] const FloatingBaseEstimator& estimator() const { return estimator_; }

  // Kinematics and CoM of the state the last tick's QP solved at, where its tasks and walk were
  // set (when re-anchoring moved the base, they were set at the state before the correction).
  [[nodiscard]] const model::Data& solvedKinematics() const { return whole_body_.data(); }

 private:
  void updateKinematics(const wbc::RobotState& measured);
  void stabilize();

  VisualWalkingSettings settings_;
  wbc::WholeBodyController whole_body_;
  FloatingBaseEstimator estimator_;
  std::optional<VisualServo> visual_;
  std::optional<WalkingBridge> walking_;
  std::optional<CouplingSupervisor> coupling_;
  std::optional<Stabilizer> stabilizer_;
  model::Data measured_data_;    // kinematics of the measured state, walking in position mode
  const model::Data* measured_;  // measured_data_, or the solved kinematics in torque mode
  vision::TargetObservation nothing_seen_;
  wbc::Command command_;  // the whole-body controller's, with the stabiliser's offsets
};

}  // namespace servowalk::control
