#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "servowalk/perception/image_perception.hpp"

namespace servowalk::app {

// What visual servoing achieved over a run, measured against the simulator's ground truth:
// the target where the scenario put it (also while it is hidden from the camera), the head
// camera's pose from MuJoCo and the hand's pose on the simulated state.
struct VisualResult {
  std::string backend;   // "ground_truth" or "image"
  int camera_width = 0;  // px, the head camera's (the pixels every figure is in)
  int camera_height = 0;
  // Final values (null without the task, or, for the gaze, when the target centre is not in
  // the true image).
  std::optional<double> hand_position_error_m;
  std::optional<double> hand_orientation_error_rad;
  std::optional<double> gaze_error_px;
  // s from the later task's start to the instant after which every error stays within the
  // criteria; null when the errors are not all within them at the end.
  std::optional<double> settling_time_s;
  // The largest errors from the start + max_settling_time to the end (the tracking bound of a
  // moving target); null when the run ends before.
  std::optional<double> max_hand_position_error_m;
  std::optional<double> max_hand_orientation_error_rad;
  std::optional<double> max_gaze_error_px;
  // s from the later task's start to the first instant every error was within the criteria
  // (the time to reach); null when never.
  std::optional<double> time_to_reach_s;
  bool seen = false;              // perception delivered the target at least once
  bool visible_at_start = false;  // the first capture saw it
  double visible_fraction = 0.0;  // share of the ticks whose delivered observation saw it
  double lost_time_s = 0.0;       // time the tracker declared the target lost, after first seen
  int lost_events = 0;            // times it went from tracked to lost
  std::int64_t captures = 0;      // perception captures
  std::optional<perception::ImagePerceptionStats> image;  // the image backend's statistics
};

// What the coupled walk did over a run.
struct MissionResult {
  double path_length_m = 0.0;    // the simulated CoM's path on the floor (x-y)
  double walking_time_s = 0.0;   // time the coupling asked to walk (or to turn, searching)
  double search_turn_rad = 0.0;  // yaw turned in place looking for a target not seen yet
  double search_scan_rad = 0.0;  // angle the head's scan travelled looking for it
};

}  // namespace servowalk::app
