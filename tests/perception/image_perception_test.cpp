#include "servowalk/perception/image_perception.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "perception_scene.hpp"

namespace servowalk::perception {
namespace {

using testing::allFinite;
using testing::PerceptionScene;

double degrees(double rad) {
  return rad * 180.0 / M_PI;
}

// A point in the camera's optical frame, projected to its pixel.
Eigen::Vector2d pixelOf(const Eigen::Vector3d& p_camera, const vision::PinholeCamera& camera) {
  return camera.toPixel(p_camera.head<2>() / p_camera.z());
}

// The corners of the black square projected through `camera`, in detection order.
std::array<Eigen::Vector2d, 4> projectedCorners(const model::SE3& X_camera_target,
                                                double tag_size_m,
                                                const vision::PinholeCamera& camera) {
  std::array<Eigen::Vector2d, 4> corners;
  const std::array<Eigen::Vector3d, 4> points = tagCornersInTarget(tag_size_m);
  for (int i = 0; i < 4; ++i) {
    corners[i] = pixelOf(X_camera_target.actPoint(points[i]), camera);
  }
  return corners;
}

// One scene and one 640 x 480 backend for the suite: a GL context and a frame rendered on the
// CPU are costly.
class ImagePerceptionTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = new PerceptionScene();
    perception_ = new ImagePerception(scene_->simulation(), scene_->spec(), scene_->nominalCamera(),
                                      ImagePerceptionOptions{});
  }
  static void TearDownTestSuite() {
    delete perception_;
    delete scene_;
  }
  // Places the target and captures one frame.
  static vision::TargetObservation captureAt(const model::SE3& X_camera_target) {
    scene_->placeInCamera(X_camera_target);
    vision::TargetObservation o = perception_->capture(scene_->simulation());
    EXPECT_TRUE(allFinite(o));
    return o;
  }
  static PerceptionScene* scene_;
  static ImagePerception* perception_;
};
PerceptionScene* ImagePerceptionTest::scene_ = nullptr;
ImagePerception* ImagePerceptionTest::perception_ = nullptr;

// The renderer's camera is our pinhole model: the tag's known corners, projected through the
// intrinsics from the field of view (principal point (W-1)/2, (H-1)/2), land on the corners
// found in the image. Tolerance 1 px: both the refined and AprilTag's own corners agree to a
// fraction of a pixel, and a wrong camera model (principal point, focal length) is off by more.
TEST_F(ImagePerceptionTest, RenderedCornersMatchThePinholeModel) {
  const vision::PinholeCamera& camera = perception_->imageIntrinsics();
  const vision::PinholeCamera nominal = scene_->nominalCamera();
  EXPECT_NEAR(camera.fx, nominal.fx, 1e-9);  // same size: the module's intrinsics
  EXPECT_NEAR(camera.cx, nominal.cx, 1e-12);
  EXPECT_NEAR(camera.cy, nominal.cy, 1e-12);
  TagDetectorOptions raw_options;
  raw_options.refine_corners = false;
  TagDetector raw(scene_->spec().tag_id, scene_->spec().tag_size_m, raw_options);
  const std::vector<model::SE3> poses = {
      PerceptionScene::facing({0.0, 0.0, 1.2}),
      PerceptionScene::facing({0.3, 0.15, 1.6}, 0.4),
      PerceptionScene::facing({-0.25, -0.1, 1.0}, 0.0, -0.3),
      PerceptionScene::facing({0.1, 0.25, 1.9}, -0.5, 0.3),
  };
  double max_refined = 0.0;
  double max_raw = 0.0;
  for (const model::SE3& X : poses) {
    const vision::TargetObservation o = captureAt(X);
    ASSERT_TRUE(o.visible) << X.p.transpose();
    const std::array<Eigen::Vector2d, 4> expected =
        projectedCorners(X, scene_->spec().tag_size_m, camera);
    const TagDetection& refined = perception_->lastDetection();
    EXPECT_TRUE(refined.corners_refined);
    const TagDetection& apriltag = raw.detect(perception_->renderer().gray(), camera);
    ASSERT_TRUE(apriltag.found);
    for (int i = 0; i < 4; ++i) {
      max_refined = std::max(max_refined, (refined.corners_px[i] - expected[i]).norm());
      max_raw = std::max(max_raw, (apriltag.corners_px[i] - expected[i]).norm());
    }
  }
  std::printf("corner error vs pinhole projection: refined max %.3f px, AprilTag max %.3f px\n",
              max_refined, max_raw);
  EXPECT_LT(max_refined, 1.0);
  EXPECT_LT(max_raw, 1.0);
}

