#include "servowalk/app/walk_plan.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace servowalk::app {

namespace {

double yawOf(const Eigen::Matrix3d& R) {
  return std::atan2(R(1, 0), R(0, 0));
}

Eigen::Matrix3d rotZ(double yaw) {
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

}  // namespace

WalkPlan::WalkPlan(const Walk& walk, double control_period) : walk_(walk), dt_(control_period) {}

void WalkPlan::start(wbc::WholeBodyController& controller) {
  base_correction_ = controller.settings().base_correction;
  std::array<walking::Footstep, 2> feet;
  for (int side = 0; side < 2; ++side) {
    X_world_foot0_[side] = controller.foot(static_cast<wbc::Foot>(side)).reference();
    const double yaw = yawOf(X_world_foot0_[side].R);
    R_yaw0_foot_[side] = rotZ(-yaw) * X_world_foot0_[side].R;
    feet[side] = {X_world_foot0_[side].p.head<2>(), yaw,
                  side == 0 ? walking::Side::kLeft : walking::Side::kRight};
  }
  heading0_ = 0.5 * (feet[0].yaw + feet[1].yaw);
  const model::SE3& X_world_torso = controller.torso().reference();
  R_yaw0_torso_ = rotZ(-heading0_) * X_world_torso.R;
  p_world_torso0_ = X_world_torso.p;

  const double floor_z = 0.5 * (X_world_foot0_[0].p.z() + X_world_foot0_[1].p.z());
  const Eigen::Vector3d p_world_com = controller.com().referencePosition();
  walking::WalkingMpcSettings& mpc = settings_.mpc;
  mpc.horizon = walk_.horizon;
  mpc.period = walk_.mpc_period;
  mpc.step_samples = static_cast<int>(std::lround(walk_.step_time / walk_.mpc_period));
  mpc.com_height = walk_.com_height.value_or(p_world_com.z() - floor_z);
  mpc.gravity = controller.model().gravity.norm();
  mpc.velocity_weight = walk_.velocity_weight;
  mpc.velocity_window = walk_.velocity_window;
  mpc.zmp_weight = walk_.zmp_weight;
  mpc.jerk_weight = walk_.jerk_weight;
  mpc.lateral_step_weight = walk_.lateral_step_weight;
  mpc.zmp_margin_x = walk_.zmp_margin_x;
  mpc.zmp_margin_y = walk_.zmp_margin_y;
  mpc.freeze_time = walk_.freeze_time;
  // The MPC's sole is the controller's contact surface (the robot module's feet), the smaller
  // of the two where they differ.
  const wbc::ContactSurface& left = controller.qp().contactSurface(0);
  const wbc::ContactSurface& right = controller.qp().contactSurface(1);
  mpc.foot_length = std::min(left.length(), right.length());
  mpc.foot_width = std::min(left.width(), right.width());
  if (walk_.reachable) {
    mpc.reachable = *walk_.reachable;
  }
  const Eigen::Vector2d lateral =
      Eigen::Rotation2Dd(-heading0_) * (feet[0].position - feet[1].position);
  const double distance = walk_.feet_distance.value_or(std::abs(lateral.y()));
  mpc.feet_distance = distance;
  const double shift = distance - mpc.reachable[0].y();
  for (Eigen::Vector2d& vertex : mpc.reachable) {
    vertex.y() += shift;
  }
  settings_.step_height = walk_.step_height;
  settings_.stop_steps = walk_.stop_steps;
  settings_.max_relative_yaw = walk_.max_relative_yaw;
  settings_.ending_time = walk_.ending_time;
  Eigen::Vector3d p_plan = p_world_com;
  p_plan.z() = floor_z + mpc.com_height;
  generator_.emplace(settings_, feet[0], feet[1], p_plan);
  omega_ = std::sqrt(mpc.gravity / mpc.com_height);
  in_contact_ = {true, true};
  releasing_ = {false, false};
}

int WalkPlan::segmentAt(double t) const {
  double begin = walk_.start;
  for (int i = 0; i < static_cast<int>(walk_.segments.size()); ++i) {
    const double end = begin + walk_.segments[i].duration;
    if (t >= begin && t < end) {
      return i;
    }
    begin = end;
  }
  return -1;
}

double WalkPlan::segmentStart(int i) const {
  double begin = walk_.start;
  for (int k = 0; k < i; ++k) {
    begin += walk_.segments[k].duration;
  }
  return begin;
}

Eigen::Vector3d WalkPlan::velocityAt(double t) const {
  if (commanded_) {
    return *commanded_;
  }
  const int i = segmentAt(t);
  return i < 0 ? Eigen::Vector3d::Zero() : walk_.segments[i].velocity;
}

Eigen::Vector3d WalkPlan::pushAt(double t) const {
  if (walk_.push && t >= walk_.push->start && t < walk_.push->start + walk_.push->duration) {
    return walk_.push->force_world;
  }
  return Eigen::Vector3d::Zero();
}

bool WalkPlan::plannedContact(int side) const {
  return generator_->references().feet[side].in_contact;
}

bool WalkPlan::apply(wbc::WholeBodyController& controller, double t, const model::Data& measured,
                     const model::Data& solved) {
  walking::WalkingPatternGenerator& generator = *generator_;
  reanchor(controller, measured, solved);
  bool ok = true;
  if (t > 0.0) {
    switch (walk_.com_feedback) {
      case ComFeedback::kModel:
        // The state this tick solves at; controller.data() is a tick older, and feeding its
        // CoM back would pull the plan back by a tick's motion at every sample.
        generator.setMeasuredCom(solved.p_world_com.head<2>(), solved.v_world_com.head<2>());
        break;
      case ComFeedback::kMeasured:
        generator.setMeasuredCom(measured.p_world_com.head<2>(), measured.v_world_com.head<2>());
        break;
      case ComFeedback::kNone:
        break;
    }
    generator.setVelocity(velocityAt(t));
    if (generator.tick(dt_) != qp::Status::kOptimal) {
      ++mpc_failures_;
      ok = false;
    }
  }
  const walking::WalkingReferences& r = generator.references();
  controller.com().setReference(r.com_position, r.com_velocity, r.com_acceleration);
  for (int side = 0; side < 2; ++side) {
    applyFoot(controller, side, t);
  }
  const bool turning = generator.phase() != walking::WalkingPatternGenerator::Phase::kStanding &&
                       generator.phase() != walking::WalkingPatternGenerator::Phase::kEnding;
  model::Vector6d v_torso = model::Vector6d::Zero();
  v_torso[5] = turning ? velocityAt(t).z() : 0.0;
  controller.torso().setReference({rotZ(r.heading) * R_yaw0_torso_, p_world_torso0_}, v_torso,
                                  model::Vector6d::Zero());
  return ok;
}

Eigen::Vector2d WalkPlan::dcm(const model::Data& data) const {
  return data.p_world_com.head<2>() + data.v_world_com.head<2>() / omega_;
}

void WalkPlan::reanchor(wbc::WholeBodyController& controller, const model::Data& measured,
                        const model::Data& solved) {
  dcm_divergence_ = (dcm(measured) - dcm(solved)).norm();
  const double threshold = walk_.reanchor_dcm_error;
  if (threshold <= 0.0) {
    return;
  }
  const bool was = reanchoring_;
  reanchoring_ = dcm_divergence_ > (reanchoring_ ? 0.5 * threshold : threshold);
  if (reanchoring_ != was) {
    reanchorings_ += reanchoring_ ? 1 : 0;
    controller.setBaseCorrection(reanchoring_ ? walk_.reanchor_share : base_correction_);
  }
}

void WalkPlan::applyFoot(wbc::WholeBodyController& controller, int side, double t) {
  const walking::FootReference& foot = generator_->references().feet[side];
  const wbc::Foot which = static_cast<wbc::Foot>(side);
  // The generator's soles stand at z = 0; the model's soles at the initial stance's height.
  const model::SE3 X{rotZ(foot.yaw) * R_yaw0_foot_[side],
                     foot.position + Eigen::Vector3d(0.0, 0.0, X_world_foot0_[side].p.z())};
  model::Vector6d velocity, acceleration;
  velocity << foot.velocity, 0.0, 0.0, foot.yaw_rate;
  acceleration << foot.acceleration, 0.0, 0.0, foot.yaw_acceleration;
  controller.foot(which).setReference(X, velocity, acceleration);
  if (foot.releasing && !releasing_[side]) {
    controller.removeContact(which, t);
  }
  if (foot.in_contact && !in_contact_[side]) {
    controller.addContact(which, t);
  }
  releasing_[side] = foot.releasing;
  in_contact_[side] = foot.in_contact;
}

}  // namespace servowalk::app
