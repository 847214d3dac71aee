#include "servowalk/vision/target_tracker.hpp"

#include <cmath>

namespace servowalk::vision {

void TargetTracker::recordCameraPose(double t, const model::SE3& X_world_camera) {
  newest_ = (newest_ + 1) % kHistory;
  times_[newest_] = t;
  poses_[newest_] = X_world_camera;
  count_ = std::min(count_ + 1, kHistory);
}

model::SE3 TargetTracker::cameraPoseAt(double t) const {
  // The recorded pose closest in time (history is at the control rate, so within half a tick).
  int best = newest_;
  for (int k = 0; k < count_; ++k) {
    const int i = (newest_ - k + kHistory) % kHistory;
    if (std::abs(times_[i] - t) < std::abs(times_[best] - t)) {
      best = i;
    }
  }
  return poses_[best];
}

void TargetTracker::observe(const TargetObservation& observation) {
  if (!observation.visible || count_ == 0 || !observation.X_camera_target.p.allFinite() ||
      !observation.X_camera_target.R.allFinite()) {
    return;
  }
  const model::SE3 X_world_target = cameraPoseAt(observation.stamp) * observation.X_camera_target;
  if (has_estimate_ && observation.stamp > last_seen_) {
    const double dt = observation.stamp - last_seen_;
    const Eigen::Vector3d measured = (X_world_target.p - X_world_target_.p) / dt;
    const double blend = dt / (settings_.velocity_time_constant + dt);
    v_world_target_ += blend * (measured - v_world_target_);
  }
  X_world_target_ = X_world_target;
  last_seen_ = observation.stamp;
  has_estimate_ = true;
}

model::SE3 TargetTracker::pose(double now) const {
  model::SE3 X = X_world_target_;
  const double ahead = std::clamp(now - last_seen_, 0.0, settings_.extrapolate_for);
  X.p += ahead * v_world_target_;
  return X;
}

model::Vector6d TargetTracker::velocity(double now) const {
  model::Vector6d v = model::Vector6d::Zero();
  if (now - last_seen_ <= settings_.extrapolate_for) {
    v.head<3>() = v_world_target_;
  }
  return v;
}

}  // namespace servowalk::vision
