#include "servowalk/walking/pattern_generator.hpp"

#include <cmath>

#include "servowalk/walking/step_yaw_planner.hpp"

namespace servowalk::walking {

namespace {

int index(Side side) {
  return side == Side::kLeft ? 0 : 1;
}

// (c, ċ, c̈) after time t at constant jerk j.
Eigen::Vector3d atConstantJerk(const Eigen::Vector3d& c, double j, double t) {
  return {c[0] + c[1] * t + c[2] * t * t / 2 + j * t * t * t / 6, c[1] + c[2] * t + j * t * t / 2,
          c[2] + j * t};
}

}  // namespace

WalkingPatternGenerator::WalkingPatternGenerator(const PatternSettings& settings,
                                                 const Footstep& left, const Footstep& right,
                                                 const Eigen::Vector3d& p_world_com)
    : settings_(settings),
      mpc_(settings.mpc),
      feet_{left, right},
      support_(left),
      next_(right),
      com_x_(p_world_com.x(), 0.0, 0.0),
      com_y_(p_world_com.y(), 0.0, 0.0),
      com_height_(p_world_com.z()),
      heading_(0.5 * (left.yaw + right.yaw)) {
  swing_height_ = SwingHeight(settings.step_height, swingDuration(), settings.landing_height,
                              settings.landing_speed);
  updateCom();
  updateFeet();
}

void WalkingPatternGenerator::setMeasuredCom(const Eigen::Vector2d& p, const Eigen::Vector2d& v) {
  measured_p_ = p;
  measured_v_ = v;
  pending_measurement_ = true;
}

bool WalkingPatternGenerator::velocityIsZero() const {
  return velocity_.cwiseAbs().maxCoeff() < settings_.zero_velocity;
}

double WalkingPatternGenerator::stepTime() const {
  return samples_in_step_ * settings_.mpc.period + tau_;
}

double WalkingPatternGenerator::swingDuration() const {
  return (settings_.mpc.step_samples - 1) * settings_.mpc.period;
}

bool WalkingPatternGenerator::willStepAgain() const {
  return phase_ == Phase::kStarting ||
         !(velocityIsZero() && zero_steps_ + 1 >= settings_.stop_steps);
}

qp::Status WalkingPatternGenerator::tick(double dt) {
  qp::Status status = qp::Status::kOptimal;
  if (phase_ == Phase::kStanding) {
    if (!velocityIsZero()) {
      startWalking();
      status = solveMpc();
    }
  } else {
    tau_ += dt;
    if (phase_ == Phase::kEnding) {
      ending_elapsed_ += dt;
      if (ending_elapsed_ >= settings_.ending_time) {
        phase_ = Phase::kStanding;
        com_x_ = {ending_[0].position(settings_.ending_time), 0.0, 0.0};
        com_y_ = {ending_[1].position(settings_.ending_time), 0.0, 0.0};
        jerk_x_ = jerk_y_ = 0.0;
        tau_ = 0.0;
      }
    } else if (tau_ >= settings_.mpc.period - 1e-9) {
      status = sample();
    }
  }
  updateCom();
  updateFeet();
  return status;
}

qp::Status WalkingPatternGenerator::sample() {
  const double T = settings_.mpc.period;
  com_x_ = atConstantJerk(com_x_, jerk_x_, T);
  com_y_ = atConstantJerk(com_y_, jerk_y_, T);
  tau_ = 0.0;
  if (pending_measurement_) {
    com_x_.head<2>() << measured_p_.x(), measured_v_.x();
    com_y_.head<2>() << measured_p_.y(), measured_v_.y();
    pending_measurement_ = false;
  }
  heading_ += velocity_.z() * T;
  if (++samples_in_step_ == settings_.mpc.step_samples) {
    endStep();
  }
  return phase_ == Phase::kEnding ? qp::Status::kOptimal : solveMpc();
}

void WalkingPatternGenerator::startWalking() {
  const Side first_support = velocity_.y() >= 0.0 ? Side::kRight : Side::kLeft;
  next_ = feet_[index(first_support)];
  const Footstep& other_foot = feet_[index(other(first_support))];
  support_.position = 0.5 * (next_.position + other_foot.position);
  support_.yaw = 0.5 * (next_.yaw + other_foot.yaw);
  support_.side = other(first_support);
  heading_ = support_.yaw;
  phase_ = Phase::kStarting;
  samples_in_step_ = 0;
  tau_ = 0.0;
  zero_steps_ = 0;
}

void WalkingPatternGenerator::endStep() {
  samples_in_step_ = 0;
  if (phase_ == Phase::kWalking) {
    feet_[index(next_.side)] = next_;
    ++steps_;
    zero_steps_ = velocityIsZero() ? zero_steps_ + 1 : 0;
  }
  support_ = next_;
  phase_ = Phase::kWalking;
  if (zero_steps_ >= settings_.stop_steps) {
    startEnding();
  }
}

void WalkingPatternGenerator::startEnding() {
  phase_ = Phase::kEnding;
  ending_elapsed_ = 0.0;
  const Eigen::Vector2d centre = 0.5 * (feet_[0].position + feet_[1].position);
  const double T = settings_.ending_time;
  ending_[0] = Quintic(com_x_[0], com_x_[1], com_x_[2], centre.x(), 0.0, 0.0, T);
  ending_[1] = Quintic(com_y_[0], com_y_[1], com_y_[2], centre.y(), 0.0, 0.0, T);
}

qp::Status WalkingPatternGenerator::solveMpc() {
  const WalkingMpcSettings& s = settings_.mpc;
  WalkingMpcInput input;
  input.com_x = com_x_;
  input.com_y = com_y_;
  input.support = support_;
  input.samples_in_step = samples_in_step_;
  input.heading = heading_;
  input.velocity = velocity_;
  const double to_step_end = (s.step_samples - samples_in_step_) * s.period;
  input.step_yaws = planStepYaws(heading_, velocity_.z(), support_.yaw, to_step_end,
                                 s.step_samples * s.period, settings_.max_relative_yaw);
  const bool frozen = phase_ == Phase::kStarting ||
                      swingDuration() - samples_in_step_ * s.period <= s.freeze_time + 1e-9;
  if (frozen) {
    input.frozen_next = &next_;
    input.step_yaws[0] = next_.yaw;
  }
  if (phase_ == Phase::kStarting) {
    const Footstep& other_foot = feet_[index(support_.side)];
    const double half_gap =
        0.5 *
        std::abs((Eigen::Rotation2Dd(-support_.yaw) * (next_.position - other_foot.position)).y());
    input.double_support = true;
    input.support_half_size << s.foot_length / 2 - s.zmp_margin_x,
        half_gap + s.foot_width / 2 - s.zmp_margin_y;
  }
  const qp::Status status = mpc_.solve(input);
  if (status != qp::Status::kOptimal) {
    return status;
  }
  jerk_x_ = mpc_.jerkX()[0];
  jerk_y_ = mpc_.jerkY()[0];
  next_ = mpc_.footstep(0);
  if (phase_ == Phase::kWalking) {
    planSwing();
  }
  return status;
}

void WalkingPatternGenerator::planSwing() {
  const double now = samples_in_step_ * settings_.mpc.period;
  const double remaining = swingDuration() - now;
  if (remaining <= 1e-9) {
    return;
  }
  // The swing's state now, from the quintics being replaced: the references of the last tick
  // are one tick old, and starting from them would step the foot back by its motion over a tick
  // at every sample.
  FootReference current;
  if (samples_in_step_ == 0) {
    const Footstep& start = feet_[index(next_.side)];
    current.position << start.position, 0.0;
    current.yaw = start.yaw;
  } else {
    const double t = now - swing_plan_time_;
    current.position << swing_[0].position(t), swing_[1].position(t), 0.0;
    current.velocity << swing_[0].velocity(t), swing_[1].velocity(t), 0.0;
    current.acceleration << swing_[0].acceleration(t), swing_[1].acceleration(t), 0.0;
    current.yaw = swing_[2].position(t);
    current.yaw_rate = swing_[2].velocity(t);
    current.yaw_acceleration = swing_[2].acceleration(t);
  }
  swing_[0] = Quintic(current.position.x(), current.velocity.x(), current.acceleration.x(),
                      next_.position.x(), 0.0, 0.0, remaining);
  swing_[1] = Quintic(current.position.y(), current.velocity.y(), current.acceleration.y(),
                      next_.position.y(), 0.0, 0.0, remaining);
  swing_[2] = Quintic(current.yaw, current.yaw_rate, current.yaw_acceleration, next_.yaw, 0.0, 0.0,
                      remaining);
  swing_plan_time_ = now;
}

void WalkingPatternGenerator::updateCom() {
  Eigen::Vector3d x = atConstantJerk(com_x_, jerk_x_, tau_);
  Eigen::Vector3d y = atConstantJerk(com_y_, jerk_y_, tau_);
  if (phase_ == Phase::kEnding) {
    const double t = ending_elapsed_;
    x << ending_[0].position(t), ending_[0].velocity(t), ending_[0].acceleration(t);
    y << ending_[1].position(t), ending_[1].velocity(t), ending_[1].acceleration(t);
  }
  references_.com_position << x[0], y[0], com_height_;
  references_.com_velocity << x[1], y[1], 0.0;
  references_.com_acceleration << x[2], y[2], 0.0;
  references_.heading = heading_;
}

void WalkingPatternGenerator::updateSwingFoot(FootReference& foot) const {
  const double t = stepTime() - swing_plan_time_;
  const double elapsed = stepTime();
  foot.position << swing_[0].position(t), swing_[1].position(t), swing_height_.position(elapsed);
  foot.velocity << swing_[0].velocity(t), swing_[1].velocity(t), swing_height_.velocity(elapsed);
  foot.acceleration << swing_[0].acceleration(t), swing_[1].acceleration(t),
      swing_height_.acceleration(elapsed);
  foot.yaw = swing_[2].position(t);
  foot.yaw_rate = swing_[2].velocity(t);
  foot.yaw_acceleration = swing_[2].acceleration(t);
  foot.in_contact = false;
  foot.releasing = false;
}

void WalkingPatternGenerator::updateFeet() {
  const bool stepping = phase_ == Phase::kWalking;
  const bool swinging = stepping && stepTime() < swingDuration() - 1e-9;
  const bool double_support_end = (phase_ == Phase::kWalking || phase_ == Phase::kStarting) &&
                                  stepTime() >= swingDuration() - 1e-9 && willStepAgain();
  for (const Side side : {Side::kLeft, Side::kRight}) {
    FootReference& foot = references_.feet[index(side)];
    if (swinging && side == next_.side) {
      updateSwingFoot(foot);
      continue;
    }
    const Footstep& stand = stepping && side == next_.side ? next_ : feet_[index(side)];
    foot = FootReference{};
    foot.position << stand.position, 0.0;
    foot.yaw = stand.yaw;
    foot.releasing = double_support_end && side == support_.side;
  }
}

}  // namespace servowalk::walking
