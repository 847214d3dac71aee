#pragma once

#include <Eigen/Core>
#include <optional>

#include "servowalk/config/yaml_reader.hpp"
#include "servowalk/coupling/visual_walking_coupling.hpp"
#include "servowalk/model/se3.hpp"
#include "servowalk/perception/ground_truth_perception.hpp"
#include "servowalk/perception/image_perception.hpp"
#include "servowalk/vision/target_tracker.hpp"
#include "servowalk/wbc/controller.hpp"

namespace servowalk::app {

// A time interval [start, start + duration), s.
struct Interval {
  double start = 0.0;
  double duration = 0.0;
  [[nodiscard]] bool contains(double t) const { return t >= start && t < start + duration; }
};

// The tagged target of a visual-servoing run (docs/scenario.md, `target`). Its frame is the
// tag's (perception::TaggedTargetSpec): origin at the tag centre, z out of the tagged face.
struct Target {
  model::SE3 X_world_target;  // initial pose, world
  double tag_size = 0.16;     // m, edge of the black square
  double border = 0.04;       // m, white margin around it
  int tag_id = 0;             // tag36h11 id
  // A constant world velocity (m/s) over `moving`; the target stays where it got to after.
  Eigen::Vector3d velocity_world = Eigen::Vector3d::Zero();
  Interval moving;
  // Over `hidden` the target is put out of the camera's sight (kHiddenPosition, behind the
  // robot's start), then back where it would be: perception loses it.
  std::optional<Interval> hidden;

  // Where the target is put while hidden (m, world): 5 m behind the robot's start, which faces +x.
  static constexpr double kHiddenX = -5.0;

  // The scripted pose at time t (s), hiding ignored.
  [[nodiscard]] model::SE3 poseAt(double t) const;
};

enum class PerceptionBackend { kGroundTruth, kImage };

// How the target is perceived (docs/scenario.md, `perception`).
struct Perception {
  PerceptionBackend backend = PerceptionBackend::kGroundTruth;
  perception::GroundTruthOptions ground_truth;
  perception::ImagePerceptionOptions image;
  vision::TargetTracker::Settings tracker;
};

// The IBVS gaze task: the target centre driven to a point of the head camera's image.
struct Gaze {
  double start = 0.5;                      // s
  std::optional<Eigen::Vector2d> desired;  // px; default the principal point
  wbc::TaskSetting gains{2.0, 500.0};      // mc_rtc's defaults for visual servoing tasks
};

// The PBVS hand task: a hand frame driven to the target pose composed with a grasp offset.
struct HandPbvs {
  wbc::Foot hand = wbc::Foot::kRight;
  double start = 0.5;           // s
  model::SE3 X_target_desired;  // the desired hand pose in the target frame
  wbc::TaskSetting gains{2.0, 500.0};
};

// Success criteria of visual servoing, against the simulator's ground truth.
struct VisualCriteria {
  double max_hand_position_error = 0.01;       // m
  double max_hand_orientation_error = 0.0524;  // rad (3°)
  double max_gaze_error_px = 3.0;              // px
  // s after the later task's start by which the errors are within the bounds above, and stay
  // within them to the end of the run.
  double max_settling_time = 5.0;
};

// Walking driven by the visual errors (tasks.coupling; design.md §5): the seed's law on the
// PBVS forward error and the gaze yaw, with its direction-preserving bound and the start/stop
// dead zones. While walking the hand task is off (the arm stays in the posture); once the robot
// stands within reach it finishes the task standing.
struct VisualCoupling {
  coupling::CouplingSettings law;
  // m: the forward distance from the CoM at which the hand's goal is comfortably within reach.
  // The law and the decision use t_x = (forward distance of the hand's goal from the CoM) -
  // reach_distance: the seed's PBVS t_x with the arm's reach taken out, measured from the body
  // so that the arm's own motion does not drive the walk.
  double reach_distance = 0.35;
  // Rate limits on the velocity reference sent to the pattern generator (m/s², rad/s²): the
  // law's output changes as fast as the visual errors do, the walk takes steps.
  double max_acceleration = 0.1;
  double max_yaw_acceleration = 0.2;
  // Turning in place to look for a target not seen yet (rad/s, positive to the left; 0: stand
  // still), up to search_angle (rad) of turn.
  double search_yaw_rate = 0.0;
  double search_angle = 6.2832;
};

// The parts of a scenario that visual servoing adds.
struct Visual {
  Target target;
  Perception perception;
  std::optional<Gaze> gaze;
  std::optional<HandPbvs> hand_pbvs;
  std::optional<VisualCoupling> coupling;
  VisualCriteria criteria;

  // Start of the later of the two tasks, s.
  [[nodiscard]] double servoStart() const;
};

// Reads `target`, `perception`, `tasks.gaze`, `tasks.hand_pbvs`, `tasks.coupling` and the
// visual criteria from a scenario; nullopt when the scenario has neither task. A task without
// `target` (or the reverse), or a coupling without both tasks, is a config::LoadError naming
// the key.
[[nodiscard]] std::optional<Visual> readVisual(const config::YamlReader& scenario);

}  // namespace servowalk::app
