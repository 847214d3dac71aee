#include "servowalk/app/scenario.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>

#include "servowalk/app/yaml_pose.hpp"
#include "servowalk/config/load_error.hpp"
#include "servowalk/config/yaml_reader.hpp"
#include "servowalk/control/walking_timing.hpp"

namespace servowalk::app {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

void applyOverrides(config::YamlReader& reader, const std::vector<std::string>& overrides) {
  for (const std::string& assignment : overrides) {
    const std::size_t equals = assignment.find('=');
    if (equals == std::string::npos || equals == 0) {
      throw config::LoadError(reader.file(), assignment, "--set needs dotted.key=value");
    }
    reader.override(assignment.substr(0, equals), assignment.substr(equals + 1));
  }
}

sim::SceneOptions readPhysics(const config::YamlReader& physics) {
  sim::SceneOptions options;
  options.timestep = physics.number("timestep", 1e-5, 0.01);
  const std::string integrator = physics.choice("integrator", {"Euler", "RK4", "implicit"});
  options.integrator = integrator == "RK4"        ? sim::Integrator::kRk4
                       : integrator == "implicit" ? sim::Integrator::kImplicit
                                                  : sim::Integrator::kEuler;
  const bool all_geoms =
      physics.has("floor_collision") && physics.choice("floor_collision", {"feet", "all"}) == "all";
  options.floor_collision =
      all_geoms ? sim::FloorCollision::kAllGeoms : sim::FloorCollision::kFeetOnly;
  return options;
}

Criteria readCriteria(const config::YamlReader& criteria) {
  Criteria out;
  out.max_com_drift = criteria.numberOr("max_com_drift", out.max_com_drift, 0.0, 1.0);
  out.settle_time = criteria.numberOr("settle_time", out.settle_time, 0.0, 60.0);
  out.min_zmp_margin = criteria.numberOr("min_zmp_margin", out.min_zmp_margin, -kInfinity, 1.0);
  out.fall_com_height_ratio =
      criteria.numberOr("fall_com_height_ratio", out.fall_com_height_ratio, 0.0, 1.0);
  out.max_qp_failures = criteria.has("max_qp_failures")
                            ? criteria.integer("max_qp_failures", 0, 1000000)
                            : out.max_qp_failures;
  out.max_com_rms_error = criteria.numberOr("max_com_rms_error", out.max_com_rms_error, 0.0, 1.0);
  out.max_reach_position_error =
      criteria.numberOr("max_reach_position_error", out.max_reach_position_error, 0.0, 1.0);
  out.max_reach_orientation_error = criteria.numberOr(
      "max_reach_orientation_error", out.max_reach_orientation_error, 0.0, std::numbers::pi);
  out.force_jump_tolerance =
      criteria.numberOr("force_jump_tolerance", out.force_jump_tolerance, 0.0, 1e4);
  out.max_velocity_error_ratio =
      criteria.numberOr("max_velocity_error_ratio", out.max_velocity_error_ratio, 0.0, 10.0);
  out.max_foot_slip = criteria.numberOr("max_foot_slip", out.max_foot_slip, 0.0, 1.0);
  out.max_final_com_offset =
      criteria.numberOr("max_final_com_offset", out.max_final_com_offset, 0.0, 10.0);
  return out;
}

wbc::TaskSetting readTaskSetting(const config::YamlReader& parent, const std::string& key,
                                 const wbc::TaskSetting& fallback, std::set<std::string>& given) {
  if (!parent.has(key)) {
    return fallback;
  }
  const config::YamlReader task = parent.child(key);
  for (const char* field : {"stiffness", "weight"}) {
    if (task.has(field)) {
      given.insert(key + "." + field);
    }
  }
  return {task.numberOr("stiffness", fallback.stiffness, 0.0, 1e5),
          task.numberOr("weight", fallback.weight, 0.0, 1e6)};
}

wbc::ControllerSettings readController(const config::YamlReader& controller,
                                       std::set<std::string>& given) {
  wbc::ControllerSettings out;
  out.posture = readTaskSetting(controller, "posture", out.posture, given);
  out.com = readTaskSetting(controller, "com", out.com, given);
  out.foot = readTaskSetting(controller, "foot", out.foot, given);
  out.torso = readTaskSetting(controller, "torso", out.torso, given);
  out.pelvis = readTaskSetting(controller, "pelvis", out.pelvis, given);
  out.hand = readTaskSetting(controller, "hand", {out.hand.stiffness, 1000.0}, given);
  out.contact_ramp_time =
      controller.numberOr("contact_ramp_time", out.contact_ramp_time, 0.005, 5.0);
  out.qp.contact_damping =
      controller.numberOr("contact_damping", out.qp.contact_damping, 0.0, 1000.0);
  out.base_correction = controller.numberOr("base_correction", out.base_correction, 0.0, 1.0);
  out.torque_feedback_ratio =
      controller.numberOr("torque_feedback_ratio", out.torque_feedback_ratio, 0.0, 1.0);
  return out;
}

int readAxis(const config::YamlReader& reader, const std::string& key) {
  return reader.choice(key, {"x", "y"}) == "x" ? 0 : 1;
}

wbc::Foot readSide(const config::YamlReader& reader, const std::string& key) {
  return reader.choice(key, {"left", "right"}) == "left" ? wbc::Foot::kLeft : wbc::Foot::kRight;
}

ComSway readSway(const config::YamlReader& sway) {
  ComSway out;
  out.amplitude = sway.number("amplitude", 0.0, 0.2);
  out.frequency = sway.number("frequency", 0.0, 5.0);
  out.axis = readAxis(sway, "axis");
  out.start = sway.numberOr("start", out.start, 0.0, 3600.0);
  out.duration = sway.number("duration", 0.0, 3600.0);
  out.fade = sway.numberOr("fade", out.fade, 0.0, 60.0);
  if (2.0 * out.fade > out.duration) {
    sway.fail("fade", "must be at most half of duration");
  }
  return out;
}

Reach readReach(const config::YamlReader& reach) {
  Reach out;
  out.hand = readSide(reach, "hand");
  out.start = reach.numberOr("start", out.start, 0.0, 3600.0);
  out.move_time = reach.numberOr("move_time", out.move_time, 0.05, 60.0);
  const config::YamlReader targets = reach.child("targets");
  for (const config::YamlReader& element : targets.elements()) {
    ReachTarget target;
    target.p_world_target = element.vector("position", 3, -5.0, 5.0);
    if (element.has("rpy_deg")) {
      target.R_world_target = readRotationRpyDeg(element, "rpy_deg");
    }
    target.duration = element.number("duration", 0.0, 3600.0);
    if (target.duration < out.move_time) {
      element.fail("duration", "must be at least move_time");
    }
    out.targets.push_back(target);
  }
  if (out.targets.empty()) {
    reach.fail("targets", "needs at least one target");
  }
  return out;
}

FootLift readFootLift(const config::YamlReader& lift) {
  FootLift out;
  out.foot = readSide(lift, "foot");
  out.height = lift.number("height", 0.0, 0.3);
  out.start = lift.numberOr("start", out.start, 0.0, 3600.0);
  out.shift_time = lift.numberOr("shift_time", out.shift_time, 0.1, 60.0);
  out.lift_time = lift.numberOr("lift_time", out.lift_time, 0.1, 60.0);
  out.hold_time = lift.numberOr("hold_time", out.hold_time, 0.0, 60.0);
  out.support_offset = lift.numberOr("support_offset", out.support_offset, -0.1, 0.1);
  return out;
}

// tasks.walk.reachable: five vertices [x, y] (m) of a convex, counter-clockwise pentagon on
// the left of the support foot (y > 0).
std::array<Eigen::Vector2d, 5> readReachable(const config::YamlReader& walk) {
  const std::vector<config::YamlReader> vertices = walk.child("reachable").elements();
  std::array<Eigen::Vector2d, 5> out;
  if (vertices.size() != out.size()) {
    walk.fail("reachable", "must list 5 vertices [x, y]");
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    const std::vector<config::YamlReader> xy = vertices[i].elements();
    if (xy.size() != 2) {
      walk.fail("reachable", "vertex " + std::to_string(i + 1) + " must be [x, y]");
    }
    out[i] = {xy[0].asNumber(-1.0, 1.0), xy[1].asNumber(1e-3, 1.0)};
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    const Eigen::Vector2d edge = out[(i + 1) % out.size()] - out[i];
    const Eigen::Vector2d next = out[(i + 2) % out.size()] - out[(i + 1) % out.size()];
    if (edge.x() * next.y() - edge.y() * next.x() <= 0.0) {
      walk.fail("reachable", "must be a convex pentagon, its vertices counter-clockwise");
    }
  }
  return out;
}

Walk readWalkScript(const config::YamlReader& walk) {
  Walk out;
  out.start = walk.numberOr("start", out.start, 0.0, 3600.0);
  const std::vector<config::YamlReader> segments =
      walk.has("segments") ? walk.child("segments").elements() : std::vector<config::YamlReader>{};
  for (const config::YamlReader& element : segments) {
    WalkSegment segment;
    const Eigen::VectorXd velocity = element.vector("velocity", 3, -2.0, 2.0);
    segment.velocity = velocity;
    segment.duration = element.number("duration", 0.0, 3600.0);
    segment.measure = element.numberOr("measure", segment.duration / 2.0, 0.0, 3600.0);
    if (segment.measure > segment.duration) {
      element.fail("measure", "must be at most duration");
    }
    out.segments.push_back(segment);
  }
  if (walk.has("push")) {
    const config::YamlReader push = walk.child("push");
    WalkPush p;
    p.force_world = push.vector("force", 3, -1e4, 1e4);
    p.start = push.number("start", 0.0, 3600.0);
    p.duration = push.number("duration", 0.0, 60.0);
    out.push = p;
  }
  return out;
}

control::WalkingSettings readWalking(const config::YamlReader& walk) {
  control::WalkingSettings out;
  out.step_height = walk.numberOr("step_height", out.step_height, 0.0, 0.3);
  out.landing_height = walk.numberOr("landing_height", out.landing_height, 0.0, 0.05);
  out.landing_speed = walk.numberOr("landing_speed", out.landing_speed, 1e-4, 1.0);
  out.stop_steps = walk.has("stop_steps") ? walk.integer("stop_steps", 1, 20) : out.stop_steps;
  out.max_relative_yaw = walk.numberOr("max_relative_yaw", out.max_relative_yaw, 0.0, 1.5);
  out.ending_time = walk.numberOr("ending_time", out.ending_time, 0.05, 60.0);
  out.mpc_period = walk.numberOr("mpc_period", out.mpc_period, 0.01, 1.0);
  out.step_time = walk.numberOr("step_time", out.step_time, 0.02, 10.0);
  out.horizon = walk.has("horizon") ? walk.integer("horizon", 2, 100) : out.horizon;
  out.velocity_weight = walk.numberOr("velocity_weight", out.velocity_weight, 0.0, 1e6);
  out.velocity_window = walk.has("velocity_window")
                            ? walk.integer("velocity_window", 1, out.horizon)
                            : out.velocity_window;
  out.zmp_weight = walk.numberOr("zmp_weight", out.zmp_weight, 0.0, 1e6);
  out.jerk_weight = walk.numberOr("jerk_weight", out.jerk_weight, 1e-12, 1e6);
  out.lateral_step_weight = walk.numberOr("lateral_step_weight", out.lateral_step_weight, 0.0, 1e6);
  out.freeze_time = walk.numberOr("freeze_time", out.freeze_time, 0.0, out.step_time);
  if (walk.has("reachable")) {
    out.reachable = readReachable(walk);
  }
  out.zmp_margin_x = walk.numberOr("zmp_margin_x", out.zmp_margin_x, 0.0, 0.1);
  out.zmp_margin_y = walk.numberOr("zmp_margin_y", out.zmp_margin_y, 0.0, 0.06);
  if (walk.has("com_height")) {
    out.com_height = walk.number("com_height", 0.1, 3.0);
  }
  if (walk.has("feet_distance")) {
    out.feet_distance = walk.number("feet_distance", 0.0, 1.0);
  }
  out.reanchor_dcm_error = walk.numberOr("reanchor_dcm_error", out.reanchor_dcm_error, 0.0, 1.0);
  out.reanchor_share = walk.numberOr("reanchor_share", out.reanchor_share, 0.0, 1.0);
  out.max_touchdown_delay =
      walk.numberOr("max_touchdown_delay", out.max_touchdown_delay, 0.0, 1.0);
  if (walk.has("com_feedback")) {
    const std::string feedback = walk.choice("com_feedback", {"model", "measured", "none"});
    out.com_feedback = feedback == "model"      ? control::ComFeedback::kModel
                       : feedback == "measured" ? control::ComFeedback::kMeasured
                                                : control::ComFeedback::kNone;
  }
  return out;
}

// tasks.walk.stabilizer: the walking stabiliser's gains (control::StabilizerSettings).
control::StabilizerSettings readStabilizer(const config::YamlReader& node) {
  control::StabilizerSettings out;
  out.dcm_gain = node.numberOr("dcm_gain", out.dcm_gain, 0.0, 20.0);
  out.dcm_integral_gain = node.numberOr("dcm_integral_gain", out.dcm_integral_gain, 0.0, 100.0);
  out.dcm_integral_time_constant =
      node.numberOr("dcm_integral_time_constant", out.dcm_integral_time_constant, 0.01, 1000.0);
  out.cop_admittance = node.numberOr("cop_admittance", out.cop_admittance, 0.0, 1.0);
  out.force_difference_admittance =
      node.numberOr("force_difference_admittance", out.force_difference_admittance, 0.0, 0.01);
  out.leak_time_constant =
      node.numberOr("leak_time_constant", out.leak_time_constant, 0.005, 100.0);
  out.max_foot_rotation = node.numberOr("max_foot_rotation", out.max_foot_rotation, 0.0, 1.0);
  out.swing_feedback = node.numberOr("swing_feedback", out.swing_feedback, 0.0, 1000.0);
  out.swing_rate_feedback =
      node.numberOr("swing_rate_feedback", out.swing_rate_feedback, 0.0, 1e5);
  out.swing_proportional = node.numberOr("swing_proportional", out.swing_proportional, 0.0, 10.0);
  out.max_rotation_rate = node.numberOr("max_rotation_rate", out.max_rotation_rate, 0.0, 10.0);
  out.landing_speed = node.numberOr("landing_speed", out.landing_speed, 0.0, 1.0);
  out.touchdown_weight_share =
      node.numberOr("touchdown_weight_share", out.touchdown_weight_share, 0.0, 1.0);
  out.touchdown_height = node.numberOr("touchdown_height", out.touchdown_height, 0.0, 0.1);
  out.max_height_difference =
      node.numberOr("max_height_difference", out.max_height_difference, 0.0, 0.2);
  control::WrenchDistributionSettings& distribution = out.distribution;
  distribution.net_wrench_weight =
      node.numberOr("net_wrench_weight", distribution.net_wrench_weight, 0.0, 1e8);
  distribution.ankle_torque_weight =
      node.numberOr("ankle_torque_weight", distribution.ankle_torque_weight, 0.0, 1e8);
  distribution.pressure_weight =
      node.numberOr("pressure_weight", distribution.pressure_weight, 0.0, 1e8);
  distribution.cop_margin = node.numberOr("cop_margin", distribution.cop_margin, 0.0, 0.1);
  return out;
}

Tasks readTasks(const config::YamlReader& tasks, control::VisualWalkingSettings& controller) {
  Tasks out;
  if (tasks.has("com_sway")) {
    out.com_sway = readSway(tasks.child("com_sway"));
  }
  if (tasks.has("reach")) {
    out.reach = readReach(tasks.child("reach"));
  }
  if (tasks.has("foot_lift")) {
    out.foot_lift = readFootLift(tasks.child("foot_lift"));
  }
  if (tasks.has("walk")) {
    if (out.com_sway || out.foot_lift) {
      tasks.fail("walk", "cannot be combined with com_sway or foot_lift (both drive the CoM)");
    }
    out.walk = readWalkScript(tasks.child("walk"));
    controller.walking = readWalking(tasks.child("walk"));
    if (tasks.child("walk").has("stabilizer")) {
      controller.stabilizer = readStabilizer(tasks.child("walk").child("stabilizer"));
    }
  }
  return out;
}

ModelError readModelError(const config::YamlReader& error) {
  ModelError out;
  out.mass_scale = error.numberOr("mass_scale", out.mass_scale, 0.5, 2.0);
  out.mass_noise = error.numberOr("mass_noise", out.mass_noise, 0.0, 0.5);
  out.seed = error.has("seed") ? error.integer("seed", 0, 1 << 30) : out.seed;
  if (error.has("com_offset")) {
    out.com_offset = error.vector("com_offset", 3, -0.1, 0.1);
  }
  return out;
}

Outputs readOutputs(const config::YamlReader& outputs) {
  Outputs out;
  out.log = outputs.booleanOr("log", out.log);
  out.scene = outputs.booleanOr("scene", out.scene);
  out.progress = outputs.booleanOr("progress", out.progress);
  out.video = outputs.booleanOr("video", out.video);
  out.video_fps = outputs.numberOr("video_fps", out.video_fps, 1.0, 120.0);
  if (outputs.has("video_size")) {
    const Eigen::VectorXd size = outputs.vector("video_size", 2, 16.0, 1920.0);
    out.video_width = static_cast<int>(std::lround(size[0]));
    out.video_height = static_cast<int>(std::lround(size[1]));
    if (out.video_width % 2 != 0 || out.video_height % 2 != 0) {
      outputs.fail("video_size", "must be even (H.264 with 4:2:0 chroma)");
    }
  }
  if (outputs.has("video_camera")) {
    out.video_camera = outputs.vector("video_camera", 3, -100.0, 100.0);
  }
  out.screenshots = outputs.booleanOr("screenshots", out.screenshots);
  return out;
}

std::string resolveAgainst(const std::string& file, const std::string& relative) {
  const std::filesystem::path path(relative);
  if (path.is_absolute()) {
    return relative;
  }
  return (std::filesystem::path(file).parent_path() / path).lexically_normal().string();
}

}  // namespace

