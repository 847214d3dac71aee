#include "servowalk/app/summary.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "servowalk/app/json_file.hpp"

namespace servowalk::app {

namespace {

using Json = nlohmann::ordered_json;

// Every double of the summary goes through finiteOrNull: a non-finite figure (a run that
// diverged) is null, never a NaN that strict JSON readers reject.
Json number(double value) {
  return finiteOrNull(value);
}

Json numbers(const std::vector<double>& values) {
  Json out = Json::array();
  for (const double value : values) {
    out.push_back(number(value));
  }
  return out;
}

Json vector3(const Eigen::Vector3d& v) {
  return Json::array({number(v.x()), number(v.y()), number(v.z())});
}

Json taskErrors(const std::vector<TaskError>& tasks) {
  Json out = Json::object();
  for (const TaskError& task : tasks) {
    Json error = Json::object();
    error[task.name == "posture" ? "error_rad" : "position_m"] = number(task.error);
    if (task.orientation_error) {
      error["orientation_rad"] = number(*task.orientation_error);
    }
    out[task.name] = std::move(error);
  }
  return out;
}

Json reachErrors(const std::vector<ReachError>& reach) {
  Json out = Json::array();
  for (const ReachError& target : reach) {
    out.push_back({{"time_s", number(target.time_s)},
                   {"position_error_m", number(target.position_error_m)},
                   {"orientation_error_rad", number(target.orientation_error_rad)}});
  }
  return out;
}

Json walkResult(const std::optional<WalkResult>& walk) {
  if (!walk) {
    return nullptr;
  }
  Json segments = Json::array();
  for (const WalkSegmentResult& segment : walk->segments) {
    segments.push_back(
        {{"reference", vector3(segment.reference)},
         {"window_s", Json::array({number(segment.window_start_s), number(segment.window_end_s)})},
         {"measured", segment.measured},
         {"mean_velocity", vector3(segment.mean_velocity)},
         {"error", vector3(segment.mean_velocity - segment.reference)}});
  }
  return {{"steps", walk->steps},
          {"mpc_failures", walk->mpc_failures},
          {"reanchorings", walk->reanchorings},
          {"stabilizer_failures",
           walk->stabilizer_failures ? Json(*walk->stabilizer_failures) : Json(nullptr)},
          {"segments", std::move(segments)},
          {"max_foot_slip_m", number(walk->max_foot_slip_m)},
          {"foot_slip_m", numbers(walk->foot_slip_m)},
          {"final_com_offset_m", number(walk->final_com_offset_m)}};
}

Json imageStats(const std::optional<perception::ImagePerceptionStats>& image) {
  if (!image) {
    return nullptr;
  }
  const auto mean = [](double sum, std::int64_t count) {
    return count > 0 ? number(sum / static_cast<double>(count)) : Json(nullptr);
  };
  return {{"frames", image->frames},
          {"detections", image->detections},
          {"truth_visible", image->truth_visible},
          {"compared", image->compared},
          {"mean_position_error_m", mean(image->sum_position_error_m, image->compared)},
          {"max_position_error_m", number(image->max_position_error_m)},
          {"mean_orientation_error_rad", mean(image->sum_orientation_error_rad, image->compared)},
          {"max_orientation_error_rad", number(image->max_orientation_error_rad)},
          {"mean_pixel_error_px", mean(image->sum_pixel_error_px, image->compared)},
          {"max_pixel_error_px", number(image->max_pixel_error_px)},
          {"mean_frame_time_s", mean(image->sum_total_s, image->frames)},
          {"max_frame_time_s", number(image->max_total_s)}};
}

Json visualResult(const std::optional<VisualResult>& visual) {
  if (!visual) {
    return nullptr;
  }
  return {{"backend", visual->backend},
          {"camera_width", visual->camera_width},
          {"camera_height", visual->camera_height},
          {"settling_time_s", finiteOrNull(visual->settling_time_s)},
          {"max_hand_position_error_m", finiteOrNull(visual->max_hand_position_error_m)},
          {"max_hand_orientation_error_rad", finiteOrNull(visual->max_hand_orientation_error_rad)},
          {"max_gaze_error_px", finiteOrNull(visual->max_gaze_error_px)},
          {"time_to_reach_s", finiteOrNull(visual->time_to_reach_s)},
          {"seen", visual->seen},
          {"target_visible_at_start", visual->visible_at_start},
          {"visible_fraction", number(visual->visible_fraction)},
          {"target_lost_s", number(visual->lost_time_s)},
          {"lost_events", visual->lost_events},
          {"captures", visual->captures},
          {"image", imageStats(visual->image)}};
}

Json missionResult(const RunSummary& s) {
  if (!s.mission) {
    return nullptr;
  }
  return {{"steps", s.walk ? s.walk->steps : 0},
          {"time_to_reach_s", finiteOrNull(s.visual ? s.visual->time_to_reach_s : std::nullopt)},
          {"path_length_m", number(s.mission->path_length_m)},
          {"walking_time_s", number(s.mission->walking_time_s)},
          {"search_turn_rad", number(s.mission->search_turn_rad)},
          {"search_scan_rad", number(s.mission->search_scan_rad)}};
}

Json estimationResult(const std::optional<EstimationResult>& estimation) {
  if (!estimation) {
    return nullptr;
  }
  return {{"max_position_error_m", number(estimation->max_position_error_m)},
          {"rms_position_error_m", number(estimation->rms_position_error_m)},
          {"max_orientation_error_rad", number(estimation->max_orientation_error_rad)},
          {"max_velocity_error_m_s", number(estimation->max_velocity_error_m_s)}};
}

Json modelErrorResult(const std::optional<ModelErrorResult>& error) {
  if (!error) {
    return nullptr;
  }
  return {{"mass_scale", number(error->mass_scale)},
          {"mass_noise", number(error->mass_noise)},
          {"seed", error->seed},
          {"com_offset_m", vector3(error->com_offset_m)},
          {"model_mass_kg", number(error->model_mass_kg)},
          {"simulated_mass_kg", number(error->simulated_mass_kg)}};
}

}  // namespace

void writeSummaryJson(const RunSummary& s, const std::string& path) {
  // The final visual-servoing errors, at the top level of the summary (null without them).
  const auto visualError = [&](std::optional<double> VisualResult::*member) {
    return s.visual ? finiteOrNull((*s.visual).*member) : Json(nullptr);
  };
  Json summary = Json::object();
  summary["scenario"] = s.scenario;
  summary["robot"] = s.robot;
  summary["mode"] = s.mode;
  summary["success"] = s.success;
  summary["fell"] = s.fell;
  summary["diverged"] = s.diverged;
  summary["failures"] = s.failures;
  summary["sim_time_s"] = number(s.sim_time_s);
  summary["wall_time_s"] = number(s.wall_time_s);
  summary["realtime_factor"] = number(s.realtime_factor);
  summary["control_ticks"] = s.control_ticks;
  summary["tick_us"] = {{"median", number(s.tick_us.median)},
                        {"p99", number(s.tick_us.p99)},
                        {"max", number(s.tick_us.max)}};
  summary["com_drift_m"] = number(s.com_drift_m);
  summary["min_zmp_margin_m"] = finiteOrNull(s.min_zmp_margin_m);
  summary["max_torque_ratio"] = number(s.max_torque_ratio);
  summary["max_joint_limit_violation_rad"] = number(s.max_joint_limit_violation_rad);
  summary["qp_failures"] = s.qp_failures;
  summary["com_rms_error_m"] = finiteOrNull(s.com_rms_error_m);
  summary["max_contact_force_step_n"] = number(s.max_contact_force_step_n);
  summary["contact_ramp_step_n"] = number(s.contact_ramp_step_n);
  summary["reach"] = reachErrors(s.reach);
  summary["walk"] = walkResult(s.walk);
  summary["hand_position_error_m"] = visualError(&VisualResult::hand_position_error_m);
  summary["hand_orientation_error_rad"] = visualError(&VisualResult::hand_orientation_error_rad);
  summary["gaze_error_px"] = visualError(&VisualResult::gaze_error_px);
  summary["visual"] = visualResult(s.visual);
  summary["mission"] = missionResult(s);
  summary["estimation"] = estimationResult(s.estimation);
  summary["model_error"] = modelErrorResult(s.model_error);
  summary["tasks"] = taskErrors(s.tasks);
  std::ofstream out(path);
  out << jsonText(summary);
  if (!out) {
    throw std::runtime_error(path + ": cannot write the summary");
  }
}

}  // namespace servowalk::app