// A static target at 1-2 m, facing the camera or turned by up to ≈ 30°, at the centre or
// toward the image's corners (above the floor: see docs/perception.md for a target low in the
// image against the checkered floor): pose error under 1 cm and 2°, the budget visual servoing
// needs (the errors are printed below).
TEST_F(ImagePerceptionTest, PoseErrorAtOneToTwoMetresIsUnderOneCentimetreAndTwoDegrees) {
  double max_position = 0.0;
  double max_angle = 0.0;
  double max_pixel = 0.0;
  for (const double z : {1.0, 1.5, 2.0}) {
    for (const model::SE3& X : {PerceptionScene::facing({0.0, 0.0, z}),
                                PerceptionScene::facing({0.15 * z, -0.1 * z, z}, 0.5),
                                PerceptionScene::facing({-0.2 * z, -0.12 * z, z}, -0.3, 0.4)}) {
      const vision::TargetObservation o = captureAt(X);
      ASSERT_TRUE(o.visible) << X.p.transpose();
      const ImageFrameRecord& r = perception_->lastFrame();
      ASSERT_TRUE(r.truth_visible);
      EXPECT_LT(r.position_error_m, 0.01) << X.p.transpose();
      EXPECT_LT(r.orientation_error_rad, 2.0 * M_PI / 180.0) << X.p.transpose();
      EXPECT_NEAR(o.depth, z, 0.01);
      max_position = std::max(max_position, r.position_error_m);
      max_angle = std::max(max_angle, r.orientation_error_rad);
      max_pixel = std::max(max_pixel, r.pixel_error_px);
    }
  }
  std::printf(
      "640x480, 9 poses at 1-2 m: max position error %.2f mm, orientation %.3f deg, "
      "centre %.3f px\n",
      1e3 * max_position, degrees(max_angle), max_pixel);
}

// A small tag far away and nearly facing the camera has two planar-pose minima of nearly the
// same reprojection error (the tag's normal mirrored about the line of sight, tilted by twice its
// angle to it). Over a grid of such views (above the floor in the image), 1.5-2.5 m away and
// turned by up to 0.2 rad, the detector must find the right one each time: no orientation error
// above 0.1 rad (a flip is 0.2-0.5 rad here; the precision at 2.5 m is a few centiradians).
TEST_F(ImagePerceptionTest, NoPoseFlipsForSmallFarTagsNearlyFacingTheCamera) {
  int flips = 0;
  double max_angle = 0.0;
  for (const double z : {1.5, 2.0, 2.5}) {
    for (const double x : {-0.25, 0.0, 0.25}) {
      for (const double yaw : {-0.2, -0.07, 0.07, 0.2}) {
        for (const double pitch : {-0.15, 0.1}) {
          const model::SE3 X = PerceptionScene::facing({x * z / 2.0, -0.1, z}, yaw, pitch);
          const vision::TargetObservation o = captureAt(X);
          ASSERT_TRUE(o.visible) << X.p.transpose();
          const double angle = perception_->lastFrame().orientation_error_rad;
          max_angle = std::max(max_angle, angle);
          if (angle > 0.1) {
            ++flips;
            ADD_FAILURE() << "pose flipped by " << angle << " rad at " << X.p.transpose()
                          << ", yaw " << yaw << ", pitch " << pitch;
          }
        }
      }
    }
  }
  std::printf("72 far, nearly facing views: %d flips, max orientation error %.3f deg\n", flips,
              degrees(max_angle));
}

TEST_F(ImagePerceptionTest, NotVisibleWhenBehindOutsideOrTurnedAway) {
  const vision::PinholeCamera camera = scene_->nominalCamera();
  const double edge = (camera.width - 1) / 2.0 / camera.fx;  // x/z of the image's right edge
  for (const model::SE3& X :
       {PerceptionScene::facing({0.0, 0.0, -1.5}),              // behind the camera
        PerceptionScene::facing({1.3 * edge * 1.5, 0.0, 1.5}),  // beyond the right edge
        PerceptionScene::facing({0.0, 1.0, 1.5}),               // below the image
        PerceptionScene::facing({0.0, 0.0, 1.5}, M_PI),         // its back to the camera
        PerceptionScene::facing({0.0, 0.0, 0.0})}) {            // at the camera centre
    const vision::TargetObservation o = captureAt(X);
    EXPECT_FALSE(o.visible) << X.p.transpose();
    EXPECT_EQ(o.depth, 0.0);
  }
  // And found again once back in view.
  EXPECT_TRUE(captureAt(PerceptionScene::facing({0.0, 0.0, 1.5})).visible);
}

