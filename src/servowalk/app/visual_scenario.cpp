#include "servowalk/app/visual_scenario.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "servowalk/app/yaml_pose.hpp"

namespace servowalk::app {

namespace {

constexpr double kMaxTime = 3600.0;  // s

Interval readInterval(const config::YamlReader& interval) {
  return {interval.number("start", 0.0, kMaxTime), interval.number("duration", 0.0, kMaxTime)};
}

// The tag frame of a target whose tagged face (z) looks horizontally along `yaw` (rad, world),
// y up.
Eigen::Matrix3d faceLookingAlong(double yaw) {
  Eigen::Matrix3d R;
  R.col(2) = Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0.0);
  R.col(1) = Eigen::Vector3d::UnitZ();
  R.col(0) = R.col(1).cross(R.col(2));
  return R;
}

// The target's pose from `position` (and `rpy_deg`), or its position from `polar`: [range m,
// bearing rad, height m] from the world's origin (the robot's start), the bearing from +x.
model::SE3 readPlacement(const config::YamlReader& target) {
  if (!target.has("polar")) {
    return readPose(target, 20.0);
  }
  for (const char* key : {"position", "rpy_deg"}) {
    if (target.has(key)) {
      target.fail("polar", std::string("give either polar or ") + key);
    }
  }
  const Eigen::Vector3d polar = target.vector("polar", 3, -20.0, 20.0);
  if (polar.x() < 0.0) {
    target.fail("polar", "its range (the first number) must not be negative");
  }
  model::SE3 X;
  X.p =
      Eigen::Vector3d(polar.x() * std::cos(polar.y()), polar.x() * std::sin(polar.y()), polar.z());
  return X;
}

Target readTarget(const config::YamlReader& target) {
  Target out;
  out.X_world_target = readPlacement(target);
  if (target.has("yaw")) {
    if (target.has("rpy_deg")) {
      target.fail("yaw", "give either yaw or rpy_deg");
    }
    out.X_world_target.R = faceLookingAlong(target.number("yaw", -10.0, 10.0));
  } else if (!target.has("rpy_deg")) {
    const Eigen::Vector3d& p = out.X_world_target.p;
    out.X_world_target.R = faceLookingAlong(std::atan2(-p.y(), -p.x()));
  }
  out.tag_size = target.numberOr("tag_size", out.tag_size, 0.01, 2.0);
  out.border = target.numberOr("border", out.border, 0.0, 1.0);
  if (out.border < out.tag_size / 8.0) {
    target.fail("border", "must be at least one tag cell (tag_size / 8) for the tag to decode");
  }
  out.tag_id = target.has("tag_id") ? target.integer("tag_id", 0, 586) : out.tag_id;
  if (target.has("motion")) {
    const config::YamlReader motion = target.child("motion");
    out.velocity_world = motion.vector("velocity", 3, -2.0, 2.0);
    out.moving = readInterval(motion);
  }
  if (target.has("hidden")) {
    out.hidden = readInterval(target.child("hidden"));
  }
  return out;
}

perception::GroundTruthOptions readGroundTruth(const config::YamlReader& truth) {
  perception::GroundTruthOptions out;
  out.rate_hz = truth.numberOr("rate_hz", out.rate_hz, 0.1, 1000.0);
  out.latency_s = truth.numberOr("latency_s", out.latency_s, 0.0, 1.0);
  out.pixel_noise_px = truth.numberOr("pixel_noise_px", out.pixel_noise_px, 0.0, 100.0);
  out.seed = truth.has("seed") ? truth.integer("seed", 0, 1 << 30) : out.seed;
  return out;
}

perception::ImagePerceptionOptions readImage(const config::YamlReader& image) {
  perception::ImagePerceptionOptions out;
  out.width = image.has("width") ? image.integer("width", 16, 640) : out.width;
  out.height = image.has("height") ? image.integer("height", 16, 480) : out.height;
  if ((out.width == 0) != (out.height == 0)) {
    image.fail(out.width == 0 ? "width" : "height", "give both width and height, or neither");
  }
  out.rate_hz = image.numberOr("rate_hz", out.rate_hz, 0.1, 200.0);
  out.latency_s = image.numberOr("latency_s", out.latency_s, 0.0, 1.0);
  out.save_every = image.has("save_every") ? image.integer("save_every", 0, 1000000) : 0;
  out.detector.quad_decimate =
      static_cast<float>(image.numberOr("quad_decimate", out.detector.quad_decimate, 1.0, 4.0));
  out.detector.threads =
      image.has("threads") ? image.integer("threads", 1, 64) : out.detector.threads;
  out.detector.min_white_black_diff = image.has("min_white_black_diff")
                                          ? image.integer("min_white_black_diff", 0, 255)
                                          : out.detector.min_white_black_diff;
  out.detector.retry_full_resolution =
      image.booleanOr("retry_full_resolution", out.detector.retry_full_resolution);
  return out;
}

Perception readPerception(const config::YamlReader& perception,
                          vision::TargetTracker::Settings& tracker) {
  Perception out;
  out.backend = perception.choice("backend", {"ground_truth", "image"}) == "image"
                    ? PerceptionBackend::kImage
                    : PerceptionBackend::kGroundTruth;
  if (perception.has("ground_truth")) {
    out.ground_truth = readGroundTruth(perception.child("ground_truth"));
  }
  if (perception.has("image")) {
    out.image = readImage(perception.child("image"));
  }
  tracker.lost_after = perception.numberOr("lost_after", tracker.lost_after, 0.01, 60.0);
  tracker.velocity_time_constant =
      perception.numberOr("velocity_time_constant", tracker.velocity_time_constant, 0.001, 60.0);
  tracker.extrapolate_for =
      perception.numberOr("extrapolate_for", tracker.extrapolate_for, 0.0, 60.0);
  return out;
}

wbc::TaskSetting readGains(const config::YamlReader& task, const wbc::TaskSetting& fallback) {
  return {task.numberOr("stiffness", fallback.stiffness, 0.0, 1e5),
          task.numberOr("weight", fallback.weight, 0.0, 1e6)};
}

control::GazeSettings readGaze(const config::YamlReader& gaze) {
  control::GazeSettings out;
  out.start = gaze.numberOr("start", out.start, 0.0, kMaxTime);
  if (gaze.has("desired_px")) {
    out.desired = gaze.vector("desired_px", 2, -1e4, 1e4);
  }
  out.gains = readGains(gaze, out.gains);
  return out;
}

control::HandServoSettings readHandPbvs(const config::YamlReader& pbvs) {
  control::HandServoSettings out;
  out.hand =
      pbvs.choice("hand", {"left", "right"}) == "left" ? wbc::Foot::kLeft : wbc::Foot::kRight;
  out.start = pbvs.numberOr("start", out.start, 0.0, kMaxTime);
  out.X_target_desired = readPose(pbvs.child("grasp"), 2.0);
  out.gains = readGains(pbvs, out.gains);
  return out;
}

control::CouplingSupervisorSettings readCoupling(const config::YamlReader& coupling) {
  control::CouplingSupervisorSettings out;
  coupling::CouplingSettings& law = out.law;
  law.k_v = coupling.numberOr("k_v", law.k_v, 0.0, 10.0);
  law.k_theta = coupling.numberOr("k_theta", law.k_theta, 0.0, 10.0);
  law.t_x_limit = coupling.numberOr("t_x_limit", law.t_x_limit, 1e-3, 10.0);
  law.theta_limit = coupling.numberOr("theta_limit", law.theta_limit, 1e-3, std::numbers::pi);
  law.start_t_x = coupling.numberOr("start_t_x", law.start_t_x, 0.0, 10.0);
  law.start_theta = coupling.numberOr("start_theta", law.start_theta, 0.0, std::numbers::pi);
  law.stop_t_x = coupling.numberOr("stop_t_x", law.stop_t_x, 0.0, 10.0);
  law.stop_theta = coupling.numberOr("stop_theta", law.stop_theta, 0.0, std::numbers::pi);
  if (law.stop_t_x > law.start_t_x) {
    coupling.fail("stop_t_x", "must be at most start_t_x (the dead zone's hysteresis)");
  }
  if (law.stop_theta > law.start_theta) {
    coupling.fail("stop_theta", "must be at most start_theta (the dead zone's hysteresis)");
  }
  out.reach_distance = coupling.numberOr("reach_distance", out.reach_distance, 0.0, 2.0);
  out.max_acceleration = coupling.numberOr("max_acceleration", out.max_acceleration, 1e-3, 100.0);
  out.max_yaw_acceleration =
      coupling.numberOr("max_yaw_acceleration", out.max_yaw_acceleration, 1e-3, 100.0);
  out.search_yaw_rate = coupling.numberOr("search_yaw_rate", out.search_yaw_rate, -1.0, 1.0);
  out.search_angle = coupling.numberOr("search_angle", out.search_angle, 0.0, 100.0);
  out.scan.yaw = coupling.numberOr("search_head_yaw", out.scan.yaw, 0.0, std::numbers::pi);
  out.scan.look_up = coupling.numberOr("search_look_up", out.scan.look_up, 0.0, 1.5);
  out.scan.rate = coupling.numberOr("search_head_rate", out.scan.rate, 0.01, 10.0);
  if (coupling.has("heading_error")) {
    out.heading_error = coupling.choice("heading_error", {"bearing", "gaze"}) == "bearing"
                            ? control::HeadingError::kBearing
                            : control::HeadingError::kGaze;
  }
  out.braking_deceleration =
      coupling.numberOr("braking_deceleration", out.braking_deceleration, 0.0, 10.0);
  out.reach_while_walking =
      coupling.numberOr("reach_while_walking", out.reach_while_walking, 0.0, 10.0);
  out.target_velocity_feedforward =
      coupling.numberOr("target_velocity_feedforward", out.target_velocity_feedforward, 0.0, 1.0);
  out.moving_speed = coupling.numberOr("moving_speed", out.moving_speed, 0.0, 10.0);
  if (coupling.has("face_alignment")) {
    const config::YamlReader face = coupling.child("face_alignment");
    auto& alignment = out.face_alignment;
    alignment.gain = face.numberOr("gain", alignment.gain, 0.0, 10.0);
    alignment.limit = face.numberOr("limit", alignment.limit, 0.0, 1.0);
    alignment.tolerance = face.numberOr("tolerance", alignment.tolerance, 0.0, 1.0);
  }
  return out;
}

VisualCriteria readVisualCriteria(const config::YamlReader& criteria) {
  VisualCriteria out;
  out.max_hand_position_error =
      criteria.numberOr("max_hand_position_error", out.max_hand_position_error, 0.0, 10.0);
  out.max_hand_orientation_error = criteria.numberOr(
      "max_hand_orientation_error", out.max_hand_orientation_error, 0.0, std::numbers::pi);
  out.max_gaze_error_px = criteria.numberOr("max_gaze_error_px", out.max_gaze_error_px, 0.0, 1e4);
  out.max_settling_time =
      criteria.numberOr("max_settling_time", out.max_settling_time, 0.0, kMaxTime);
  return out;
}

}  // namespace

