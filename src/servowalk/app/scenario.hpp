#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "servowalk/app/model_error.hpp"
#include "servowalk/app/visual_scenario.hpp"
#include "servowalk/control/visual_walking_controller.hpp"
#include "servowalk/model/robot_module.hpp"
#include "servowalk/sim/mjcf_writer.hpp"

namespace servowalk::app {

// What a run checks to call itself a success (docs/scenario.md). A criterion whose figure
// the scenario never produces (no sway, no reach) holds trivially.
struct Criteria {
  double max_com_drift = 0.005;  // m, CoM distance from where it stood after settle_time
  double settle_time = 0.5;      // s, excluded from the drift (contacts and PD sag settle)
  double min_zmp_margin = 0.0;   // m, ZMP distance inside the support polygon, at every tick
  // The robot fell when its CoM drops below this share of its initial height, or when a body
  // other than the feet touches the floor.
  double fall_com_height_ratio = 0.6;
  int max_qp_failures = 0;  // QP failures allowed over the run
  // m, RMS over the sway of the distance between the measured CoM and its reference.
  double max_com_rms_error = 0.005;
  double max_reach_position_error = 0.005;     // m, at the end of each reach target
  double max_reach_orientation_error = 0.035;  // rad (2°), at the end of each reach target
  // N, allowed excess of a foot's measured normal-force change over one control tick beyond
  // what the contact ramp allows in that time (contact impacts, servo ripple).
  double force_jump_tolerance = 10.0;
  // Walks only: per segment, every non-zero component of the reference velocity is met by
  // the mean measured one within this share of it.
  double max_velocity_error_ratio = 0.1;
  double max_foot_slip = 0.01;         // m, sole displacement while in contact, per stance
  double max_final_com_offset = 0.01;  // m, final CoM (x-y) from the centre of the soles
};

// What a run writes besides summary.json.
struct Outputs {
  bool log = true;       // log.csv, one row per control tick
  bool scene = true;     // scene.xml, the generated MuJoCo scene
  bool progress = true;  // a progress line on stdout
  bool video = false;    // video.mp4 from the external camera (RunRecorder)
  double video_fps = 25.0;
  int video_width = 640;  // px
  int video_height = 480;
  std::optional<Eigen::Vector3d> video_camera;  // m, world; default: beside the path
  bool screenshots = false;  // screenshot_external.png and screenshot_head.png at the end
  // Where the run's files go (set from the command line, not the file); empty: the files
  // other than summary.json and log.csv (camera frames, perception.csv) are not written.
  std::string dir;
};

// A sinusoidal CoM motion about its initial position, world frame:
// c(t) = c0 + a(t) A sin(2π f (t - start)) e_axis, a(t) a minimum-jerk fade in (and out) over
// `fade` s so that position, velocity and acceleration references stay continuous.
struct ComSway {
  double amplitude = 0.04;  // m, peak
  double frequency = 0.5;   // Hz
  int axis = 1;             // 0 x (forward), 1 y (lateral)
  double start = 0.5;       // s
  double duration = 4.0;    // s of sway, fades included
  double fade = 1.0;        // s
};

// One reach target of a hand: a world pose reached along a minimum-jerk path, then held.
struct ReachTarget {
  Eigen::Vector3d p_world_target = Eigen::Vector3d::Zero();  // m
  std::optional<Eigen::Matrix3d> R_world_target;  // nullopt: keep the hand's initial orientation
  double duration = 3.0;                          // s spent on this target (move + hold)
};

// A hand visiting targets one after the other (docs/scenario.md, tasks.reach).
struct Reach {
  wbc::Foot hand = wbc::Foot::kRight;  // which hand: kLeft or kRight (same indexing as feet)
  double start = 0.5;                  // s
  double move_time = 1.5;              // s of minimum-jerk motion at the start of each target
  std::vector<ReachTarget> targets;
};

// Lift a foot and put it back: shift the CoM over the other foot, ramp the contact out, raise
// the sole by `height`, hold, lower it, ramp the contact in, shift the CoM back.
struct FootLift {
  wbc::Foot foot = wbc::Foot::kRight;
  double height = 0.05;         // m
  double start = 0.5;           // s
  double shift_time = 1.5;      // s, CoM over the support foot (and back)
  double lift_time = 1.0;       // s, up (and down)
  double hold_time = 1.0;       // s in the air at `height`
  double support_offset = 0.0;  // m, CoM target's lateral offset from the support sole centre
};

// One piece of a walk's velocity reference, held for `duration` s.
struct WalkSegment {
  // Walking frame: forward vx, leftward vy (m/s) and yaw rate (rad/s).
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  double duration = 1.0;  // s
  double measure = 0.5;   // s at the end of the segment over which the mean velocity is taken
};

// A push on the torso: a constant world force over [start, start + duration).
struct WalkPush {
  Eigen::Vector3d force_world = Eigen::Vector3d::Zero();  // N
  double start = 0.0;                                     // s
  double duration = 0.1;                                  // s
};

// The scripted part of a walk (docs/scenario.md, tasks.walk): the velocity reference as
// segments in time and a push. The pattern generator's settings are the controller's
// (control::WalkingSettings, in Scenario::controller.walking).
struct Walk {
  double start = 0.5;  // s, the first segment begins here; the reference is zero before
  std::vector<WalkSegment> segments;
  std::optional<WalkPush> push;

