#include "closed_loop.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "servowalk/model/forward_kinematics.hpp"
#include "servowalk/model/frames.hpp"
#include "servowalk/model/rpy.hpp"
#include "servowalk/model/standing_pose.hpp"

namespace servowalk::control::testing {

model::SE3 targetFacingTheOrigin(const Eigen::Vector3d& p_world_target) {
  const double yaw = std::atan2(-p_world_target.y(), -p_world_target.x());
  model::SE3 X;
  X.R.col(2) = Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0.0);
  X.R.col(1) = Eigen::Vector3d::UnitZ();
  X.R.col(0) = X.R.col(1).cross(X.R.col(2));
  X.p = p_world_target;
  return X;
}

wbc::SensorReadings idealReadings(const model::RobotModule& robot, const wbc::RobotState& state,
                                  double t) {
  model::Data data(robot.model);
  model::forwardKinematics(robot.model, data, state.q, state.v);
  const int nj = robot.model.njoints();
  wbc::SensorReadings readings;
  readings.stamp = t;
  readings.joint_positions = state.q.tail(nj);
  readings.joint_velocities = state.v.tail(nj);
  const int imu = robot.sensors.imu;
  readings.imu.orientation = Eigen::Quaterniond(model::framePlacement(robot.model, data, imu).R);
  readings.imu.angular_velocity =
      model::frameVelocity(robot.model, data, imu, model::Reference::kLocal).tail<3>();
  return readings;
}

VisualWalkingSettings missionSettings() {
  VisualWalkingSettings settings;
  settings.whole_body.posture = {1.0, 0.1};
  settings.whole_body.hand.weight = 0.0;
  WalkingSettings& walk = settings.walking.emplace();
  walk.zmp_margin_x = 0.04;
  walk.zmp_weight = 10.0;
  walk.lateral_step_weight = 300.0;
  VisualServoSettings& visual = settings.visual.emplace();
  visual.gaze.emplace();
  visual.gaze->gains = {10.0, 500.0};
  HandServoSettings& hand = visual.hand.emplace();
  hand.X_target_desired = {
      model::rotationFromRpy(Eigen::Vector3d(0.0, 30.0, 90.0) * std::numbers::pi / 180.0),
      Eigen::Vector3d(0.13, -0.03, 0.06)};
  hand.gains = {10.0, 1000.0};
  CouplingSupervisorSettings& coupling = settings.coupling.emplace();
  coupling.law.k_theta = 1.5;
  coupling.law.stop_t_x = 0.03;
  coupling.search_yaw_rate = 0.3;
  return settings;
}

SyntheticCamera::SyntheticCamera(const model::RobotModule& robot, double rate_hz)
    : robot_(robot),
      camera_(vision::PinholeCamera::fromSpec(robot.camera)),
      period_(1.0 / rate_hz),
      data_(robot.model) {}

const vision::TargetObservation& SyntheticCamera::observe(double t, const wbc::RobotState& state,
                                                          const model::SE3& X_world_target,
                                                          bool hidden) {
  if (t + 1e-9 < next_capture_) {
    return latest_;
  }
  next_capture_ += period_;
  model::forwardKinematics(robot_.model, data_, state.q, state.v);
  const model::SE3 X_camera_target =
      model::framePlacement(robot_.model, data_, robot_.camera.frame).inverse() * X_world_target;
  const Eigen::Vector3d& p = X_camera_target.p;
  vision::TargetObservation seen;
  seen.stamp = t;
  if (!hidden && p.z() > 0.05) {
    seen.normalised = p.head<2>() / p.z();
    seen.pixel = camera_.toPixel(seen.normalised);
    seen.depth = p.z();
    seen.X_camera_target = X_camera_target;
    seen.visible = camera_.inImage(seen.pixel);
  }
  latest_ = seen;
  return latest_;
}

ClosedLoop::ClosedLoop(const model::RobotModule& robot, const VisualWalkingSettings& settings)
    : controller_(robot, settings),
      camera_(robot, 30.0),
      state_{model::halfSittingOnFloor(robot), Eigen::VectorXd::Zero(robot.model.nv)},
      dt_(settings.whole_body.dt) {
  controller_.reset(state_, 0.0);
}

void ClosedLoop::tick(const vision::TargetObservation& observation) {
  t_ = ticks_ * dt_;
  command_ = &controller_.tick(state_, observation, t_);
  state_.q = controller_.wholeBody().integratedConfiguration();
  state_.v = controller_.wholeBody().integratedVelocity();
  const WalkingBridge* walk = controller_.walking();
  healthy_ = healthy_ && command_->q_desired.allFinite() && command_->v_desired.allFinite() &&
             command_->tau.allFinite() && !command_->fallback &&
             (walk == nullptr || walk->mpcFailures() == 0);
  ++ticks_;
}

void ClosedLoop::runUntil(double until, const Check& check) {
  while (ticks_ * dt_ < until - 1e-9) {
    tick(nothing_);
    if (check) {
      check(t_);
    }
  }
}

void ClosedLoop::runUntil(double until, const model::SE3& X_world_target,
                          const std::function<bool(double)>& hidden, const Check& check) {
  while (ticks_ * dt_ < until - 1e-9) {
    const double t = ticks_ * dt_;
    tick(camera_.observe(t, state_, X_world_target, hidden && hidden(t)));
    if (check) {
      check(t_);
    }
  }
}

}  // namespace servowalk::control::testing
