#include "servowalk/perception/detection_worker.hpp"

#include <chrono>
#include <stdexcept>

namespace servowalk::perception {

DetectionWorker::DetectionWorker(OffscreenRenderer& renderer, TagDetector& detector,
                                 const vision::PinholeCamera& intrinsics)
    : detector_(detector),
      intrinsics_(intrinsics),
      renderer_(renderer),
      thread_([this] { run(); }) {}

DetectionWorker::~DetectionWorker() {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    wake_.wait(lock, [this] { return !pending_; });
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void DetectionWorker::submit() {
  if (submitted_) {
    throw std::logic_error("DetectionWorker::submit: a capture is in flight");
  }
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    pending_ = true;
  }
  submitted_ = true;
  wake_.notify_all();
}

const TagDetection& DetectionWorker::wait() {
  std::unique_lock<std::mutex> lock(mutex_);
  wake_.wait(lock, [this] { return !pending_; });
  submitted_ = false;
  return detector_.last();
}

void DetectionWorker::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    wake_.wait(lock, [this] { return pending_ || stop_; });
    if (stop_) {
      return;
    }
    lock.unlock();
    const auto start = std::chrono::steady_clock::now();
    renderer_.draw();
    draw_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    detector_.detect(renderer_.gray(), intrinsics_);
    lock.lock();
    pending_ = false;
    wake_.notify_all();
  }
}

}  // namespace servowalk::perception
