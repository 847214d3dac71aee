#pragma once

#include <condition_variable>
#include <mutex>
#include <thread>

#include "servowalk/perception/tag_detector.hpp"
#include "servowalk/perception/tag_image.hpp"
#include "servowalk/vision/pinhole_camera.hpp"

namespace servowalk::perception {

// A TagDetector on a thread of its own, so that the control thread neither runs nor waits for
// libapriltag (and its allocations) unless it needs the result: submit() copies a grey image
// into the worker's buffer and returns, wait() blocks until that detection is done. One
// detection in flight at a time. submit() and wait() allocate nothing on the caller's thread
// once the first image of the size given at construction has been copied.
class DetectionWorker {
 public:
  // `detector` and `intrinsics` (the images' pinhole model) must outlive the worker.
  DetectionWorker(TagDetector& detector, const vision::PinholeCamera& intrinsics);
  ~DetectionWorker();  // finishes the detection in flight, then joins the thread
  DetectionWorker(const DetectionWorker&) = delete;
  DetectionWorker& operator=(const DetectionWorker&) = delete;

  // Starts detecting in a copy of `image`. Throws std::logic_error if one is in flight.
  void submit(const GrayImage& image);
  // The detection of the last submitted image, once done (the detector's last()).
  const TagDetection& wait();
  [[nodiscard]] bool inFlight() const { return submitted_; }

 private:
  void run();

  TagDetector& detector_;
  const vision::PinholeCamera& intrinsics_;
  GrayImage image_;
  bool submitted_ = false;  // caller's side: submitted and not yet waited for
  std::mutex mutex_;
  std::condition_variable wake_;
  bool pending_ = false;  // guarded: an image waits for, or is in, detection
  bool stop_ = false;     // guarded
  std::thread thread_;
};

}  // namespace servowalk::perception
