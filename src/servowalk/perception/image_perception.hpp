#pragma once

#include <cstdint>
#include <fstream>
#include <memory>
#include <string>

#include "servowalk/perception/detection_worker.hpp"
#include "servowalk/perception/ground_truth_perception.hpp"
#include "servowalk/perception/observation_schedule.hpp"
#include "servowalk/perception/offscreen_renderer.hpp"
#include "servowalk/perception/tag_detector.hpp"
#include "servowalk/perception/tagged_target.hpp"
#include "servowalk/sim/simulation.hpp"
#include "servowalk/vision/pinhole_camera.hpp"
#include "servowalk/vision/target_observation.hpp"

namespace servowalk::perception {

// Options of the image backend (YAML: perception.image.*).
struct ImagePerceptionOptions {
  // Render size, px; 0 takes the nominal camera's. A smaller size keeps the field of view (the
  // intrinsics scale); it must fit the scene's offscreen buffer.
  int width = 0;
  int height = 0;
  double rate_hz = 30.0;   // capture rate
  double latency_s = 0.0;  // simulated delivery delay (the measured compute time is logged only)
  TagDetectorOptions detector;
  std::string camera_name = sim::kHeadCameraName;
  std::string frame_dir;  // where saved frames go (created if missing)
  int save_every = 0;     // save every Nth capture as frame_NNNNNN.png; 0: never
  std::string log_path;   // CSV of ImageFrameRecord, one row a capture; empty: none
};

// What one capture of the image backend did, measured against ground truth (the simulator's
// target and camera poses at the same instant). Errors are 0 unless both the detection and
// the ground truth see the target.
struct ImageFrameRecord {
  std::int64_t index = 0;              // capture number, from 0
  double stamp = 0.0;                  // simulation time of the capture, s
  bool detected = false;               // the tag was found (the observation is visible)
  bool truth_visible = false;          // the ground-truth backend would see the target centre
  double render_s = 0.0;               // wall time: scene update, draw and read back, s
  double detect_s = 0.0;               // AprilTag detection and corner refinement, s
  double pose_s = 0.0;                 // pose estimation, s
  double total_s = 0.0;                // render_s + detect_s + pose_s: its compute latency, s
  double position_error_m = 0.0;       // |p_est - p_true| of the tag centre in the camera
  double orientation_error_rad = 0.0;  // angle of R_trueᵀ R_est
  double pixel_error_px = 0.0;         // |pixel_est - pixel_true|, nominal camera pixels
  double decision_margin = 0.0;
  double reprojection_rms_px = 0.0;
};

// Running statistics of the image backend over its captures.
struct ImagePerceptionStats {
  std::int64_t frames = 0;
  std::int64_t detections = 0;
  std::int64_t truth_visible = 0;  // captures where ground truth saw the target
  std::int64_t compared = 0;       // captures with both (the error statistics' count)
  double max_position_error_m = 0.0;
  double max_orientation_error_rad = 0.0;
  double max_pixel_error_px = 0.0;
  double sum_position_error_m = 0.0;
  double sum_orientation_error_rad = 0.0;
  double sum_pixel_error_px = 0.0;
  double sum_total_s = 0.0;
  double max_total_s = 0.0;
};

// Image perception: renders the head camera headless (OffscreenRenderer), finds the target's
// AprilTag (TagDetector) and fills the observation: pixel and normalised point from the
// detected tag centre (diagonal intersection), depth and X_camera_target from the tag pose.
// `pixel` is in the nominal camera's pixels (the one given at construction, as the
// ground-truth backend reports), whatever the render size. No detection: visible = false,
// and nothing in an observation is ever NaN.
class ImagePerception {
 public:
  // Throws config::LoadError (scene lacks target or camera) or std::runtime_error /
  // std::invalid_argument (rendering context, options).
  ImagePerception(sim::Simulation& simulation, const TaggedTargetSpec& target,
                  const vision::PinholeCamera& camera, const ImagePerceptionOptions& options);
  ~ImagePerception();
  ImagePerception(const ImagePerception&) = delete;
  ImagePerception& operator=(const ImagePerception&) = delete;

  // Call once a control tick, after the physics steps: captures if one is due at the
  // simulation's time and returns the observation delivered by then. A capture updates the
  // scene on the calling thread and is drawn and detected on the DetectionWorker's; the caller
  // waits for it only when its result is due (latency_s after the capture) or the next
  // capture is.
  const vision::TargetObservation& update(sim::Simulation& simulation);
  [[nodiscard]] const vision::TargetObservation& latest() const { return schedule_.current(); }
  [[nodiscard]] const ObservationSchedule& schedule() const { return schedule_; }

  // One capture now, outside the schedule (tests, benchmark), waited for; recorded and logged
  // like any.
  vision::TargetObservation capture(sim::Simulation& simulation);

  [[nodiscard]] const ImageFrameRecord& lastFrame() const { return record_; }
  [[nodiscard]] const ImagePerceptionStats& stats() const { return stats_; }
  [[nodiscard]] const TagDetection& lastDetection() const { return detector_.last(); }
  [[nodiscard]] const OffscreenRenderer& renderer() const { return renderer_; }
  // The pinhole model of the rendered image (render size).
  [[nodiscard]] const vision::PinholeCamera& imageIntrinsics() const { return image_camera_; }
  [[nodiscard]] const GroundTruthPerception& groundTruth() const { return truth_; }

 private:
  // A capture between its render and its detection's result.
  struct PendingCapture {
    double stamp = 0.0;               // simulation time of the capture, s
    double render_s = 0.0;            // wall time of its render, s
    vision::TargetObservation truth;  // ground truth at the capture
  };

  void beginCapture(sim::Simulation& simulation);
  vision::TargetObservation finishCapture();
  // Finishes the capture in flight, if any, into the schedule.
  void finishInFlight();
  void record(const vision::TargetObservation& observation, const TagDetection& detection);
  void saveFrame();
  void logFrame();

  vision::PinholeCamera camera_;
  ImagePerceptionOptions options_;
  int camera_id_;
  GroundTruthPerception truth_;  // noise-free, for the error records
  OffscreenRenderer renderer_;
  vision::PinholeCamera image_camera_;
  TagDetector detector_;
  DetectionWorker worker_;
  PendingCapture pending_;
  ObservationSchedule schedule_;
  ImageFrameRecord record_;
  ImagePerceptionStats stats_;
  std::int64_t frames_ = 0;
  std::ofstream log_;
};

}  // namespace servowalk::perception
