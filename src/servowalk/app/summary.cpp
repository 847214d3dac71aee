#include "servowalk/app/summary.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "servowalk/app/json_text.hpp"

namespace servowalk::app {

namespace {

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.9g", value);
  return text;
}

std::string boolean(bool value) {
  return value ? "true" : "false";
}

std::string list(const std::vector<std::string>& items) {
  std::string out = "[";
  for (std::size_t i = 0; i < items.size(); ++i) {
    out += (i == 0 ? "" : ", ") + jsonQuoted(items[i]);
  }
  return out + "]";
}

std::string optionalNumber(const std::optional<double>& value) {
  return value ? number(*value) : std::string("null");
}

std::string taskErrors(const std::vector<TaskError>& tasks) {
  std::string out = "{";
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const TaskError& task = tasks[i];
    const bool posture = task.name == "posture";
    out += std::string(i == 0 ? "\n" : ",\n") + "    " + jsonQuoted(task.name) + ": {" +
           jsonQuoted(posture ? "error_rad" : "position_m") + ": " + number(task.error);
    if (task.orientation_error) {
      out += ", \"orientation_rad\": " + number(*task.orientation_error);
    }
    out += "}";
  }
  return out + (tasks.empty() ? "}" : "\n  }");
}

std::string reachErrors(const std::vector<ReachError>& reach) {
  std::string out = "[";
  for (std::size_t i = 0; i < reach.size(); ++i) {
    out += std::string(i == 0 ? "\n" : ",\n") + "    {\"time_s\": " + number(reach[i].time_s) +
           ", \"position_error_m\": " + number(reach[i].position_error_m) +
           ", \"orientation_error_rad\": " + number(reach[i].orientation_error_rad) + "}";
  }
  return out + (reach.empty() ? "]" : "\n  ]");
}

std::string vector3(const Eigen::Vector3d& v) {
  std::ostringstream out;
  out << "[" << number(v.x()) << ", " << number(v.y()) << ", " << number(v.z()) << "]";
  return out.str();
}

std::string walkResult(const std::optional<WalkResult>& walk) {
  if (!walk) {
    return "null";
  }
  std::string out = "{\n    \"steps\": " + std::to_string(walk->steps) +
                    ",\n    \"mpc_failures\": " + std::to_string(walk->mpc_failures) +
                    ",\n    \"reanchorings\": " + std::to_string(walk->reanchorings) +
                    ",\n    \"segments\": [";
  for (std::size_t i = 0; i < walk->segments.size(); ++i) {
    const WalkSegmentResult& segment = walk->segments[i];
    out += std::string(i == 0 ? "\n" : ",\n") +
           "      {\"reference\": " + vector3(segment.reference) + ", \"window_s\": [" +
           number(segment.window_start_s) + ", " + number(segment.window_end_s) +
           "], \"measured\": " + boolean(segment.measured) +
           ", \"mean_velocity\": " + vector3(segment.mean_velocity) +
           ", \"error\": " + vector3(segment.mean_velocity - segment.reference) + "}";
  }
  out += walk->segments.empty() ? "]" : "\n    ]";
  out += ",\n    \"max_foot_slip_m\": " + number(walk->max_foot_slip_m);
  out += ",\n    \"foot_slip_m\": [";
  for (std::size_t i = 0; i < walk->foot_slip_m.size(); ++i) {
    out += (i == 0 ? "" : ", ") + number(walk->foot_slip_m[i]);
  }
  out += "],\n    \"final_com_offset_m\": " + number(walk->final_com_offset_m) + "\n  }";
  return out;
}

std::string imageStats(const std::optional<perception::ImagePerceptionStats>& image) {
  if (!image) {
    return "null";
  }
  const auto mean = [](double sum, std::int64_t count) {
    return count > 0 ? number(sum / static_cast<double>(count)) : std::string("null");
  };
  std::ostringstream out;
  out << "{\"frames\": " << image->frames << ", \"detections\": " << image->detections
      << ", \"truth_visible\": " << image->truth_visible << ", \"compared\": " << image->compared
      << ",\n      \"mean_position_error_m\": "
      << mean(image->sum_position_error_m, image->compared)
      << ", \"max_position_error_m\": " << number(image->max_position_error_m)
      << ",\n      \"mean_orientation_error_rad\": "
      << mean(image->sum_orientation_error_rad, image->compared)
      << ", \"max_orientation_error_rad\": " << number(image->max_orientation_error_rad)
      << ",\n      \"mean_pixel_error_px\": " << mean(image->sum_pixel_error_px, image->compared)
      << ", \"max_pixel_error_px\": " << number(image->max_pixel_error_px)
      << ",\n      \"mean_frame_time_s\": " << mean(image->sum_total_s, image->frames)
      << ", \"max_frame_time_s\": " << number(image->max_total_s) << "}";
  return out.str();
}