  // Total time of the segments, s.
  [[nodiscard]] double segmentsDuration() const;
};

// The scripted references of a run; each part is optional.
struct Tasks {
  std::optional<ComSway> com_sway;
  std::optional<Reach> reach;
  std::optional<FootLift> foot_lift;
  std::optional<Walk> walk;
};

// A scenario file, validated (schema in docs/scenario.md).
struct Scenario {
  std::string file;               // the scenario YAML
  std::string robot_module;       // path of the robot module YAML, resolved against `file`
  std::string mode = "position";  // "position" (joint servos) or "torque" (QP torques)
  // What the controller reads: the robot's sensors, the floating base estimated from them
  // (control::FloatingBaseEstimator), or the simulator's state, free joint included
  // (state_source: sensors | simulator).
  bool state_from_sensors = false;
  double duration = 5.0;          // s of simulated time
  sim::SceneOptions physics;      // timestep (s) and integrator
  double control_period = 0.005;  // s, a whole number of physics steps
  // The controller: the whole-body controller's gains and weights (dt and mode set from the
  // above), and the walk, the visual servoing and the coupling when the scenario has them.
  control::VisualWalkingSettings controller;
  // The task gains ("TASK.stiffness", "TASK.weight") the scenario sets itself: the robot
  // module's (applyModuleTaskGains) fill only the others.
  std::set<std::string> given_task_gains;
  std::optional<double> friction;  // overrides the module's sole friction when set
  ModelError model_error;          // the simulated robot's difference from the module
  // Position mode: the QP's joint torques are fed forward to the position servos
  // (τ = kp (q_d - q) + kd (q̇_d - q̇) + τ_qp), which removes their sag under load.
  bool feedforward_torque = true;
  Tasks tasks;
  std::optional<Visual> visual;  // the target and its perception, with visual servoing
  Criteria criteria;
  Outputs outputs;

  // Physics steps per control tick.
  [[nodiscard]] int stepsPerTick() const;
  // Whether the run renders a video or screenshots (they need an output folder).
  [[nodiscard]] bool recordsPictures() const;
};

// Loads a scenario, first applying `overrides` ("dotted.key=value", the --set option). Every
// problem (missing file, YAML syntax, unknown key, value out of range, a control period that
// is not a multiple of the physics step) is a config::LoadError naming the file and the key.
[[nodiscard]] Scenario loadScenario(const std::string& path,
                                    const std::vector<std::string>& overrides);

// Gives the controller's tasks the robot module's gains (model::RobotModule::task_gains) where
// the scenario does not set them (Scenario::given_task_gains).
void applyModuleTaskGains(const model::RobotModule& module, Scenario& scenario);

}  // namespace servowalk::app
