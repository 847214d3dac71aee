#pragma once

#include <condition_variable>
#include <mutex>
#include <thread>

#include "servowalk/perception/offscreen_renderer.hpp"
#include "servowalk/perception/tag_detector.hpp"
#include "servowalk/perception/tag_image.hpp"
#include "servowalk/vision/pinhole_camera.hpp"

namespace servowalk::perception {

// A TagDetector on a thread of its own, so that the control thread neither runs nor waits for
// libapriltag and the GL driver (and their allocations) unless it needs the result: submit()
// copies a grey image into the worker's buffer, or hands it a renderer to draw, and returns;
// wait() blocks until that job's detection is done. One job in flight at a time. submit() and
// wait() allocate nothing on the caller's thread once the first image has been copied.
class DetectionWorker {
 public:
  // `detector` and `intrinsics` (the images' pinhole model) must outlive the worker.
  DetectionWorker(TagDetector& detector, const vision::PinholeCamera& intrinsics);
  ~DetectionWorker();  // finishes the detection in flight, then joins the thread
  DetectionWorker(const DetectionWorker&) = delete;
  DetectionWorker& operator=(const DetectionWorker&) = delete;

  // Starts detecting in a copy of `image`. Throws std::logic_error if one is in flight.
  void submit(const GrayImage& image);
  // Starts drawing `renderer`'s updated scene (OffscreenRenderer::draw) on the worker's thread,
  // then detecting in its grey image. The renderer must not be used until wait() returns.
  // Throws std::logic_error if one is in flight.
  void submit(OffscreenRenderer& renderer);
  // Wall time of the last job's draw, s (0 for an image job).
  [[nodiscard]] double drawSeconds() const { return draw_s_; }
  // The detection of the last submitted image, once done (the detector's last()).
  const TagDetection& wait();
  [[nodiscard]] bool inFlight() const { return submitted_; }

 private:
  void run();

  TagDetector& detector_;
  const vision::PinholeCamera& intrinsics_;
  void start();

  GrayImage image_;
  OffscreenRenderer* renderer_ = nullptr;  // the job's renderer; nullptr: detect in image_
  double draw_s_ = 0.0;
  bool submitted_ = false;  // caller's side: submitted and not yet waited for
  std::mutex mutex_;
  std::condition_variable wake_;
  bool pending_ = false;  // guarded: an image waits for, or is in, detection
  bool stop_ = false;     // guarded
  std::thread thread_;
};

}  // namespace servowalk::perception
