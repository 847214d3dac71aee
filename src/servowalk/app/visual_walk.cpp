#include "servowalk/app/visual_walk.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <iterator>
#include <limits>

namespace servowalk::app {

namespace {

const char* const kColumns[] = {"coupling_t_x",          "coupling_theta_gaze",
                                "coupling_vx_unbounded", "coupling_yaw_rate_unbounded",
                                "coupling_vx",           "coupling_yaw_rate",
                                "walk_vx_ref",           "walk_yaw_rate_ref",
                                "coupling_walking",      "coupling_hand_on"};
constexpr int kColumnCount = static_cast<int>(std::size(kColumns));

}  // namespace

std::vector<std::string> VisualWalk::logColumns() {
  return {std::begin(kColumns), std::end(kColumns)};
}

VisualWalk::VisualWalk(const VisualCoupling& coupling)
    : coupling_(coupling),
      unbounded_law_(coupling.law),
      decision_(coupling.law),
      row_(Eigen::VectorXd::Constant(kColumnCount, std::numeric_limits<double>::quiet_NaN())) {
  unbounded_law_.t_x_limit = unbounded_law_.theta_limit = std::numeric_limits<double>::infinity();
}

void VisualWalk::update(double t, const Eigen::Vector3d& p_world_com_measured, VisualServo& servo,
                        WalkPlan& walk) {
  const Eigen::Vector2d com = p_world_com_measured.head<2>();
  if (has_previous_com_) {
    result_.path_length_m += (com - previous_com_).norm();
  }
  previous_com_ = com;
  has_previous_com_ = true;

  const std::optional<model::SE3> desired = servo.desiredHandPose(t);
  coupling::VisualErrors errors;
  coupling::WalkingReference unbounded;
  coupling::WalkingReference reference;
  bool walking = false;
  if (desired && !servo.targetLost(t)) {
    const walking::WalkingReferences& plan = walk.generator().references();
    const model::SE3 X_world_walk{
        Eigen::AngleAxisd(plan.heading, Eigen::Vector3d::UnitZ()).toRotationMatrix(),
        Eigen::Vector3d(plan.com_position.x(), plan.com_position.y(), 0.0)};
    // t_x from the walking frame's origin rather than from the hand: the hand's own reach
    // must not feed back into the walk (it would walk away once the hand moves).
    errors = coupling::visualErrors(X_world_walk, X_world_walk.p, desired->p, servo.cameraPose());
    errors.t_x -= coupling_.reach_distance;
    walking = decision_.update(errors);
    unbounded = coupling::couplingLaw(errors, unbounded_law_);
    if (walking) {
      reference = coupling::couplingLaw(errors, coupling_.law);
    }
  } else {
    decision_.update({0.0, 0.0});
  }
  const double dt = std::max(t - last_t_, 0.0);
  // Never seen yet: turn in place to look for it, up to search_angle.
  const bool searching = !desired && coupling_.search_yaw_rate != 0.0 &&
                         result_.search_turn_rad < coupling_.search_angle;
  if (searching) {
    reference.yaw_rate = coupling_.search_yaw_rate;
    result_.search_turn_rad += std::abs(commanded_.z()) * dt;
  }
  const Eigen::Vector3d limits(coupling_.max_acceleration * dt, coupling_.max_acceleration * dt,
                               coupling_.max_yaw_acceleration * dt);
  const Eigen::Vector3d target(reference.vx, reference.vy, reference.yaw_rate);
  commanded_ += (target - commanded_).cwiseMax(-limits).cwiseMin(limits);
  walk.command(commanded_);
  const bool standing =
      walk.generator().phase() == walking::WalkingPatternGenerator::Phase::kStanding;
  servo.enableHand(standing && !walking);
  if ((walking || searching) && t > last_t_) {
    result_.walking_time_s += t - last_t_;
  }
  last_t_ = t;
  row_ << errors.t_x, errors.theta_gaze, unbounded.vx, unbounded.yaw_rate, reference.vx,
      reference.yaw_rate, commanded_.x(), commanded_.z(), walking ? 1.0 : 0.0,
      servo.handEnabled() ? 1.0 : 0.0;
}

}  // namespace servowalk::app