// A target sweeping across the image at 1.2 m/s and turning at 0.3 rad/s, captured at 30 Hz on a 5
// ms control tick: tracked in every frame where the whole tag is in the image, with the static
// accuracy, then lost (visible = false, nothing NaN) once it leaves.
TEST_F(ImagePerceptionTest, TracksATargetMovingAcrossTheImageUntilItLeaves) {
  ImagePerception perception(scene_->simulation(), scene_->spec(), scene_->nominalCamera(), {});
  const vision::PinholeCamera camera = scene_->nominalCamera();
  mjData* d = scene_->simulation().mujocoData();
  int tracked = 0;
  int lost_outside = 0;
  double max_position = 0.0;
  double max_angle = 0.0;
  double last_stamp = -1.0;
  for (int tick = 0; tick < 300; ++tick) {  // 1.5 s
    const double t = tick * 0.005;
    d->time = t;
    const model::SE3 X = PerceptionScene::facing({-0.3 + 1.2 * t, 0.05, 1.4}, 0.3 * t);
    scene_->placeInCamera(X);
    const vision::TargetObservation& o = perception.update(scene_->simulation());
    ASSERT_TRUE(allFinite(o));
    if (o.stamp == last_stamp) {
      continue;
    }
    last_stamp = o.stamp;
    bool inside = true;
    for (const Eigen::Vector2d& corner : projectedCorners(X, scene_->spec().tag_size_m, camera)) {
      inside = inside && corner.x() > 2 && corner.x() < camera.width - 3;
    }
    const ImageFrameRecord& r = perception.lastFrame();
    if (inside) {
      EXPECT_TRUE(o.visible) << "t = " << t;
      tracked += o.visible ? 1 : 0;
      max_position = std::max(max_position, r.position_error_m);
      max_angle = std::max(max_angle, r.orientation_error_rad);
    } else if (!r.truth_visible) {
      EXPECT_FALSE(o.visible) << "t = " << t;
      lost_outside += o.visible ? 0 : 1;
    }
  }
  std::printf("moving target: %d frames tracked, max error %.2f mm %.3f deg; %d lost outside\n",
              tracked, 1e3 * max_position, degrees(max_angle), lost_outside);
  EXPECT_GT(tracked, 20);
  EXPECT_GT(lost_outside, 10);
  EXPECT_LT(max_position, 0.01);
  EXPECT_LT(max_angle, 2.0 * M_PI / 180.0);
  EXPECT_EQ(perception.stats().frames, 45);
}

