#include "servowalk/vision/target_tracker.hpp"

#include <gtest/gtest.h>

namespace servowalk::vision {
namespace {

model::SE3 cameraAt(double t) {
  // A camera turning and moving, as a walking robot's head does.
  return {Eigen::AngleAxisd(0.5 * t, Eigen::Vector3d::UnitZ()).toRotationMatrix(),
          Eigen::Vector3d(0.3 * t, 0.0, 1.4)};
}

// What a latency-free camera at time `stamp` sees of a target at X_world_target.
TargetObservation seen(double stamp, const model::SE3& X_world_target) {
  TargetObservation o;
  o.visible = true;
  o.stamp = stamp;
  o.X_camera_target = cameraAt(stamp).inverse() * X_world_target;
  return o;
}

TEST(TargetTracker, PlacesDelayedObservationsWithTheCameraPoseOfTheirCaptureTime) {
  TargetTracker tracker({});
  const model::SE3 target{Eigen::Matrix3d::Identity(), Eigen::Vector3d(2.0, 0.5, 0.9)};
  const double latency = 0.05;
  for (int k = 0; k <= 200; ++k) {
    const double t = k * 0.005;
    tracker.recordCameraPose(t, cameraAt(t));
    if (k % 7 == 0 && t >= latency) {
      tracker.observe(seen(t - latency, target));  // arrives `latency` after capture
    }
  }
  // The camera history is sampled every 5 ms, so a capture time is matched within 2.5 ms:
  // the camera moves 0.3 m/s and turns 0.5 rad/s with the target about 2.1 m away.
  EXPECT_LT((tracker.pose(1.0).p - target.p).norm(), 0.3 * 0.0025 + 0.5 * 0.0025 * 2.1 + 1e-9);
  EXPECT_LT(tracker.velocity(1.0).norm(), 0.02);
}

TEST(TargetTracker, EstimatesAMovingTargetsVelocity) {
  TargetTracker tracker({});
  const Eigen::Vector3d v(0.0, 0.02, 0.0);  // 2 cm/s
  for (int k = 0; k <= 600; ++k) {
    const double t = k * 0.005;
    tracker.recordCameraPose(t, cameraAt(t));
    if (k % 6 == 0) {
      tracker.observe(
          seen(t, {Eigen::Matrix3d::Identity(), Eigen::Vector3d(2.0, 0.0, 0.9) + t * v}));
    }
  }
  EXPECT_LT((tracker.velocity(3.0).head<3>() - v).norm(), 1e-3);
}

TEST(TargetTracker, HoldsTheLastEstimateAndReportsTheTargetLost) {
  TargetTracker tracker({});
  EXPECT_TRUE(tracker.lost(0.0));
  tracker.recordCameraPose(0.0, cameraAt(0.0));
  const model::SE3 target{Eigen::Matrix3d::Identity(), Eigen::Vector3d(2.0, 0.0, 0.9)};
  tracker.observe(seen(0.0, target));
  TargetObservation invisible;
  invisible.X_camera_target.p.setConstant(std::nan(""));
  for (int k = 1; k <= 200; ++k) {
    tracker.recordCameraPose(k * 0.005, cameraAt(k * 0.005));
    invisible.stamp = k * 0.005;
    tracker.observe(invisible);
  }
  EXPECT_FALSE(tracker.lost(0.4));
  EXPECT_TRUE(tracker.lost(0.6));
  EXPECT_LT((tracker.pose(1.0).p - target.p).norm(), 1e-12);
  EXPECT_TRUE(tracker.pose(1.0).p.allFinite());
}

}  // namespace
}  // namespace servowalk::vision
