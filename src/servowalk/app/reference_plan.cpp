#include "servowalk/app/reference_plan.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "servowalk/model/frames.hpp"

namespace servowalk::app {

namespace {

// Foot-lift phases: the time (s, FootLift::start included) at which each begins.
struct LiftTimes {
  double remove;      // contact ramps out
  double up;          // foot starts rising
  double down;        // foot starts lowering
  double add;         // contact ramps in
  double shift_back;  // CoM starts moving back
  double end;
};

LiftTimes liftTimes(const FootLift& lift, double ramp_time) {
  LiftTimes out{};
  out.remove = lift.start + lift.shift_time;
  out.up = out.remove + ramp_time;
  out.down = out.up + lift.lift_time + lift.hold_time;
  out.add = out.down + lift.lift_time;
  out.shift_back = out.add + ramp_time;
  out.end = out.shift_back + lift.shift_time;
  return out;
}

// The sway's fade envelope: minimum-jerk up over `fade`, flat, minimum-jerk down at the end.
Blend envelope(const ComSway& sway, double t) {
  const double local = t - sway.start;
  if (sway.fade <= 0.0) {
    return {local >= 0.0 && local <= sway.duration ? 1.0 : 0.0, 0.0, 0.0};
  }
  if (local < sway.duration - sway.fade) {
    return minimumJerk(local, sway.fade);
  }
  const Blend down = minimumJerk(sway.duration - local, sway.fade);
  return {down.s, -down.ds, down.dds};
}

}  // namespace

Blend minimumJerk(double t, double T) {
  if (t <= 0.0) {
    return {};
  }
  if (t >= T) {
    return {1.0, 0.0, 0.0};
  }
  const double x = t / T;
  return {x * x * x * (10.0 - 15.0 * x + 6.0 * x * x), x * x * (30.0 - 60.0 * x + 30.0 * x * x) / T,
          x * (60.0 - 180.0 * x + 120.0 * x * x) / (T * T)};
}

ReferencePlan::ReferencePlan(const Tasks& tasks, const model::RobotModule& module)
    : tasks_(tasks), module_(module) {}

void ReferencePlan::start(wbc::WholeBodyController& controller, double hand_weight) {
  ramp_time_ = controller.settings().contact_ramp_time;
  p_world_com0_ = controller.com().referencePosition();
  p_world_com_ref_ = p_world_com0_;
  end_ = 0.0;
  if (tasks_.com_sway) {
    end_ = std::max(end_, tasks_.com_sway->start + tasks_.com_sway->duration);
  }
  if (const auto& reach = tasks_.reach) {
    wbc::FramePoseTask& hand =
        reach->hand == wbc::Foot::kLeft ? controller.leftHand() : controller.rightHand();
    X_world_hand0_ = hand.reference();
    controller.gains(hand).weights.setConstant(hand_weight);
    double t = reach->start;
    checkpoints_.clear();
    for (const ReachTarget& target : reach->targets) {
      t += target.duration;
      checkpoints_.push_back(
          {t, {target.R_world_target.value_or(X_world_hand0_.R), target.p_world_target}});
    }
    end_ = std::max(end_, t);
  }
  if (const auto& lift = tasks_.foot_lift) {
    const wbc::Foot support = lift->foot == wbc::Foot::kLeft ? wbc::Foot::kRight : wbc::Foot::kLeft;
    X_world_foot0_ = controller.foot(lift->foot).reference();
    const model::SE3 X_world_support = controller.foot(support).reference();
    const Eigen::Vector3d lateral = X_world_support.R.col(1);
    const double side = support == wbc::Foot::kLeft ? -1.0 : 1.0;  // toward the lifted foot
    Eigen::Vector3d target = X_world_support.p + side * lift->support_offset * lateral;
    shift_ = target - p_world_com0_;
    shift_.z() = 0.0;
    end_ = std::max(end_, liftTimes(*lift, ramp_time_).end);
  }
}

void ReferencePlan::apply(wbc::WholeBodyController& controller, double t) {
  applyCom(controller, t);
  applyReach(controller, t);
  applyFootLift(controller, t);
}

bool ReferencePlan::swaying(double t) const {
  return tasks_.com_sway && t >= tasks_.com_sway->start &&
         t <= tasks_.com_sway->start + tasks_.com_sway->duration;
}

void ReferencePlan::supportShift(double t, Eigen::Vector3d& p, Eigen::Vector3d& v,
                                 Eigen::Vector3d& a) const {
  p.setZero();
  v.setZero();
  a.setZero();
  if (!tasks_.foot_lift) {
    return;
  }
  const FootLift& lift = *tasks_.foot_lift;
  const LiftTimes times = liftTimes(lift, ramp_time_);
  const Blend there = minimumJerk(t - lift.start, lift.shift_time);
  const Blend back = minimumJerk(t - times.shift_back, lift.shift_time);
  p = (there.s - back.s) * shift_;
  v = (there.ds - back.ds) * shift_;
  a = (there.dds - back.dds) * shift_;
}

void ReferencePlan::applyCom(wbc::WholeBodyController& controller, double t) {
  Eigen::Vector3d p, v, a;
  supportShift(t, p, v, a);
  if (swaying(t)) {
    // c = e(t) A sin(ω τ): product rule for the first two derivatives.
    const ComSway& sway = *tasks_.com_sway;
    const double w = 2.0 * std::numbers::pi * sway.frequency;
    const double tau = t - sway.start;
    const double A = sway.amplitude;
    const Blend e = envelope(sway, t);
    const double sn = std::sin(w * tau);
    const double cs = std::cos(w * tau);
    p[sway.axis] += e.s * A * sn;
    v[sway.axis] += e.ds * A * sn + e.s * A * w * cs;
    a[sway.axis] += e.dds * A * sn + 2.0 * e.ds * A * w * cs - e.s * A * w * w * sn;
  }
  p_world_com_ref_ = p_world_com0_ + p;
  controller.com().setReference(p_world_com_ref_, v, a);
}

void ReferencePlan::applyReach(wbc::WholeBodyController& controller, double t) {
  if (!tasks_.reach) {
    return;
  }
  const Reach& reach = *tasks_.reach;
  wbc::FramePoseTask& hand =
      reach.hand == wbc::Foot::kLeft ? controller.leftHand() : controller.rightHand();
  model::SE3 from = X_world_hand0_;
  double window_start = reach.start;
  for (const ReachCheckpoint& checkpoint : checkpoints_) {
    if (t < window_start) {
      break;
    }
    if (t < checkpoint.time || &checkpoint == &checkpoints_.back()) {
      // Straight line in position, constant axis in orientation: R = R0 Exp(s θu), so that
      // ω_world = ṡ R0 θu (u is fixed by its own rotation).
      const Blend b = minimumJerk(t - window_start, reach.move_time);
      const model::SE3& to = checkpoint.X_world_target;
      const Eigen::AngleAxisd delta(from.R.transpose() * to.R);
      const Eigen::Vector3d theta_u_world = from.R * (delta.angle() * delta.axis());
      const model::SE3 X{from.R * Eigen::AngleAxisd(b.s * delta.angle(), delta.axis()),
                         from.p + b.s * (to.p - from.p)};
      model::Vector6d velocity, acceleration;
      velocity << b.ds * (to.p - from.p), b.ds * theta_u_world;
      acceleration << b.dds * (to.p - from.p), b.dds * theta_u_world;
      hand.setReference(X, velocity, acceleration);
      return;
    }
    from = checkpoint.X_world_target;
    window_start = checkpoint.time;
  }
}

void ReferencePlan::applyFootLift(wbc::WholeBodyController& controller, double t) {
  if (!tasks_.foot_lift) {
    return;
  }
  const FootLift& lift = *tasks_.foot_lift;
  const LiftTimes times = liftTimes(lift, ramp_time_);
  if (!contact_removed_ && t >= times.remove) {
    controller.removeContact(lift.foot, t);
    contact_removed_ = true;
  }
  if (!contact_added_ && t >= times.add) {
    controller.addContact(lift.foot, t);
    contact_added_ = true;
  }
  const Blend up = minimumJerk(t - times.up, lift.lift_time);
  const Blend down = minimumJerk(t - times.down, lift.lift_time);
  model::SE3 X = X_world_foot0_;
  X.p.z() += lift.height * (up.s - down.s);
  model::Vector6d velocity = model::Vector6d::Zero();
  model::Vector6d acceleration = model::Vector6d::Zero();
  velocity.z() = lift.height * (up.ds - down.ds);
  acceleration.z() = lift.height * (up.dds - down.dds);
  controller.foot(lift.foot).setReference(X, velocity, acceleration);
}

}  // namespace servowalk::app
