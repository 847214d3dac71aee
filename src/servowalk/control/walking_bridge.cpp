#include "servowalk/control/walking_bridge.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "servowalk/model/yaw.hpp"

namespace servowalk::control {

using model::rotZ;
using model::yawOf;

WalkingBridge::WalkingBridge(const WalkingSettings& settings, double control_period)
    : settings_(settings), dt_(control_period) {}

void WalkingBridge::start(wbc::WholeBodyController& controller, double t) {
  start_time_ = t;
  if (reanchoring_) {
    controller.setBaseCorrection(base_correction_);
  }
  base_correction_ = controller.settings().base_correction;
  reanchoring_ = false;
  reanchorings_ = 0;
  mpc_failures_ = 0;
  dcm_divergence_ = 0.0;
  std::array<walking::Footstep, 2> feet;
  for (int side = 0; side < 2; ++side) {
    X_world_foot0_[side] = controller.foot(static_cast<wbc::Foot>(side)).reference();
    const double yaw = yawOf(X_world_foot0_[side].R);
    R_yaw0_foot_[side] = rotZ(-yaw) * X_world_foot0_[side].R;
    feet[side] = {X_world_foot0_[side].p.head<2>(), yaw,
                  side == 0 ? walking::Side::kLeft : walking::Side::kRight};
  }
  // The generator works on continuous yaws: the right foot's is taken within π of the left's
  // (two feet facing about −x would otherwise average to +x).
  feet[1].yaw = feet[0].yaw + model::wrapAngle(feet[1].yaw - feet[0].yaw);
  const double heading0 = 0.5 * (feet[0].yaw + feet[1].yaw);
  const model::SE3& X_world_torso = controller.torso().reference();
  R_yaw0_torso_ = rotZ(-heading0) * X_world_torso.R;
  p_world_torso0_ = X_world_torso.p;
  const model::SE3& X_world_pelvis = controller.pelvis().reference();
  R_yaw0_pelvis_ = rotZ(-heading0) * X_world_pelvis.R;
  p_world_pelvis0_ = X_world_pelvis.p;

  const double floor_z = 0.5 * (X_world_foot0_[0].p.z() + X_world_foot0_[1].p.z());
  floor_z_ = floor_z;
  const Eigen::Vector3d p_world_com = controller.com().referencePosition();
  walking::WalkingMpcSettings& mpc = pattern_.mpc;
  mpc.horizon = settings_.horizon;
  mpc.period = settings_.mpc_period;
  mpc.step_samples = static_cast<int>(std::lround(settings_.step_time / settings_.mpc_period));
  mpc.com_height = settings_.com_height.value_or(p_world_com.z() - floor_z);
  mpc.gravity = controller.model().gravity.norm();
  mpc.velocity_weight = settings_.velocity_weight;
  mpc.velocity_window = settings_.velocity_window;
  mpc.zmp_weight = settings_.zmp_weight;
  mpc.jerk_weight = settings_.jerk_weight;
  mpc.lateral_step_weight = settings_.lateral_step_weight;
  mpc.zmp_margin_x = settings_.zmp_margin_x;
  mpc.zmp_margin_y = settings_.zmp_margin_y;
  mpc.freeze_time = settings_.freeze_time;
  const wbc::ContactSurface& left = controller.qp().contactSurface(0);
  const wbc::ContactSurface& right = controller.qp().contactSurface(1);
  mpc.foot_length = std::min(left.length(), right.length());
  mpc.foot_width = std::min(left.width(), right.width());
  if (settings_.reachable) {
    mpc.reachable = *settings_.reachable;
  }
  const Eigen::Vector2d lateral =
      Eigen::Rotation2Dd(-heading0) * (feet[0].position - feet[1].position);
  const double distance = settings_.feet_distance.value_or(std::abs(lateral.y()));
  mpc.feet_distance = distance;
  const double shift = distance - mpc.reachable[0].y();
  for (Eigen::Vector2d& vertex : mpc.reachable) {
    vertex.y() += shift;
  }
  pattern_.step_height = settings_.step_height;
  pattern_.landing_height = settings_.landing_height;
  pattern_.landing_speed = settings_.landing_speed;
  pattern_.stop_steps = settings_.stop_steps;
  pattern_.max_relative_yaw = settings_.max_relative_yaw;
  pattern_.ending_time = settings_.ending_time;
  Eigen::Vector3d p_plan = p_world_com;
  p_plan.z() = floor_z + mpc.com_height;
  generator_.emplace(pattern_, feet[0], feet[1], p_plan);
  omega_ = std::sqrt(mpc.gravity / mpc.com_height);
  in_contact_ = {true, true};
  releasing_ = {false, false};
  touching_ = {true, true};
  landing_ = {false, false};
  release_waiting_ = {false, false};
  velocity_.setZero();
}

bool WalkingBridge::plannedContact(int side) const {
  return generator_->references().feet[side].in_contact;
}

bool WalkingBridge::apply(wbc::WholeBodyController& controller, double t,
                          const model::Data& measured, const model::Data& solved) {
  walking::WalkingPatternGenerator& generator = *generator_;
  reanchor(controller, measured, solved);
  bool ok = true;
  if (t > start_time_) {
    switch (settings_.com_feedback) {
      case ComFeedback::kModel:
        // The state this tick solves at (before a re-anchoring's base correction);
        // controller.data() is a tick older, and feeding its CoM back would pull the plan back
        // by a tick's motion at every sample.
        generator.setMeasuredCom(solved.p_world_com.head<2>(), solved.v_world_com.head<2>());
        break;
      case ComFeedback::kMeasured:
        generator.setMeasuredCom(measured.p_world_com.head<2>(), measured.v_world_com.head<2>());
        break;
      case ComFeedback::kNone:
        break;
    }
    generator.setVelocity(velocity_);
    if (generator.tick(dt_) != qp::Status::kOptimal) {
      ++mpc_failures_;
      ok = false;
    }
  }
  const walking::WalkingReferences& r = generator.references();
  controller.com().setReference(r.com_position, r.com_velocity, r.com_acceleration);
  for (int side = 0; side < 2; ++side) {
    applyFoot(controller, side);
  }
  switchContacts(controller, t);
  const bool turning = generator.phase() != walking::WalkingPatternGenerator::Phase::kStanding &&
                       generator.phase() != walking::WalkingPatternGenerator::Phase::kEnding;
  model::Vector6d v_torso = model::Vector6d::Zero();
  v_torso[5] = turning ? velocity_.z() : 0.0;
  controller.torso().setReference({rotZ(r.heading) * R_yaw0_torso_, p_world_torso0_}, v_torso,
                                  model::Vector6d::Zero());
  controller.pelvis().setReference({rotZ(r.heading) * R_yaw0_pelvis_, p_world_pelvis0_}, v_torso,
                                   model::Vector6d::Zero());
  return ok;
}

Eigen::Vector2d WalkingBridge::dcm(const model::Data& data) const {
  return data.p_world_com.head<2>() + data.v_world_com.head<2>() / omega_;
}

void WalkingBridge::reanchor(wbc::WholeBodyController& controller, const model::Data& measured,
                             const model::Data& solved) {
  dcm_divergence_ = (dcm(measured) - dcm(solved)).norm();
  const double threshold = settings_.reanchor_dcm_error;
  if (threshold <= 0.0) {
    return;
  }
  const bool was = reanchoring_;
  reanchoring_ = dcm_divergence_ > (reanchoring_ ? 0.5 * threshold : threshold);
  if (reanchoring_ != was) {
    reanchorings_ += reanchoring_ ? 1 : 0;
    controller.setBaseCorrection(reanchoring_ ? settings_.reanchor_share : base_correction_);
  }
}

void WalkingBridge::applyFoot(wbc::WholeBodyController& controller, int side) {
  const walking::FootReference& foot = generator_->references().feet[side];
  const wbc::Foot which = static_cast<wbc::Foot>(side);
  // The generator's soles stand at z = 0; the model's soles at the initial stance's height.
  const model::SE3 X{rotZ(foot.yaw) * R_yaw0_foot_[side],
                     foot.position + Eigen::Vector3d(0.0, 0.0, X_world_foot0_[side].p.z())};
  model::Vector6d velocity, acceleration;
  velocity << foot.velocity, 0.0, 0.0, foot.yaw_rate;
  acceleration << foot.acceleration, 0.0, 0.0, foot.yaw_acceleration;
  controller.foot(which).setReference(X, velocity, acceleration);
}

void WalkingBridge::switchContacts(wbc::WholeBodyController& controller, double t) {
  const walking::WalkingReferences& r = generator_->references();
  for (int side = 0; side < 2; ++side) {
    if (r.feet[side].in_contact && !in_contact_[side]) {
      landing_[side] = true;
      landing_since_[side] = t;
    }
    if (r.feet[side].releasing && !releasing_[side]) {
      release_waiting_[side] = true;
    }
    releasing_[side] = r.feet[side].releasing;
    in_contact_[side] = r.feet[side].in_contact;
  }
  constexpr double kTimeTolerance = 1e-9;  // s, far below any control period
  for (int side = 0; side < 2; ++side) {
    const bool waited = t - landing_since_[side] >= settings_.max_touchdown_delay - kTimeTolerance;
    if (landing_[side] && (touching_[side] || waited)) {
      controller.addContact(static_cast<wbc::Foot>(side), t);
      landing_[side] = false;
    }
  }
  for (int side = 0; side < 2; ++side) {
    if (release_waiting_[side] && !landing_[1 - side]) {
      controller.removeContact(static_cast<wbc::Foot>(side), t);
      release_waiting_[side] = false;
    }
  }
}

}  // namespace servowalk::control
