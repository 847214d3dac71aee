#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "servowalk/model/model.hpp"

namespace servowalk::model {

// A rectangular sole centred on its frame (x forward, z up, on the sole's surface).
struct Foot {
  int frame = 0;
  double length = 0.0;  // along the frame's x, m
  double width = 0.0;   // along the frame's y, m
};

// A pinhole head camera: its optical frame (z forward, x right, y down) and image size.
struct CameraSpec {
  int frame = 0;
  int width = 0;    // px
  int height = 0;   // px
  double hfov = 0;  // horizontal field of view, rad
};

// Where the sensors a real humanoid has are mounted: an IMU (orientation, angular velocity,
// linear acceleration, in its frame's axes) and a six-axis force/torque sensor on each foot,
// measuring the wrench its body receives from the leg above it.
struct SensorFrames {
  int imu = 0;                        // frame index, on any body
  std::array<int, 2> force_torque{};  // frame indices (left, right), on the feet's bodies
};

// Position-mode gains and reflected rotor inertia of one actuated joint.
struct JointDrive {
  int joint = 0;          // actuated joint index (q[7 + joint], v[6 + joint])
  double kp = 0.0;        // N m / rad
  double kd = 0.0;        // N m s / rad
  double armature = 0.0;  // kg m^2
};

// Gains the robot module gives one of the controller's tasks (key `controller.TASK`), for a
// robot that needs other than the controller's defaults; a scenario's own setting wins.
struct TaskGainsOverride {
  std::optional<double> stiffness;  // 1/s^2
  std::optional<double> weight;
};

// The controller tasks a module may give gains: posture, com, foot, torso, pelvis and hand.
inline constexpr std::array<const char*, 6> kModuleTaskNames{"posture", "com",    "foot",
                                                             "torso",   "pelvis", "hand"};

// What the controller needs to know about a robot beyond its URDF: the "robot module" YAML
// (schema in robots/README.md). Loading it loads the URDF (locked joints fused, meshes found)
// and edits the model: the module's frames added, each drive's armature and any effort and
// velocity limits that replace the URDF's.
struct RobotModule {
  std::string name;
  std::string file;  // the module YAML
  Model model;
  double friction = 0.0;  // Coulomb coefficient of the soles
  Foot left_foot;
  Foot right_foot;
  int left_hand = 0;   // frame index
  int right_hand = 0;  // frame index
  int torso = 0;       // frame index
  CameraSpec camera;
  SensorFrames sensors;
  Eigen::VectorXd half_sitting;                         // configuration (nq), base at the origin
  std::vector<JointDrive> drives;                       // every actuated joint, in command order
  std::map<std::string, TaskGainsOverride> task_gains;  // by task name (kModuleTaskNames)
};

// Loads a robot module and its URDF. Every error (missing or unknown key, a value out of range,
// a frame or joint absent from the URDF, an actuated joint without a drive, a sole frame off
// its foot's sole) is a config::LoadError naming the file and the key; the URDF's own errors,
// and a foot's collision mesh that cannot be read, name the URDF and its element.
[[nodiscard]] RobotModule loadRobotModule(const std::string& path);

}  // namespace servowalk::model