// With a delivery latency longer than the capture period, update() returns at every tick the
// newest capture at least `latency` old (a capture in flight is finished when the next one
// begins and waits in the schedule), and that observation shows the target where it was at
// its capture instant, not where it is when delivered.
TEST_F(ImagePerceptionTest, DelayedObservationsShowTheTargetAtTheirCaptureInstant) {
  constexpr double kLatency_s = 0.05;  // 1.5 capture periods at 30 Hz
  constexpr double kTick_s = 0.005;
  constexpr double kSpeed_mps = 0.6;  // across the image, at 1.4 m
  ImagePerceptionOptions options;
  options.latency_s = kLatency_s;
  ImagePerception perception(scene_->simulation(), scene_->spec(), scene_->nominalCamera(),
                             options);
  const vision::PinholeCamera camera = scene_->nominalCamera();
  const auto X_at = [](double t) {
    return PerceptionScene::facing({-0.2 + kSpeed_mps * t, 0.05, 1.4});
  };
  const auto centrePixel = [&](double t) { return pixelOf(X_at(t).p, camera); };
  mjData* d = scene_->simulation().mujocoData();
  int delivered = 0;
  double max_capture_error_px = 0.0;
  double min_delay_shift_px = std::numeric_limits<double>::infinity();
  double last_stamp = -1.0;
  for (int tick = 0; tick < 120; ++tick) {  // 0.6 s
    const double t = tick * kTick_s;
    d->time = t;
    scene_->placeInCamera(X_at(t));
    const vision::TargetObservation& o = perception.update(scene_->simulation());
    ASSERT_TRUE(allFinite(o));
    if (t < kLatency_s - 1e-9) {
      EXPECT_FALSE(o.visible) << "t = " << t;
      continue;
    }
    ASSERT_TRUE(o.visible) << "t = " << t;
    const double age = t - o.stamp;
    EXPECT_GE(age, kLatency_s - 1e-9) << "t = " << t;
    EXPECT_LE(age, kLatency_s + 0.035 + 1e-9) << "t = " << t;
    EXPECT_GE(o.stamp, last_stamp);
    if (o.stamp == last_stamp) {
      continue;
    }
    last_stamp = o.stamp;
    ++delivered;
    max_capture_error_px = std::max(max_capture_error_px, (o.pixel - centrePixel(o.stamp)).norm());
    min_delay_shift_px =
        std::min(min_delay_shift_px, (centrePixel(t) - centrePixel(o.stamp)).norm());
  }
  std::printf(
      "delayed: %d observations, max %.3f px from the capture instant's centre, the "
      "target moved >= %.1f px by delivery\n",
      delivered, max_capture_error_px, min_delay_shift_px);
  EXPECT_GE(delivered, 15);
  // 1 px: the bound of the corner test above; the motion over the latency is several times
  // that, so an observation of the delivery instant would fail.
  EXPECT_LT(max_capture_error_px, 1.0);
  EXPECT_GT(min_delay_shift_px, 4.0);
}

// A 320 x 240 render of the 640 x 480 camera keeps its field of view: half the focal length,
// and the observation's pixel still in the nominal camera's pixels.
TEST_F(ImagePerceptionTest, SmallerRenderScalesTheIntrinsics) {
  ImagePerceptionOptions options;
  options.width = 320;
  options.height = 240;
  ImagePerception small(scene_->simulation(), scene_->spec(), scene_->nominalCamera(), options);
  const vision::PinholeCamera nominal = scene_->nominalCamera();
  EXPECT_NEAR(small.imageIntrinsics().fx, 0.5 * nominal.fx, 1e-9);
  EXPECT_EQ(small.imageIntrinsics().cx, 159.5);
  scene_->placeInCamera(PerceptionScene::facing({0.1, 0.05, 1.5}, 0.3));
  const vision::TargetObservation o = small.capture(scene_->simulation());
  ASSERT_TRUE(o.visible);
  const ImageFrameRecord& r = small.lastFrame();
  std::printf("320x240 at 1.5 m: position error %.2f mm, orientation %.3f deg, centre %.3f px\n",
              1e3 * r.position_error_m, degrees(r.orientation_error_rad), r.pixel_error_px);
  EXPECT_LT(r.pixel_error_px, 1.0);  // nominal (640 x 480) pixels
  EXPECT_LT(r.position_error_m, 0.02);
  EXPECT_LT(r.orientation_error_rad, 5.0 * M_PI / 180.0);
}

TEST_F(ImagePerceptionTest, SavesEveryNthFrameAndLogsEachCapture) {
  const std::filesystem::path directory =
      std::filesystem::path(::testing::TempDir()) / "servowalk_perception_frames";
  std::filesystem::remove_all(directory);
  ImagePerceptionOptions options;
  options.width = 320;
  options.height = 240;
  options.save_every = 2;
  options.frame_dir = directory.string();
  options.log_path = (directory / "perception.csv").string();
  std::filesystem::create_directories(directory);
  {
    ImagePerception perception(scene_->simulation(), scene_->spec(), scene_->nominalCamera(),
                               options);
    scene_->placeInCamera(PerceptionScene::facing({0.0, 0.0, 1.5}));
    for (int i = 0; i < 5; ++i) {
      (void)perception.capture(scene_->simulation());
    }
  }
  for (const char* name : {"frame_000000.png", "frame_000002.png", "frame_000004.png"}) {
    EXPECT_TRUE(std::filesystem::exists(directory / name)) << name;
  }
  EXPECT_FALSE(std::filesystem::exists(directory / "frame_000001.png"));
  std::ifstream log(options.log_path);
  int lines = 0;
  for (std::string line; std::getline(log, line);) {
    ++lines;
  }
  EXPECT_EQ(lines, 6);  // header and five captures
}

}  // namespace
}  // namespace servowalk::perception
