#include "servowalk/control/visual_servo.hpp"

#include <algorithm>

#include "servowalk/model/frames.hpp"

namespace servowalk::control {

double VisualServoSettings::start() const {
  return std::max(gaze ? gaze->start : 0.0, hand ? hand->start : 0.0);
}

VisualServo::VisualServo(const model::RobotModule& robot, const VisualServoSettings& settings,
                         wbc::WholeBodyController& controller)
    : settings_(settings),
      robot_(robot),
      controller_(controller),
      camera_(vision::PinholeCamera::fromSpec(robot.camera)),
      s_desired_(settings.gaze && settings.gaze->desired
                     ? camera_.toNormalised(*settings.gaze->desired)
                     : Eigen::Vector2d::Zero()),
      tracker_(settings.tracker),
      gaze_(robot.model, robot.camera.frame),
      pbvs_(robot.model, settings.hand && settings.hand->hand == wbc::Foot::kLeft
                             ? robot.left_hand
                             : robot.right_hand) {
  gaze_.setDesired(s_desired_);
  if (settings.gaze) {
    controller.qp().addTask(gaze_, wbc::TaskGains::uniform(2, settings.gaze->gains.stiffness, 0.0));
  }
  if (settings.hand) {
    pbvs_.setGraspOffset(settings.hand->X_target_desired);
    controller.qp().addTask(pbvs_, wbc::TaskGains::uniform(6, settings.hand->gains.stiffness, 0.0));
  }
}

void VisualServo::reset() {
  tracker_ = vision::TargetTracker(settings_.tracker);
  hand_enabled_ = true;
  X_world_camera_ = model::SE3();
}

void VisualServo::update(double t, const vision::TargetObservation& observation,
                         const model::Data& solved) {
  X_world_camera_ = model::framePlacement(controller_.model(), solved, robot_.camera.frame);
  tracker_.recordCameraPose(t, X_world_camera_);
  tracker_.observe(observation);
  if (tracker_.hasEstimate()) {
    const model::SE3 X_world_target = tracker_.pose(t);
    const model::Vector6d v_world_target = tracker_.velocity(t);
    gaze_.setTarget(X_world_target.p, v_world_target.head<3>());
    pbvs_.setTarget(X_world_target, v_world_target);
  }
  t_ = t;
  setWeights(t);
}

void VisualServo::lookAt(const Eigen::Vector3d& p_world, const Eigen::Vector3d& v_world) {
  if (tracker_.hasEstimate() || !settings_.gaze || t_ < settings_.gaze->start) {
    return;
  }
  gaze_.setTarget(p_world, v_world);
  controller_.gains(gaze_).weights.setConstant(settings_.gaze->gains.weight);
}

void VisualServo::setWeights(double t) {
  const bool seen = tracker_.hasEstimate();
  if (settings_.gaze) {
    const bool on = seen && t >= settings_.gaze->start;
    controller_.gains(gaze_).weights.setConstant(on ? settings_.gaze->gains.weight : 0.0);
  }
  if (settings_.hand) {
    const bool on = seen && hand_enabled_ && t >= settings_.hand->start;
    controller_.gains(pbvs_).weights.setConstant(on ? settings_.hand->gains.weight : 0.0);
  }
}

std::optional<model::SE3> VisualServo::desiredHandPose(double t) const {
  if (!tracker_.hasEstimate() || !settings_.hand) {
    return std::nullopt;
  }
  return tracker_.pose(t) * settings_.hand->X_target_desired;
}

}  // namespace servowalk::control
