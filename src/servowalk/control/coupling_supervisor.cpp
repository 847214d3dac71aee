#include "servowalk/control/coupling_supervisor.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <limits>

#include "servowalk/model/yaw.hpp"

namespace servowalk::control {

CouplingSupervisor::CouplingSupervisor(const CouplingSupervisorSettings& settings)
    : settings_(settings), unbounded_law_(settings.law), decision_(settings.law) {
  unbounded_law_.t_x_limit = unbounded_law_.theta_limit = std::numeric_limits<double>::infinity();
}

void CouplingSupervisor::reset(double t) {
  decision_ = coupling::WalkDecision(settings_.law);
  errors_ = {};
  unbounded_ = {};
  requested_ = {};
  commanded_.setZero();
  walking_ = false;
  searching_ = false;
  last_t_ = t;
  walking_time_ = 0.0;
  search_turn_ = 0.0;
}

void CouplingSupervisor::update(double t, VisualServo& servo, WalkingBridge& walk) {
  const std::optional<model::SE3> desired = servo.desiredHandPose(t);
  errors_ = {};
  unbounded_ = {};
  requested_ = {};
  walking_ = false;
  if (desired && !servo.targetLost(t)) {
    const walking::WalkingReferences& plan = walk.generator().references();
    const model::SE3 X_world_walk{
        model::rotZ(plan.heading),
        Eigen::Vector3d(plan.com_position.x(), plan.com_position.y(), 0.0)};
    // t_x from the walking frame's origin rather than from the hand: the hand's own reach
    // must not feed back into the walk (it would walk away once the hand moves).
    errors_ = coupling::visualErrors(X_world_walk, X_world_walk.p, desired->p, servo.cameraPose());
    errors_.t_x -= settings_.reach_distance;
    walking_ = decision_.update(errors_);
    unbounded_ = coupling::couplingLaw(errors_, unbounded_law_);
    if (walking_) {
      requested_ = coupling::couplingLaw(errors_, settings_.law);
    }
  } else {
    decision_.update({0.0, 0.0});
  }
  const double dt = std::max(t - last_t_, 0.0);
  searching_ =
      !desired && settings_.search_yaw_rate != 0.0 && search_turn_ < settings_.search_angle;
  if (searching_) {
    requested_.yaw_rate = settings_.search_yaw_rate;
    search_turn_ += std::abs(commanded_.z()) * dt;
  }
  const Eigen::Vector3d limits(settings_.max_acceleration * dt, settings_.max_acceleration * dt,
                               settings_.max_yaw_acceleration * dt);
  const Eigen::Vector3d wanted(requested_.vx, requested_.vy, requested_.yaw_rate);
  commanded_ += (wanted - commanded_).cwiseMax(-limits).cwiseMin(limits);
  walk.setVelocity(commanded_);
  const bool standing =
      walk.generator().phase() == walking::WalkingPatternGenerator::Phase::kStanding;
  servo.enableHand(standing && !walking_);
  if ((walking_ || searching_) && t > last_t_) {
    walking_time_ += t - last_t_;
  }
  last_t_ = t;
}

}  // namespace servowalk::control
