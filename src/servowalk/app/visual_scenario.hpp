#pragma once

#include <Eigen/Core>
#include <optional>

#include "servowalk/config/yaml_reader.hpp"
#include "servowalk/control/visual_walking_controller.hpp"
#include "servowalk/model/se3.hpp"
#include "servowalk/perception/ground_truth_perception.hpp"
#include "servowalk/perception/image_perception.hpp"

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

// How the target is perceived (docs/scenario.md, `perception`); the tracker's keys there go to
// the controller (control::VisualServoSettings::tracker).
struct Perception {
  PerceptionBackend backend = PerceptionBackend::kGroundTruth;
  perception::GroundTruthOptions ground_truth;
  perception::ImagePerceptionOptions image;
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

// The parts of a scenario that visual servoing adds besides the controller's settings: the
// target in the scene, how it is perceived, and how the run is graded.
struct Visual {
  Target target;
  Perception perception;
  VisualCriteria criteria;
};

// Reads `target`, `perception`, `tasks.gaze`, `tasks.hand_pbvs`, `tasks.coupling` and the
// visual criteria from a scenario, the tasks and the coupling into `controller`; nullopt when
// the scenario has neither task. A task without `target` (or the reverse), or a coupling
// without both tasks or without tasks.walk, is a config::LoadError naming the key.
[[nodiscard]] std::optional<Visual> readVisual(const config::YamlReader& scenario,
                                               control::VisualWalkingSettings& controller);

}  // namespace servowalk::app
