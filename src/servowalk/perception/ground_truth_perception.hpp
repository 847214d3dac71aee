#pragma once

#include <cstdint>
#include <random>
#include <string>

#include "servowalk/perception/observation_schedule.hpp"
#include "servowalk/perception/tagged_target.hpp"
#include "servowalk/sim/mjcf_writer.hpp"
#include "servowalk/sim/simulation.hpp"
#include "servowalk/vision/pinhole_camera.hpp"
#include "servowalk/vision/target_observation.hpp"

namespace servowalk::perception {

// The target as a perfect camera would see it: the target centre projected through `camera`,
// with the visibility rule both backends share (in front of the camera by more than
// kMinDepth_m and the centre inside the image). Noise-free; `stamp` copied.
inline constexpr double kMinDepth_m = 0.01;  // the scenes' near clipping plane (znear)
[[nodiscard]] vision::TargetObservation projectTarget(const model::SE3& X_camera_target,
                                                      const vision::PinholeCamera& camera,
                                                      double stamp);

// Options of the ground-truth backend (YAML: perception.ground_truth.*).
struct GroundTruthOptions {
  double rate_hz = 30.0;        // capture rate
  double latency_s = 0.0;       // delay from capture to delivery
  double pixel_noise_px = 0.0;  // σ of the zero-mean Gaussian added to each pixel coordinate
  std::uint64_t seed = 1;       // of the noise
  std::string camera_name = sim::kHeadCameraName;
};

// Ground-truth perception: at each capture, reads the head camera pose (MuJoCo's cam_xpos and
// cam_xmat, independent of our kinematics) and the target body pose from the simulator's data,
// and projects the target centre through the nominal camera. Pixel noise perturbs `pixel`, and
// `normalised` is recomputed from it; depth and X_camera_target stay exact. Visibility (FoV
// clipping) uses the noise-free centre. update() allocates nothing.
class GroundTruthPerception {
 public:
  // Throws config::LoadError if the scene lacks the target or the camera, and
  // std::invalid_argument for bad options.
  GroundTruthPerception(const sim::Simulation& simulation, const std::string& target_name,
                        const vision::PinholeCamera& camera, const GroundTruthOptions& options);

  // Call once a control tick, after the physics steps: captures if one is due at the
  // simulation's time and returns the observation delivered by then.
  const vision::TargetObservation& update(const sim::Simulation& simulation);
  [[nodiscard]] const vision::TargetObservation& latest() const { return schedule_.current(); }

  // The noise-free observation of the current simulator data, now (for error measurement).
  [[nodiscard]] vision::TargetObservation observeNow(const sim::Simulation& simulation) const;
  // X_camera_target of the current simulator data.
  [[nodiscard]] model::SE3 truePose(const sim::Simulation& simulation) const;

  [[nodiscard]] const vision::PinholeCamera& camera() const { return camera_; }
  [[nodiscard]] const ObservationSchedule& schedule() const { return schedule_; }

 private:
  TargetBody target_;
  int camera_id_;
  vision::PinholeCamera camera_;
  GroundTruthOptions options_;
  ObservationSchedule schedule_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> noise_{0.0, 1.0};
};

}  // namespace servowalk::perception
