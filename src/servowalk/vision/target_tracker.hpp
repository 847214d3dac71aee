#pragma once

#include <array>

#include "servowalk/vision/target_observation.hpp"

namespace servowalk::vision {

// Turns perception's camera-frame observations into the world-frame target estimate that the
// visual servoing tasks servo to. Each observation is placed in the world with the camera
// pose at its capture time (kept in a short history), which compensates perception latency;
// the target velocity is a low-pass filtered difference of successive estimates. Between
// observations, and after the target is lost, the last estimate is held (extrapolated by the
// velocity while fresh), so the tasks stay smooth and finite.
class TargetTracker {
 public:
  struct Settings {
    double lost_after = 0.5;              // s without a visible observation: the target is lost
    double velocity_time_constant = 0.3;  // s, low-pass of the velocity estimate
    double extrapolate_for = 0.2;  // s after the last observation the velocity still moves it
  };

  explicit TargetTracker(const Settings& settings) : settings_(settings) {}

  // The camera pose at time t (s), recorded every control tick.
  void recordCameraPose(double t, const model::SE3& X_world_camera);
  // A perception result; invisible ones only age the estimate.
  void observe(const TargetObservation& observation);

  [[nodiscard]] bool hasEstimate() const { return has_estimate_; }
  // True when no visible observation came for Settings::lost_after seconds at time `now`.
  [[nodiscard]] bool lost(double now) const {
    return !has_estimate_ || now - last_seen_ > settings_.lost_after;
  }
  [[nodiscard]] double lastSeen() const { return last_seen_; }
  // The estimated target pose (world) at time `now`, and its velocity [ṗ; ω] (world).
  [[nodiscard]] model::SE3 pose(double now) const;
  [[nodiscard]] model::Vector6d velocity(double now) const;

 private:
  static constexpr int kHistory = 64;  // camera poses kept: 0.32 s at 200 Hz
  [[nodiscard]] model::SE3 cameraPoseAt(double t) const;

  Settings settings_;
  std::array<double, kHistory> times_{};
  std::array<model::SE3, kHistory> poses_{};
  int count_ = 0;
  int newest_ = -1;
  bool has_estimate_ = false;
  double last_seen_ = 0.0;
  model::SE3 X_world_target_;
  Eigen::Vector3d v_world_target_ = Eigen::Vector3d::Zero();
};

}  // namespace servowalk::vision