std::string visualResult(const std::optional<VisualResult>& visual) {
  if (!visual) {
    return "null";
  }
  std::ostringstream out;
  out << "{\n    \"backend\": " << jsonQuoted(visual->backend)
      << ",\n    \"camera_width\": " << visual->camera_width
      << ",\n    \"camera_height\": " << visual->camera_height
      << ",\n    \"settling_time_s\": " << optionalNumber(visual->settling_time_s)
      << ",\n    \"max_hand_position_error_m\": "
      << optionalNumber(visual->max_hand_position_error_m)
      << ",\n    \"max_hand_orientation_error_rad\": "
      << optionalNumber(visual->max_hand_orientation_error_rad)
      << ",\n    \"max_gaze_error_px\": " << optionalNumber(visual->max_gaze_error_px)
      << ",\n    \"time_to_reach_s\": " << optionalNumber(visual->time_to_reach_s)
      << ",\n    \"seen\": " << boolean(visual->seen)
      << ",\n    \"target_visible_at_start\": " << boolean(visual->visible_at_start)
      << ",\n    \"visible_fraction\": " << number(visual->visible_fraction)
      << ",\n    \"target_lost_s\": " << number(visual->lost_time_s)
      << ",\n    \"lost_events\": " << visual->lost_events
      << ",\n    \"captures\": " << visual->captures
      << ",\n    \"image\": " << imageStats(visual->image) << "\n  }";
  return out.str();
}

std::string missionResult(const RunSummary& s) {
  if (!s.mission) {
    return "null";
  }
  std::ostringstream out;
  out << "{\"steps\": " << (s.walk ? s.walk->steps : 0) << ", \"time_to_reach_s\": "
      << optionalNumber(s.visual ? s.visual->time_to_reach_s : std::nullopt)
      << ", \"path_length_m\": " << number(s.mission->path_length_m)
      << ", \"walking_time_s\": " << number(s.mission->walking_time_s)
      << ", \"search_turn_rad\": " << number(s.mission->search_turn_rad) << "}";
  return out.str();
}

// The final visual-servoing errors, at the top level of the summary (null without them).
std::string visualErrors(const std::optional<VisualResult>& visual) {
  const auto field = [&](std::optional<double> VisualResult::*member) {
    return visual ? optionalNumber((*visual).*member) : std::string("null");
  };
  std::ostringstream out;
  out << "  \"hand_position_error_m\": " << field(&VisualResult::hand_position_error_m)
      << ",\n  \"hand_orientation_error_rad\": " << field(&VisualResult::hand_orientation_error_rad)
      << ",\n  \"gaze_error_px\": " << field(&VisualResult::gaze_error_px) << ",\n";
  return out.str();
}

}  // namespace

void writeSummaryJson(const RunSummary& s, const std::string& path) {
  std::ostringstream json;
  json << "{\n"
       << "  \"scenario\": " << jsonQuoted(s.scenario) << ",\n"
       << "  \"robot\": " << jsonQuoted(s.robot) << ",\n"
       << "  \"mode\": " << jsonQuoted(s.mode) << ",\n"
       << "  \"success\": " << boolean(s.success) << ",\n"
       << "  \"fell\": " << boolean(s.fell) << ",\n"
       << "  \"diverged\": " << boolean(s.diverged) << ",\n"
       << "  \"failures\": " << list(s.failures) << ",\n"
       << "  \"sim_time_s\": " << number(s.sim_time_s) << ",\n"
       << "  \"wall_time_s\": " << number(s.wall_time_s) << ",\n"
       << "  \"realtime_factor\": " << number(s.realtime_factor) << ",\n"
       << "  \"control_ticks\": " << s.control_ticks << ",\n"
       << "  \"tick_us\": {\"median\": " << number(s.tick_us.median)
       << ", \"p99\": " << number(s.tick_us.p99) << ", \"max\": " << number(s.tick_us.max) << "},\n"
       << "  \"com_drift_m\": " << number(s.com_drift_m) << ",\n"
       << "  \"min_zmp_margin_m\": " << optionalNumber(s.min_zmp_margin_m) << ",\n"
       << "  \"max_torque_ratio\": " << number(s.max_torque_ratio) << ",\n"
       << "  \"max_joint_limit_violation_rad\": " << number(s.max_joint_limit_violation_rad)
       << ",\n"
       << "  \"qp_failures\": " << s.qp_failures << ",\n"
       << "  \"com_rms_error_m\": " << optionalNumber(s.com_rms_error_m) << ",\n"
       << "  \"max_contact_force_step_n\": " << number(s.max_contact_force_step_n) << ",\n"
       << "  \"contact_ramp_step_n\": " << number(s.contact_ramp_step_n) << ",\n"
       << "  \"reach\": " << reachErrors(s.reach) << ",\n"
       << "  \"walk\": " << walkResult(s.walk) << ",\n"
       << visualErrors(s.visual) << "  \"visual\": " << visualResult(s.visual) << ",\n"
       << "  \"mission\": " << missionResult(s) << ",\n"
       << "  \"tasks\": " << taskErrors(s.tasks) << "\n}\n";
  std::ofstream out(path);
  out << json.str();
  if (!out) {
    throw std::runtime_error(path + ": cannot write the summary");
  }
}

}  // namespace servowalk::app
