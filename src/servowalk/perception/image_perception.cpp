#include "servowalk/perception/image_perception.hpp"

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "servowalk/perception/png_writer.hpp"

namespace servowalk::perception {

namespace {

using Clock = std::chrono::steady_clock;

int orDefault(int value, int fallback) {
  return value > 0 ? value : fallback;
}

// Angle of the relative rotation, robust near 0 and π.
double rotationAngle(const Eigen::Matrix3d& R) {
  return Eigen::AngleAxisd(Eigen::Quaterniond(R).normalized()).angle();
}

}  // namespace

ImagePerception::ImagePerception(sim::Simulation& simulation, const TaggedTargetSpec& target,
                                 const vision::PinholeCamera& camera,
                                 const ImagePerceptionOptions& options)
    : camera_(camera),
      options_(options),
      camera_id_(findCamera(simulation, options.camera_name)),
      truth_(simulation, target.name, camera,
             GroundTruthOptions{.rate_hz = options.rate_hz, .camera_name = options.camera_name}),
      renderer_(simulation, orDefault(options.width, camera.width),
                orDefault(options.height, camera.height)),
      image_camera_(renderer_.intrinsics(simulation, camera_id_)),
      detector_(target.tag_id, target.tag_size_m, options.detector),
      worker_(renderer_, detector_, image_camera_),
      schedule_(options.rate_hz, options.latency_s) {
  if (options.save_every < 0) {
    throw std::invalid_argument("image perception: save_every must be >= 0");
  }
  if (options.save_every > 0) {
    if (options.frame_dir.empty()) {
      throw std::invalid_argument("image perception: save_every needs a frame_dir");
    }
    std::filesystem::create_directories(options.frame_dir);
  }
  if (!options.log_path.empty()) {
    log_.open(options.log_path);
    if (!log_) {
      throw std::runtime_error(options.log_path + ": cannot open the perception log");
    }
    log_ << "index,stamp_s,detected,truth_visible,render_s,detect_s,pose_s,total_s,"
            "position_error_m,orientation_error_rad,pixel_error_px,decision_margin,"
            "reprojection_rms_px\n";
  }
}

ImagePerception::~ImagePerception() = default;

const vision::TargetObservation& ImagePerception::update(sim::Simulation& simulation) {
  // A capture in flight is finished when its result is due, or sooner when the next is due.
  const double t = simulation.time();
  if (schedule_.captureDue(t)) {
    finishInFlight();
    beginCapture(simulation);
  }
  if (worker_.inFlight() && schedule_.deliveredBy(pending_.stamp, t)) {
    schedule_.push(finishCapture());
  }
  return schedule_.delivered(t);
}

vision::TargetObservation ImagePerception::capture(sim::Simulation& simulation) {
  finishInFlight();
  beginCapture(simulation);
  return finishCapture();
}

void ImagePerception::finishInFlight() {
  if (worker_.inFlight()) {
    schedule_.push(finishCapture());
  }
}

void ImagePerception::beginCapture(sim::Simulation& simulation) {
  const Clock::time_point start = Clock::now();
  renderer_.updateScene(simulation, camera_id_);
  pending_.render_s = std::chrono::duration<double>(Clock::now() - start).count();
  pending_.stamp = simulation.time();
  pending_.truth = truth_.observeNow(simulation);
  worker_.submit();
}

vision::TargetObservation ImagePerception::finishCapture() {
  const TagDetection& detection = worker_.wait();
  pending_.render_s += worker_.drawSeconds();
  vision::TargetObservation observation;
  observation.stamp = pending_.stamp;
  if (detection.found) {
    observation.normalised = image_camera_.toNormalised(detection.centre_px);
    observation.pixel = camera_.toPixel(observation.normalised);
    observation.depth = detection.X_camera_target.p.z();
    observation.X_camera_target = detection.X_camera_target;
    observation.visible = observation.depth > kMinDepth_m && observation.normalised.allFinite();
  }
  if (!observation.visible) {
    observation = vision::TargetObservation{};
    observation.stamp = pending_.stamp;
  }
  record(observation, detection);
  return observation;
}

void ImagePerception::record(const vision::TargetObservation& observation,
                             const TagDetection& detection) {
  const vision::TargetObservation& truth = pending_.truth;
  record_ = ImageFrameRecord{};
  record_.index = frames_++;
  record_.stamp = observation.stamp;
  record_.detected = observation.visible;
  record_.render_s = pending_.render_s;
  record_.detect_s = detection.detect_s;
  record_.pose_s = detection.pose_s;
  record_.total_s = record_.render_s + record_.detect_s + record_.pose_s;
  record_.decision_margin = detection.decision_margin;
  record_.reprojection_rms_px = detection.reprojection_rms_px;
  record_.truth_visible = truth.visible;
  ++stats_.frames;
  stats_.detections += record_.detected ? 1 : 0;
  stats_.truth_visible += truth.visible ? 1 : 0;
  stats_.sum_total_s += record_.total_s;
  stats_.max_total_s = std::max(stats_.max_total_s, record_.total_s);
  if (record_.detected && truth.visible) {
    record_.position_error_m = (observation.X_camera_target.p - truth.X_camera_target.p).norm();
    record_.orientation_error_rad =
        rotationAngle(truth.X_camera_target.R.transpose() * observation.X_camera_target.R);
    record_.pixel_error_px = (observation.pixel - truth.pixel).norm();
    ++stats_.compared;
    stats_.sum_position_error_m += record_.position_error_m;
    stats_.sum_orientation_error_rad += record_.orientation_error_rad;
    stats_.sum_pixel_error_px += record_.pixel_error_px;
    stats_.max_position_error_m = std::max(stats_.max_position_error_m, record_.position_error_m);
    stats_.max_orientation_error_rad =
        std::max(stats_.max_orientation_error_rad, record_.orientation_error_rad);
    stats_.max_pixel_error_px = std::max(stats_.max_pixel_error_px, record_.pixel_error_px);
  }
  if (options_.save_every > 0 && record_.index % options_.save_every == 0) {
    saveFrame();
  }
  if (log_.is_open()) {
    logFrame();
  }
}

void ImagePerception::saveFrame() {
  char name[32];
  std::snprintf(name, sizeof(name), "frame_%06lld.png", static_cast<long long>(record_.index));
  std::string error;
  if (!writePng((std::filesystem::path(options_.frame_dir) / name).string(), renderer_.rgb().data(),
                renderer_.width(), renderer_.height(), PngChannels::kRgb, &error)) {
    throw std::runtime_error("image perception: " + error);
  }
}

void ImagePerception::logFrame() {
  const ImageFrameRecord& r = record_;
  log_ << r.index << ',' << r.stamp << ',' << int(r.detected) << ',' << int(r.truth_visible) << ','
       << r.render_s << ',' << r.detect_s << ',' << r.pose_s << ',' << r.total_s << ','
       << r.position_error_m << ',' << r.orientation_error_rad << ',' << r.pixel_error_px << ','
       << r.decision_margin << ',' << r.reprojection_rms_px << '\n';
}

}  // namespace servowalk::perception
