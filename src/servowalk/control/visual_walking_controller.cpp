#include "servowalk/control/visual_walking_controller.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "servowalk/control/walking_timing.hpp"
#include "servowalk/model/center_of_mass.hpp"
#include "servowalk/model/forward_kinematics.hpp"

namespace servowalk::control {

namespace {

const VisualWalkingSettings& checked(const VisualWalkingSettings& settings) {
  if (settings.walking) {
    if (const auto error = walkingTimingError(*settings.walking, settings.whole_body)) {
      throw std::invalid_argument("VisualWalkingController: walking." + error->key + ": " +
                                  error->what);
    }
  }
  if (settings.stabilizer && !settings.walking) {
    throw std::invalid_argument("VisualWalkingController: the stabiliser needs walking settings");
  }
  if (settings.stabilizer && settings.whole_body.mode != wbc::ControlMode::kPosition) {
    throw std::invalid_argument("VisualWalkingController: the stabiliser needs position mode");
  }
  if (settings.coupling) {
    if (!settings.walking) {
      throw std::invalid_argument("VisualWalkingController: coupling needs walking settings");
    }
    if (!settings.visual || !settings.visual->gaze || !settings.visual->hand) {
      throw std::invalid_argument(
          "VisualWalkingController: coupling needs both the gaze and the hand task");
    }
  }
  return settings;
}

}  // namespace

VisualWalkingController::VisualWalkingController(const model::RobotModule& robot,
                                                 const VisualWalkingSettings& settings)
    : settings_(checked(settings)),
      whole_body_(robot, settings.whole_body),
      estimator_(robot, settings.estimator),
      measured_data_(whole_body_.model()),
      measured_(&whole_body_.data()) {
  if (settings.visual) {
    visual_.emplace(robot, *settings.visual, whole_body_);
  }
  if (settings.walking) {
    walking_.emplace(*settings.walking, settings.whole_body.dt);
  }
  if (settings.coupling) {
    // Two steps of the walk in control periods: the gait cycle of the coupling's origin.
    const int gait_samples =
        static_cast<int>(std::lround(2.0 * settings.walking->step_time / settings.whole_body.dt));
    coupling_.emplace(*settings.coupling, gait_samples);
  }
  if (settings.stabilizer) {
    stabilizer_.emplace(robot, *settings.stabilizer, settings.whole_body.dt);
  }
  command_ = whole_body_.command();
}

void VisualWalkingController::reset(const wbc::RobotState& measured, double t) {
  whole_body_.reset(measured, t);
  estimator_.reset(measured, t);
  if (visual_) {
    visual_->reset();
  }
  if (walking_) {
    walking_->start(whole_body_, t);
  }
  if (coupling_) {
    coupling_->reset(t, walking_->generator().references().com_position.head<2>());
  }
  if (stabilizer_) {
    stabilizer_->reset();
  }
  command_ = whole_body_.command();
}

void VisualWalkingController::updateKinematics(const wbc::RobotState& measured) {
  // In torque mode the QP solves at the measured state: its kinematics are the solved ones.
  measured_ = &whole_body_.prepare(measured);
  if (walking_ && settings_.whole_body.mode == wbc::ControlMode::kPosition) {
    model::forwardKinematics(whole_body_.model(), measured_data_, measured.q, measured.v);
    model::centerOfMass(whole_body_.model(), measured_data_);
    measured_ = &measured_data_;
  }
}

const wbc::Command& VisualWalkingController::tick(const wbc::RobotState& measured,
                                                  const vision::TargetObservation& observation,
                                                  double t) {
  updateKinematics(measured);
  if (visual_) {
    visual_->update(t, observation, whole_body_.data());
  }
  if (coupling_) {
    coupling_->update(t, *visual_, *walking_);
  }
  if (walking_) {
    walking_->apply(whole_body_, t, *measured_, whole_body_.data());
  }
  return whole_body_.tick(measured, t);
}

const wbc::Command& VisualWalkingController::tick(const wbc::RobotState& measured, double t) {
  return tick(measured, nothing_seen_, t);
}

const wbc::Command& VisualWalkingController::tick(const wbc::SensorReadings& readings,
                                                  const vision::TargetObservation& observation,
                                                  double t) {
  const wbc::Command& command = tick(estimator_.update(readings), observation, t);
  if (!stabilizer_) {
    return command;
  }
  command_ = command;
  stabilize();
  return command_;
}

void VisualWalkingController::stabilize() {
  const wbc::WholeBodyQp& qp = whole_body_.qp();
  const double left = std::max(qp.contactWrench(0)[2], 0.0);
  const double right = std::max(qp.contactWrench(1)[2], 0.0);
  const WalkingBridge& walk = *walking_;
  Stabilizer::Input input;
  input.plan = &walk.generator().references();
  input.omega = walk.omega();
  input.floor_z = walk.floorHeight();
  input.X_world_sole_ref = {whole_body_.foot(wbc::Foot::kLeft).reference(),
                            whole_body_.foot(wbc::Foot::kRight).reference()};
  input.planned_contact = {whole_body_.inContact(wbc::Foot::kLeft),
                           whole_body_.inContact(wbc::Foot::kRight)};
  input.sensed_contact = estimator_.inContact();
  input.left_share = left + right > 0.0 ? left / (left + right) : 0.5;
  input.measured = measured_;
  input.forces = &estimator_.feet();
  input.solved = &whole_body_.data();
  stabilizer_->update(input);
  command_.q_desired += stabilizer_->jointOffsets();
  walking_->setTouchdowns(stabilizer_->touching());
}

}  // namespace servowalk::control