model::SE3 Target::poseAt(double t) const {
  const double moved = std::clamp(t - moving.start, 0.0, moving.duration);
  model::SE3 X = X_world_target;
  X.p += moved * velocity_world;
  return X;
}

std::optional<Visual> readVisual(const config::YamlReader& scenario,
                                 control::VisualWalkingSettings& controller) {
  const bool has_tasks = scenario.has("tasks");
  const bool gaze = has_tasks && scenario.child("tasks").has("gaze");
  const bool pbvs = has_tasks && scenario.child("tasks").has("hand_pbvs");
  if (!gaze && !pbvs) {
    for (const char* key : {"target", "perception"}) {
      if (scenario.has(key)) {
        scenario.fail(key, "needs tasks.gaze or tasks.hand_pbvs to servo to it");
      }
    }
    return std::nullopt;
  }
  for (const char* key : {"target", "perception"}) {
    if (!scenario.has(key)) {
      scenario.fail(key, "is required by tasks.gaze and tasks.hand_pbvs");
    }
  }
  Visual out;
  out.target = readTarget(scenario.child("target"));
  control::VisualServoSettings& servo = controller.visual.emplace();
  out.perception = readPerception(scenario.child("perception"), servo.tracker);
  const config::YamlReader tasks = scenario.child("tasks");
  if (gaze) {
    servo.gaze = readGaze(tasks.child("gaze"));
  }
  if (pbvs) {
    servo.hand = readHandPbvs(tasks.child("hand_pbvs"));
  }
  if (tasks.has("coupling")) {
    if (!gaze || !pbvs) {
      tasks.fail("coupling", "needs both tasks.gaze and tasks.hand_pbvs");
    }
    if (!tasks.has("walk")) {
      tasks.fail("coupling", "needs tasks.walk (its pattern generator settings)");
    }
    controller.coupling = readCoupling(tasks.child("coupling"));
  }
  if (scenario.has("criteria")) {
    out.criteria = readVisualCriteria(scenario.child("criteria"));
  }
  return out;
}

}  // namespace servowalk::app
