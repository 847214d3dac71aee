#pragma once

#include <condition_variable>
#include <mutex>
#include <thread>

#include "servowalk/perception/offscreen_renderer.hpp"
#include "servowalk/perception/tag_detector.hpp"
#include "servowalk/vision/pinhole_camera.hpp"

namespace servowalk::perception {

// The GL drawing of a capture and its TagDetector on a thread of their own, so that the control
// thread neither runs nor waits for the GL driver and libapriltag (and their allocations)
// unless it needs the result: submit() hands over the renderer, whose scene the caller has
// just updated (OffscreenRenderer::updateScene), and returns; wait() blocks until that
// capture's draw and detection are done. One capture in flight at a time. submit() and wait()
// allocate nothing on the caller's thread.
class DetectionWorker {
 public:
  // `renderer`, `detector` and `intrinsics` (the rendered images' pinhole model) must outlive
  // the worker.
  DetectionWorker(OffscreenRenderer& renderer, TagDetector& detector,
                  const vision::PinholeCamera& intrinsics);
  ~DetectionWorker();  // finishes the capture in flight, then joins the thread
  DetectionWorker(const DetectionWorker&) = delete;
  DetectionWorker& operator=(const DetectionWorker&) = delete;

  // Starts drawing the renderer's updated scene on the worker's thread, then detecting in its
  // grey image. The renderer must not be used until wait() returns. Throws std::logic_error
  // if a capture is in flight.
  void submit();
  // The detection of the last submitted capture, once done (the detector's last()).
  const TagDetection& wait();
  [[nodiscard]] bool inFlight() const { return submitted_; }
  // Wall time of the last capture's draw, s.
  [[nodiscard]] double drawSeconds() const { return draw_s_; }

 private:
  void run();

  TagDetector& detector_;
  const vision::PinholeCamera& intrinsics_;
  OffscreenRenderer& renderer_;
  double draw_s_ = 0.0;
  bool submitted_ = false;  // caller's side: submitted and not yet waited for
  std::mutex mutex_;
  std::condition_variable wake_;
  bool pending_ = false;  // guarded: a capture waits for, or is in, drawing and detection
  bool stop_ = false;     // guarded
  std::thread thread_;
};

}  // namespace servowalk::perception