double Walk::segmentsDuration() const {
  double total = 0.0;
  for (const WalkSegment& segment : segments) {
    total += segment.duration;
  }
  return total;
}

bool Scenario::recordsPictures() const {
  return (outputs.video || outputs.screenshots) && !outputs.dir.empty();
}

int Scenario::stepsPerTick() const {
  return static_cast<int>(std::lround(control_period / physics.timestep));
}

Scenario loadScenario(const std::string& path, const std::vector<std::string>& overrides) {
  config::YamlReader reader = config::YamlReader::loadFile(path);
  applyOverrides(reader, overrides);
  Scenario scenario;
  scenario.file = path;
  scenario.robot_module = resolveAgainst(path, reader.string("robot"));
  scenario.mode = reader.choice("mode", {"position", "torque"});
  if (reader.has("state_source")) {
    scenario.state_from_sensors =
        reader.choice("state_source", {"sensors", "simulator"}) == "sensors";
  }
  scenario.duration = reader.number("duration", 0.0, 3600.0);
  scenario.physics = readPhysics(reader.child("physics"));
  const config::YamlReader control = reader.child("control");
  scenario.control_period = control.number("period", 1e-4, 0.1);
  const double ratio = scenario.control_period / scenario.physics.timestep;
  if (ratio < 1.0 - 1e-9 || std::abs(ratio - std::round(ratio)) > 1e-6) {
    control.fail("period", "must be a whole multiple of physics.timestep");
  }
  reader.child("initial").choice("posture", {"half_sitting"});
  if (reader.has("controller")) {
    const config::YamlReader controller = reader.child("controller");
    scenario.controller.whole_body = readController(controller, scenario.given_task_gains);
    scenario.feedforward_torque =
        controller.booleanOr("feedforward_torque", scenario.feedforward_torque);
    if (controller.has("friction")) {
      scenario.friction = controller.number("friction", 0.05, 2.0);
    }
  } else {
    scenario.controller.whole_body.hand.weight = 1000.0;
  }
  wbc::ControllerSettings& whole_body = scenario.controller.whole_body;
  whole_body.dt = scenario.control_period;
  whole_body.mode =
      scenario.mode == "torque" ? wbc::ControlMode::kTorque : wbc::ControlMode::kPosition;
  if (reader.has("tasks")) {
    const config::YamlReader tasks = reader.child("tasks");
    scenario.tasks = readTasks(tasks, scenario.controller);
    if (const auto& walk = scenario.controller.walking) {
      const config::YamlReader walk_reader = tasks.child("walk");
      if (const auto error = control::walkingTimingError(*walk, whole_body)) {
        walk_reader.fail(error->key, error->what);
      }
    }
  }
  if (scenario.controller.stabilizer && whole_body.mode != wbc::ControlMode::kPosition) {
    reader.child("tasks").child("walk").fail("stabilizer", "needs mode: position");
  }
  scenario.visual = readVisual(reader, scenario.controller);
  if (const auto& walk = scenario.tasks.walk) {
    const bool coupled = scenario.controller.coupling.has_value();
    if (coupled == !walk->segments.empty()) {
      reader.child("tasks").child("walk").fail(
          "segments", coupled ? "must be absent: tasks.coupling sets the walk's velocity"
                              : "needs at least one segment (or tasks.coupling)");
    }
  }
  const auto& reach = scenario.tasks.reach;
  const auto& servo = scenario.controller.visual;
  if (reach && servo && servo->hand && servo->hand->hand == reach->hand) {
    reader.child("tasks").fail("hand_pbvs", "drives the same hand as tasks.reach");
  }
  if (reader.has("model_error")) {
    scenario.model_error = readModelError(reader.child("model_error"));
  }
  if (reader.has("criteria")) {
    scenario.criteria = readCriteria(reader.child("criteria"));
  }
  if (reader.has("outputs")) {
    scenario.outputs = readOutputs(reader.child("outputs"));
  }
  reader.rejectUnknownKeys();
  return scenario;
}

void applyModuleTaskGains(const model::RobotModule& module, Scenario& scenario) {
  wbc::applyModuleTaskGains(module, scenario.given_task_gains, scenario.controller.whole_body);
}

}  // namespace servowalk::app
