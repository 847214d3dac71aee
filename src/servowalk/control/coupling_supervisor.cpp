#include "servowalk/control/coupling_supervisor.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "servowalk/model/yaw.hpp"

namespace servowalk::control {

namespace {

// The forward gain at a forward error t_x (m): k_v, raised near the goal to √(2 a / |t_x|) (the
// speed from which braking at a stops in |t_x|), never above the speed at the bound.
double forwardGain(const CouplingSupervisorSettings& settings, double t_x) {
  const coupling::CouplingSettings& law = settings.law;
  const double distance = std::abs(t_x);
  if (settings.braking_deceleration <= 0.0 || distance <= 0.0) {
    return law.k_v;
  }
  const double braking = std::sqrt(2.0 * settings.braking_deceleration / distance);
  const double at_bound = law.k_v * law.t_x_limit / distance;
  return std::max(law.k_v, std::min(braking, at_bound));
}

// The sideways offset (walking frame y, m) of X_world_walk's origin from the line through the
// target along its face's normal (the target frame's z, on the floor); 0 from behind the face.
double offsetFromFaceNormal(const model::SE3& X_world_walk, const model::SE3& X_world_target) {
  Eigen::Vector3d normal = X_world_target.R.col(2);
  normal.z() = 0.0;
  if (normal.norm() < 1e-6) {
    return 0.0;
  }
  normal.normalize();
  Eigen::Vector3d from_target = X_world_walk.p - X_world_target.p;
  from_target.z() = 0.0;
  const double along = normal.dot(from_target);
  if (along <= 0.0) {
    return 0.0;
  }
  return (X_world_walk.R.transpose() * (from_target - along * normal)).y();
}

// Hysteresis: `value` beyond twice `threshold` turns a flag on, back within `threshold` off.
bool beyond(bool on, double value, double threshold) {
  return value > (on ? 1.0 : 2.0) * threshold;
}

}  // namespace

CouplingSupervisor::CouplingSupervisor(const CouplingSupervisorSettings& settings, int gait_samples)
    : settings_(settings),
      unbounded_law_(settings.law),
      decision_(settings.law),
      origin_(gait_samples),
      scan_(settings.scan, settings.search_yaw_rate) {
  unbounded_law_.t_x_limit = unbounded_law_.theta_limit = std::numeric_limits<double>::infinity();
}

void CouplingSupervisor::reset(double t, const Eigen::Vector2d& p_world_com) {
  origin_.reset(p_world_com);
  decision_ = coupling::WalkDecision(settings_.law);
  errors_ = {};
  unbounded_ = {};
  requested_ = {};
  commanded_.setZero();
  walking_ = false;
  searching_ = false;
  reaching_ = false;
  target_moving_ = false;
  misaligned_ = false;
  face_offset_ = 0.0;
  last_t_ = t;
  walking_time_ = 0.0;
  search_turn_ = 0.0;
  scan_travel_ = 0.0;
  standing_elevation_.reset();
}

void CouplingSupervisor::update(double t, VisualServo& servo, WalkingBridge& walk) {
  const walking::WalkingReferences& plan = walk.generator().references();
  origin_.add(plan.com_position.head<2>());
  const std::optional<model::SE3> desired = servo.desiredHandPose(t);
  errors_ = {};
  unbounded_ = {};
  requested_ = {};
  walking_ = false;
  const bool tracked = desired && !servo.targetLost(t);
  if (tracked) {
    couple(t, servo, plan.heading, desired->p);
  } else {
    decision_.update({0.0, 0.0});
  }
  // The reach while walking starts within the stop zone's yaw and ends outside the start zone's
  // (hysteresis), or beyond reach_while_walking, or with the target lost.
  const double theta_zone = reaching_ ? settings_.law.start_theta : settings_.law.stop_theta;
  reaching_ = tracked && std::abs(errors_.t_x) < settings_.reach_while_walking &&
              std::abs(errors_.theta_gaze) < theta_zone;
  const double dt = std::max(t - last_t_, 0.0);
  searching_ =
      !desired && settings_.search_yaw_rate != 0.0 && search_turn_ < settings_.search_angle;
  if (searching_) {
    search(dt, servo, plan.heading);
  }
  const Eigen::Vector3d limits(settings_.max_acceleration * dt, settings_.max_acceleration * dt,
                               settings_.max_yaw_acceleration * dt);
  const Eigen::Vector3d wanted(requested_.vx, requested_.vy, requested_.yaw_rate);
  commanded_ += (wanted - commanded_).cwiseMax(-limits).cwiseMin(limits);
  walk.setVelocity(commanded_);
  const bool standing =
      walk.generator().phase() == walking::WalkingPatternGenerator::Phase::kStanding;
  // Not toward a lost target's last estimate: it may have moved since.
  servo.enableHand(reaching_ || (tracked && standing && !walking_));
  if ((walking_ || requested_.yaw_rate != 0.0) && t > last_t_) {
    walking_time_ += t - last_t_;
  }
  last_t_ = t;
}

void CouplingSupervisor::couple(double t, const VisualServo& servo, double heading,
                                const Eigen::Vector3d& p_world_hand_desired) {
  const model::SE3 X_world_walk{model::rotZ(heading),
                                Eigen::Vector3d(origin().x(), origin().y(), 0.0)};
  const model::SE3 X_world_target = servo.tracker().pose(t);
  const Eigen::Vector3d v_world_target = servo.tracker().velocity(t).head<3>();
  // t_x from the walking frame's origin rather than from the hand: the hand's own reach must
  // not feed back into the walk (it would walk away once the hand moves).
  errors_ = coupling::visualErrors(X_world_walk, X_world_walk.p, p_world_hand_desired,
                                   servo.cameraPose());
  if (settings_.heading_error == HeadingError::kBearing) {
    errors_.theta_gaze = coupling::bearingError(X_world_walk, X_world_target.p);
  }
  errors_.t_x -= settings_.reach_distance;
  // A moving target keeps the robot walking, so that it follows rather than stopping at the
  // target and restarting once it has gone out of reach; so does an offset from the face.
  target_moving_ = settings_.moving_speed > 0.0 &&
                   beyond(target_moving_, v_world_target.head<2>().norm(), settings_.moving_speed);
  const CouplingSupervisorSettings::FaceAlignment& face = settings_.face_alignment;
  face_offset_ = offsetFromFaceNormal(X_world_walk, X_world_target);
  misaligned_ = face.gain > 0.0 && beyond(misaligned_, std::abs(face_offset_), face.tolerance);
  walking_ = decision_.update(errors_) || target_moving_ || misaligned_;
  coupling::CouplingSettings law = settings_.law;
  law.k_v = unbounded_law_.k_v = forwardGain(settings_, errors_.t_x);
  unbounded_ = coupling::couplingLaw(errors_, unbounded_law_);
  if (walking_) {
    requested_ = coupling::couplingLaw(errors_, law);
    requested_.vy = std::clamp(-face.gain * face_offset_, -face.limit, face.limit);
    // Only a moving target's velocity: a still one's estimate is the perception's noise.
    if (target_moving_ || settings_.moving_speed <= 0.0) {
      followTarget(X_world_walk, X_world_target.p, v_world_target);
    }
  }
}

void CouplingSupervisor::followTarget(const model::SE3& X_world_walk,
                                      const Eigen::Vector3d& p_world_target,
                                      const Eigen::Vector3d& v_world_target) {
  const double gain = settings_.target_velocity_feedforward;
  const Eigen::Vector3d p = X_world_walk.actInvPoint(p_world_target);
  const Eigen::Vector3d v = X_world_walk.R.transpose() * v_world_target;
  requested_.vx += gain * v.x();
  requested_.vy += gain * v.y();
  if (settings_.heading_error == HeadingError::kBearing) {
    // The bearing's rate from the target's own motion, its distance floored (at the goal the
    // target is within reach: its bearing turns fast for small motions).
    constexpr double kMinDistance = 0.3;  // m
    const double squared = std::max(p.head<2>().squaredNorm(), kMinDistance * kMinDistance);
    requested_.yaw_rate += gain * (p.x() * v.y() - p.y() * v.x()) / squared;
  }
}

void CouplingSupervisor::search(double dt, VisualServo& servo, double heading) {
  const model::SE3& X_world_camera = servo.cameraPose();
  if (!standing_elevation_) {
    standing_elevation_ = std::asin(std::clamp(X_world_camera.R(2, 2), -1.0, 1.0));
  }
  const bool turning = scan_travel_ >= scan_.sweepLength();
  if (turning) {
    requested_.yaw_rate = settings_.search_yaw_rate;
    search_turn_ += std::abs(commanded_.z()) * dt;
  }
  // The gaze's point: kLookDistance along the scan's direction from the camera, moving with the
  // scan and the body's turn.
  constexpr double kLookDistance = 3.0;  // m
  const ScanPoint point = scan_.at(scan_travel_);
  const GazeDirection& d = point.direction;
  const GazeDirection& rate = point.rate;
  const double yaw = heading + d.yaw;
  const double elevation = *standing_elevation_ + d.raise;
  const Eigen::Vector3d u(std::cos(elevation) * std::cos(yaw), std::cos(elevation) * std::sin(yaw),
                          std::sin(elevation));
  const Eigen::Vector3d du_dyaw(-std::cos(elevation) * std::sin(yaw),
                                std::cos(elevation) * std::cos(yaw), 0.0);
  const Eigen::Vector3d du_delevation(-std::sin(elevation) * std::cos(yaw),
                                      -std::sin(elevation) * std::sin(yaw), std::cos(elevation));
  const double speed = settings_.scan.rate;
  const Eigen::Vector3d v_world_point =
      kLookDistance *
      (du_dyaw * (rate.yaw * speed + commanded_.z()) + du_delevation * rate.raise * speed);
  servo.lookAt(X_world_camera.p + kLookDistance * u, v_world_point);
  scan_travel_ += speed * dt;
}

}  // namespace servowalk::control
