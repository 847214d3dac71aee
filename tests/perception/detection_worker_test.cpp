// The detection worker: the detector's own results from another thread, nothing allocated on
// the caller's thread, one image in flight at a time.
#include "servowalk/perception/detection_worker.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <stdexcept>

#include "allocation_counter.hpp"

namespace servowalk::perception {
namespace {

constexpr int kTagId = 7;
constexpr double kTagSize_m = 0.1;

// A 320 x 240 white image with tag 7 drawn 8 px a cell near its centre, shifted by `shift` px.
GrayImage tagScene(int shift) {
  GrayImage image{320, 240, std::vector<std::uint8_t>(std::size_t{320} * 240, 255)};
  const GrayImage tag = makeTag36h11Image(kTagId, 8, 16);
  for (int v = 0; v < tag.height; ++v) {
    for (int u = 0; u < tag.width; ++u) {
      image.pixels[(60 + v) * image.width + 100 + shift + u] = tag.pixels[v * tag.width + u];
    }
  }
  return image;
}

class DetectionWorkerTest : public ::testing::Test {
 protected:
  vision::PinholeCamera camera_ =
      vision::PinholeCamera::fromVerticalFieldOfView(320, 240, std::numbers::pi / 3.0);
  TagDetector detector_{kTagId, kTagSize_m, {}};
};

TEST_F(DetectionWorkerTest, FindsWhatTheDetectorFindsOnItsOwnThread) {
  TagDetector direct(kTagId, kTagSize_m, {});
  DetectionWorker worker(detector_, camera_);
  for (const int shift : {0, 13, 40}) {
    const GrayImage image = tagScene(shift);
    const TagDetection expected = direct.detect(image, camera_);
    ASSERT_TRUE(expected.found) << "shift " << shift;
    worker.submit(image);
    EXPECT_TRUE(worker.inFlight());
    const TagDetection& got = worker.wait();
    EXPECT_FALSE(worker.inFlight());
    ASSERT_TRUE(got.found) << "shift " << shift;
    for (int k = 0; k < 4; ++k) {
      EXPECT_EQ(got.corners_px[k], expected.corners_px[k]) << "shift " << shift << ", corner " << k;
    }
    EXPECT_EQ(got.X_camera_target.p, expected.X_camera_target.p);
  }
}

TEST_F(DetectionWorkerTest, AllocatesNothingOnTheCallersThread) {
  DetectionWorker worker(detector_, camera_);
  const GrayImage first = tagScene(0);
  const GrayImage second = tagScene(21);
  worker.submit(first);  // sizes the worker's buffer
  (void)worker.wait();
  const servowalk::testing::AllocationCounter counter;
  for (int k = 0; k < 4; ++k) {
    worker.submit(k % 2 == 0 ? second : first);
    EXPECT_TRUE(worker.wait().found);
  }
  EXPECT_EQ(counter.count(), 0U);
}

TEST_F(DetectionWorkerTest, RefusesASecondImageInFlight) {
  DetectionWorker worker(detector_, camera_);
  const GrayImage image = tagScene(0);
  worker.submit(image);
  EXPECT_THROW(worker.submit(image), std::logic_error);
  EXPECT_TRUE(worker.wait().found);
}

TEST_F(DetectionWorkerTest, EndsWithAnImageInFlight) {
  const GrayImage image = tagScene(0);
  {
    DetectionWorker worker(detector_, camera_);
    worker.submit(image);
  }  // the destructor lets the detection finish, then joins
  EXPECT_TRUE(detector_.last().found);
}

}  // namespace
}  // namespace servowalk::perception
