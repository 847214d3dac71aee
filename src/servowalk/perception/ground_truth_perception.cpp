#include "servowalk/perception/ground_truth_perception.hpp"

#include <cmath>
#include <stdexcept>

namespace servowalk::perception {

vision::TargetObservation projectTarget(const model::SE3& X_camera_target,
                                        const vision::PinholeCamera& camera, double stamp) {
  vision::TargetObservation observation;
  observation.stamp = stamp;
  const Eigen::Vector3d& p = X_camera_target.p;
  if (!X_camera_target.p.allFinite() || !X_camera_target.R.allFinite() || p.z() <= kMinDepth_m) {
    return observation;
  }
  observation.normalised = p.head<2>() / p.z();
  observation.pixel = camera.toPixel(observation.normalised);
  observation.depth = p.z();
  observation.X_camera_target = X_camera_target;
  observation.visible = camera.inImage(observation.pixel);
  return observation;
}

GroundTruthPerception::GroundTruthPerception(const sim::Simulation& simulation,
                                             const std::string& target_name,
                                             const vision::PinholeCamera& camera,
                                             const GroundTruthOptions& options)
    : target_(simulation, target_name),
      camera_id_(findCamera(simulation, options.camera_name)),
      camera_(camera),
      options_(options),
      schedule_(options.rate_hz, options.latency_s),
      rng_(options.seed) {
  if (!(options.pixel_noise_px >= 0.0) || !std::isfinite(options.pixel_noise_px)) {
    throw std::invalid_argument("ground-truth perception: pixel_noise_px must be non-negative");
  }
  if (camera.width <= 0 || camera.height <= 0 || !(camera.fx > 0.0) || !(camera.fy > 0.0)) {
    throw std::invalid_argument("ground-truth perception: the camera has no valid intrinsics");
  }
}

model::SE3 GroundTruthPerception::truePose(const sim::Simulation& simulation) const {
  return opticalCameraPose(simulation, camera_id_).inverse() * target_.pose(simulation);
}

vision::TargetObservation GroundTruthPerception::observeNow(
    const sim::Simulation& simulation) const {
  return projectTarget(truePose(simulation), camera_, simulation.time());
}

const vision::TargetObservation& GroundTruthPerception::update(const sim::Simulation& simulation) {
  const double t = simulation.time();
  if (schedule_.captureDue(t)) {
    vision::TargetObservation observation = observeNow(simulation);
    if (observation.visible && options_.pixel_noise_px > 0.0) {
      observation.pixel.x() += options_.pixel_noise_px * noise_(rng_);
      observation.pixel.y() += options_.pixel_noise_px * noise_(rng_);
      observation.normalised = camera_.toNormalised(observation.pixel);
    }
    schedule_.push(observation);
  }
  return schedule_.delivered(t);
}

}  // namespace servowalk::perception
