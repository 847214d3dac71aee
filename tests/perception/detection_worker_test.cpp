// The detection worker: on a rendered scene, the draw and the detection it runs on its own
// thread equal those run on the caller's, nothing is allocated on the caller's thread, one
// capture is in flight at a time.
#include "servowalk/perception/detection_worker.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "allocation_counter.hpp"
#include "perception_scene.hpp"

namespace servowalk::perception {
namespace {

class DetectionWorkerTest : public ::testing::Test {
 protected:
  DetectionWorkerTest()
      : renderer_(scene_.simulation(), 320, 240),
        camera_(renderer_.intrinsics(scene_.simulation(), scene_.cameraId())),
        detector_(scene_.spec().tag_id, scene_.spec().tag_size_m, {}) {}

  // The tag 1.5 m in front of the head camera, `shift` m to its right; the scene updated.
  void place(double shift) {
    scene_.placeInCamera(testing::PerceptionScene::facing({shift, 0.0, 1.5}));
    renderer_.updateScene(scene_.simulation(), scene_.cameraId());
  }

  testing::PerceptionScene scene_;
  OffscreenRenderer renderer_;
  vision::PinholeCamera camera_;
  TagDetector detector_;
};

TEST_F(DetectionWorkerTest, DrawsAndDetectsOnItsThreadAsTheCallerWould) {
  TagDetector direct(scene_.spec().tag_id, scene_.spec().tag_size_m, {});
  DetectionWorker worker(renderer_, detector_, camera_);
  for (const double shift : {0.0, 0.1, -0.2}) {
    place(shift);
    renderer_.draw();
    const std::vector<std::uint8_t> rgb = renderer_.rgb();
    const TagDetection expected = direct.detect(renderer_.gray(), camera_);
    ASSERT_TRUE(expected.found) << "shift " << shift;
    worker.submit();  // draws the same updated scene again
    EXPECT_TRUE(worker.inFlight());
    const TagDetection& got = worker.wait();
    EXPECT_FALSE(worker.inFlight());
    EXPECT_EQ(renderer_.rgb(), rgb) << "shift " << shift;  // the same image
    ASSERT_TRUE(got.found) << "shift " << shift;
    for (int k = 0; k < 4; ++k) {
      EXPECT_EQ(got.corners_px[k], expected.corners_px[k]) << "shift " << shift << ", corner " << k;
    }
    EXPECT_EQ(got.X_camera_target.p, expected.X_camera_target.p);
  }
}

TEST_F(DetectionWorkerTest, AllocatesNothingOnTheCallersThread) {
  DetectionWorker worker(renderer_, detector_, camera_);
  place(0.0);
  worker.submit();  // the worker's first draw and detection
  (void)worker.wait();
  const servowalk::testing::AllocationCounter counter;
  for (int k = 0; k < 4; ++k) {
    worker.submit();
    EXPECT_TRUE(worker.wait().found);
  }
  EXPECT_EQ(counter.count(), 0U);
}

TEST_F(DetectionWorkerTest, RefusesASecondCaptureInFlight) {
  DetectionWorker worker(renderer_, detector_, camera_);
  place(0.0);
  worker.submit();
  EXPECT_THROW(worker.submit(), std::logic_error);
  EXPECT_TRUE(worker.wait().found);
}

TEST_F(DetectionWorkerTest, EndsWithACaptureInFlight) {
  place(0.0);
  {
    DetectionWorker worker(renderer_, detector_, camera_);
    worker.submit();
  }  // the destructor lets the capture finish, then joins
  EXPECT_TRUE(detector_.last().found);
}

}  // namespace
}  // namespace servowalk::perception
