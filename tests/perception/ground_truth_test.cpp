#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "perception_scene.hpp"
#include "servowalk/perception/ground_truth_perception.hpp"

namespace servowalk::perception {
namespace {

using testing::allFinite;
using testing::PerceptionScene;

// Runs the backend on a 5 ms tick for `seconds`, advancing MuJoCo's clock only (the robot is
// not simulated: poses stay those of mj_forward).
template <typename Callback>
void runTicks(PerceptionScene& scene, double seconds, Callback&& callback) {
  mjData* d = scene.simulation().mujocoData();
  const int ticks = static_cast<int>(std::lround(seconds / 0.005));
  for (int tick = 0; tick < ticks; ++tick) {
    d->time = tick * 0.005;
    callback(d->time);
  }
}

TEST(GroundTruthPerceptionTest, ProjectsTheTargetCentreThroughThePinholeModel) {
  PerceptionScene scene;
  const Eigen::Vector3d p_camera_target(0.2, -0.1, 1.5);
  scene.placeInCamera(PerceptionScene::facing(p_camera_target, 0.3));
  GroundTruthPerception perception(scene.simulation(), "target", scene.nominalCamera(), {});
  const vision::TargetObservation& o = perception.update(scene.simulation());
  ASSERT_TRUE(o.visible);
  EXPECT_LT((o.X_camera_target.p - p_camera_target).norm(), 1e-9);
  EXPECT_NEAR(o.depth, 1.5, 1e-9);
  EXPECT_LT((o.normalised - Eigen::Vector2d(0.2 / 1.5, -0.1 / 1.5)).norm(), 1e-9);
  const vision::PinholeCamera camera = scene.nominalCamera();
  EXPECT_LT((o.pixel - camera.toPixel(o.normalised)).norm(), 1e-9);
}

TEST(GroundTruthPerceptionTest, DeliversAtTheConfiguredRateAndLatency) {
  PerceptionScene scene;
  GroundTruthOptions options;
  options.rate_hz = 30.0;
  options.latency_s = 0.1;
  GroundTruthPerception perception(scene.simulation(), "target", scene.nominalCamera(), options);
  int new_observations = 0;
  double last_stamp = -1.0;
  runTicks(scene, 5.0, [&](double t) {
    // The target moves along the camera's x at 0.1 m/s, so its stamp is readable from it.
    scene.placeInCamera(PerceptionScene::facing(Eigen::Vector3d(-0.2 + 0.1 * t, 0.0, 1.5)));
    const vision::TargetObservation& o = perception.update(scene.simulation());
    if (t < 0.1 - 1e-9) {
      EXPECT_FALSE(o.visible);
      return;
    }
    ASSERT_TRUE(o.visible) << "t = " << t;
    EXPECT_NEAR(o.X_camera_target.p.x(), -0.2 + 0.1 * o.stamp, 1e-9);
    EXPECT_GE(t - o.stamp, 0.1 - 1e-9);
    EXPECT_LE(t - o.stamp, 0.1 + 0.035 + 1e-9);
    if (o.stamp != last_stamp) {
      ++new_observations;
      last_stamp = o.stamp;
    }
  });
  // Captures at 0, 1/30, ... up to 4.995 s - 0.1 s of latency: 147 delivered.
  EXPECT_NEAR(new_observations, 147, 1);
  EXPECT_EQ(perception.schedule().captures(), 150);
}

TEST(GroundTruthPerceptionTest, PixelNoiseHasTheConfiguredSigmaAndIsSeeded) {
  constexpr double kSigma_px = 2.0;
  constexpr std::uint64_t kSeed = 42;
  PerceptionScene scene;
  scene.placeInCamera(PerceptionScene::facing(Eigen::Vector3d(0.05, 0.02, 1.2)));
  GroundTruthOptions options;
  options.pixel_noise_px = kSigma_px;
  options.seed = kSeed;
  options.rate_hz = 200.0;  // a capture every tick
  GroundTruthPerception perception(scene.simulation(), "target", scene.nominalCamera(), options);
  GroundTruthPerception twin(scene.simulation(), "target", scene.nominalCamera(), options);
  const Eigen::Vector2d truth = perception.observeNow(scene.simulation()).pixel;
  std::vector<Eigen::Vector2d> errors;
  runTicks(scene, 20.0, [&](double) {
    const vision::TargetObservation& o = perception.update(scene.simulation());
    ASSERT_TRUE(o.visible);
    ASSERT_TRUE(allFinite(o));
    EXPECT_LT((o.normalised - scene.nominalCamera().toNormalised(o.pixel)).norm(), 1e-12);
    EXPECT_EQ(o.pixel, twin.update(scene.simulation()).pixel) << "seed " << kSeed;
    errors.push_back(o.pixel - truth);
  });
  ASSERT_EQ(errors.size(), 4000u);
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& e : errors) {
    mean += e;
  }
  mean /= static_cast<double>(errors.size());
  Eigen::Vector2d variance = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& e : errors) {
    variance += (e - mean).cwiseAbs2();
  }
  variance /= static_cast<double>(errors.size() - 1);
  // 4000 samples: the mean's standard error is σ/63 = 0.032 px, the std's ≈ σ/89 = 0.022 px;
  // the bounds are about 4 standard errors.
  EXPECT_LT(mean.cwiseAbs().maxCoeff(), 0.13) << "seed " << kSeed;
  EXPECT_NEAR(std::sqrt(variance.x()), kSigma_px, 0.09) << "seed " << kSeed;
  EXPECT_NEAR(std::sqrt(variance.y()), kSigma_px, 0.09) << "seed " << kSeed;
}

TEST(GroundTruthPerceptionTest, NotVisibleOutsideTheImageOrBehindTheCamera) {
  PerceptionScene scene;
  const vision::PinholeCamera camera = scene.nominalCamera();
  GroundTruthOptions options;
  options.rate_hz = 200.0;
  GroundTruthPerception perception(scene.simulation(), "target", camera, options);
  const double half_width = (camera.width - 1) / 2.0 / camera.fx;  // x/z at the image edge
  struct Case {
    Eigen::Vector3d p;
    bool visible;
  };
  const std::vector<Case> cases = {
      {{0.0, 0.0, 1.5}, true},
      {{0.97 * half_width * 1.5, 0.0, 1.5}, true},
      {{1.03 * half_width * 1.5, 0.0, 1.5}, false},
      {{0.0, 1.5, 1.5}, false},   // below the image
      {{0.0, 0.0, -1.5}, false},  // behind the camera
      {{0.0, 0.0, 0.0}, false},   // at the camera centre: no division by zero
      {{0.3, 0.2, -0.001}, false},
  };
  double t = 0.0;
  for (const Case& c : cases) {
    scene.placeInCamera(PerceptionScene::facing(c.p));
    scene.simulation().mujocoData()->time = t;
    t += 0.005;
    const vision::TargetObservation& o = perception.update(scene.simulation());
    EXPECT_EQ(o.visible, c.visible) << c.p.transpose();
    EXPECT_TRUE(allFinite(o)) << c.p.transpose();
  }
}

}  // namespace
}  // namespace servowalk::perception
