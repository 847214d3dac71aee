#include "servowalk/model/robot_module.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <optional>

#include "servowalk/config/load_error.hpp"
#include "servowalk/config/yaml_reader.hpp"
#include "servowalk/model/configuration.hpp"
#include "servowalk/model/forward_kinematics.hpp"
#include "servowalk/model/frames.hpp"
#include "servowalk/model/mesh_vertices.hpp"
#include "servowalk/model/rpy.hpp"
#include "servowalk/model/urdf_loader.hpp"

namespace servowalk::model {

namespace {

using config::YamlReader;

int frameOf(const Model& model, const YamlReader& node, const std::string& key) {
  const std::string name = node.string(key);
  const std::optional<int> frame = model.findFrame(name);
  if (!frame) {
    node.fail(key, "no frame (link) named '" + name + "' in " + model.source_file);
  }
  return *frame;
}

Foot readFoot(const Model& model, const YamlReader& node) {
  return {frameOf(model, node, "frame"), node.number("length", 0.01, 1.0),
          node.number("width", 0.01, 1.0)};
}

CameraSpec readCamera(const Model& model, const YamlReader& node) {
  constexpr double kDegree = std::numbers::pi / 180.0;
  return {frameOf(model, node, "frame"), node.integer("width", 16, 8192),
          node.integer("height", 16, 8192), node.number("hfov_deg", 1.0, 179.0) * kDegree};
}

int jointOf(const Model& model, const YamlReader& node, const std::string& name) {
  const std::optional<int> joint = model.findJoint(name);
  if (!joint) {
    const std::optional<int> body = model.findJointBody(name);
    if (body && model.mimic_leader[*body] >= 0) {
      node.fail(name, "a mimic joint of '" + model.joint_names[model.mimic_leader[*body]] +
                          "' in " + model.source_file + ": it follows its leader, name that");
    }
    node.fail(name, "no actuated joint named '" + name + "' in " + model.source_file);
  }
  return *joint;
}

Eigen::VectorXd readHalfSitting(const Model& model, const YamlReader& node) {
  constexpr double kDegree = std::numbers::pi / 180.0;
  Eigen::VectorXd q = neutralConfiguration(model);
  for (const std::string& name : node.keys()) {
    const int joint = jointOf(model, node, name);
    const double angle = node.child(name).asNumber(-360.0, 360.0) * kDegree;
    if (angle < model.q_lower[joint] || angle > model.q_upper[joint]) {
      node.fail(name, "outside the joint's URDF limits");
    }
    q[7 + joint] = angle;
  }
  return q;
}

// `locked_joints` (optional): {URDF joint: value} held at that value (rad, or m for a prismatic
// joint: SI, as every key not named _deg), no degree of freedom of the robot, without a drive
// (a hand's fingers, say).
LockedJoints readLockedJoints(const YamlReader& root) {
  LockedJoints locked;
  if (!root.has("locked_joints")) {
    return locked;
  }
  const YamlReader node = root.child("locked_joints");
  for (const std::string& name : node.keys()) {
    locked[name] = node.child(name).asNumber(-10.0, 10.0);
  }
  return locked;
}

// `package_paths` (optional): {NAME: DIR} for the URDF's package://NAME/… meshes, DIR relative to
// the module's directory; packages not listed are looked for under ROS_PACKAGE_PATH.
PackagePaths readPackagePaths(const YamlReader& root, const std::filesystem::path& module_dir) {
  PackagePaths packages;
  if (!root.has("package_paths")) {
    return packages;
  }
  const YamlReader node = root.child("package_paths");
  for (const std::string& name : node.keys()) {
    const std::filesystem::path dir = module_dir / node.string(name);
    if (!std::filesystem::is_directory(dir)) {
      node.fail(name, "no directory " + dir.string());
    }
    packages[name] = dir;
  }
  return packages;
}

// `frames` (optional): frames the module adds, each on a parent frame (a URDF link or a frame
// added before it) at an offset, so that a URDF without sole, palm or camera links is used as it
// is: {NAME: {parent: FRAME, xyz: [m], rpy: [rad]}} (rpy about the parent's fixed x, y, z, as a
// URDF origin's).
void readFrames(Model& model, const YamlReader& root) {
  if (!root.has("frames")) {
    return;
  }
  const YamlReader frames = root.child("frames");
  for (const std::string& name : frames.keys()) {
    const YamlReader frame = frames.child(name);
    if (model.findFrame(name)) {
      frames.fail(name, "a frame (link) of that name already exists in " + model.source_file);
    }
    const int parent = frameOf(model, frame, "parent");
    const auto optional3 = [&frame](const std::string& key, double bound) {
      return frame.has(key) ? Eigen::Vector3d(frame.vector(key, 3, -bound, bound))
                            : Eigen::Vector3d::Zero();
    };
    const Eigen::Vector3d xyz = optional3("xyz", 10.0);
    const Eigen::Matrix3d R = rotationFromRpy(optional3("rpy", 7.0));
    const Frame& on = model.frames[parent];
    model.frames.push_back({name, on.body, on.X_body_frame * SE3{R, xyz}});
  }
}

// The lowest point of a mesh along z in a frame where its file's frame is X_frame_geom (m).
double lowestMeshPoint(const Model& model, const Geometry& geometry, const SE3& X_frame_geom) {
  std::vector<Eigen::Vector3d> vertices;
  try {
    vertices = readMeshVertices(geometry.mesh_file);
  } catch (const std::runtime_error& error) {
    throw config::LoadError(model.source_file, geometry.name, error.what());
  }
  double lowest = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& vertex : vertices) {
    lowest = std::min(lowest, X_frame_geom.actPoint(geometry.size.cwiseProduct(vertex)).z());
  }
  return lowest;
}

// The lowest point of a shape along z (m) in a frame where the shape's centre (a mesh's file
// frame) is at X_frame_geom.
double lowestPoint(const Model& model, const Geometry& geometry, const SE3& X_frame_geom) {
  const Eigen::Vector3d& c = X_frame_geom.p;
  const Eigen::Matrix3d& R = X_frame_geom.R;
  switch (geometry.shape) {
    case Geometry::Shape::kMesh:
      return lowestMeshPoint(model, geometry, X_frame_geom);
    case Geometry::Shape::kBox:
      return c.z() - 0.5 * R.row(2).cwiseAbs().dot(geometry.size);
    case Geometry::Shape::kCylinder: {
      const double axis_z = R(2, 2);
      return c.z() - 0.5 * geometry.size.y() * std::abs(axis_z) -
             geometry.size.x() * std::sqrt(std::max(0.0, 1.0 - axis_z * axis_z));
    }
    case Geometry::Shape::kSphere:
      return c.z() - geometry.size.x();
  }
  return c.z();
}

// A sole frame must face the floor at half-sitting (its z axis within 10° of the world's up,
// the base upright) and lie on the bottom of its foot body's collision shapes, if it has any,
// within 5 mm:
// a sole frame at the ankle would put the controller's contact centimetres above the floor.
void checkSole(const Model& model, const Data& half_sitting, const Foot& foot,
               const YamlReader& node) {
  constexpr double kMaxTilt = 10.0 * std::numbers::pi / 180.0;
  constexpr double kMaxGap = 0.005;  // m
  const Frame& sole = model.frames[foot.frame];
  const Eigen::Vector3d z = framePlacement(model, half_sitting, foot.frame).R.col(2);
  if (z.z() < std::cos(kMaxTilt)) {
    node.fail("frame", "sole frame '" + sole.name + "' does not face the floor at half-sitting (" +
                           "its z axis is " +
                           std::to_string(std::lround(std::acos(std::clamp(z.z(), -1.0, 1.0)) *
                                                      180.0 / std::numbers::pi)) +
                           " degrees from up)");
  }
  std::optional<double> lowest;
  for (const Geometry& geometry : model.geometries) {
    if (geometry.collision && geometry.body == sole.body) {
      const double z_low =
          lowestPoint(model, geometry, sole.X_body_frame.inverse() * geometry.X_body_geom);
      lowest = lowest ? std::min(*lowest, z_low) : z_low;
    }
  }
  if (lowest && std::abs(*lowest) > kMaxGap) {
    node.fail("frame", "sole frame '" + sole.name + "' is " +
                           std::to_string(std::lround(std::abs(*lowest) * 1000.0)) +
                           (*lowest < 0.0 ? " mm above" : " mm below") +
                           " the bottom of its foot's collision shapes (within 5 mm "
                           "wanted: place it on the sole, e.g. with frames)");
  }
}

std::vector<JointDrive> readDrives(Model& model, const YamlReader& node) {
  std::vector<JointDrive> drives;
  std::vector<bool> seen(model.njoints(), false);
  for (const std::string& name : node.keys()) {
    const int joint = jointOf(model, node, name);
    const YamlReader drive = node.child(name);
    drives.push_back({joint, drive.number("kp", 0.0, 1e6), drive.number("kd", 0.0, 1e5),
                      drive.number("armature", 0.0, 100.0)});
    // The motor's limits, replacing the URDF's (often placeholders) when given.
    model.tau_max[joint] = drive.numberOr("effort", model.tau_max[joint], 1e-3, 1e5);
    model.v_max[joint] = drive.numberOr("velocity", model.v_max[joint], 1e-3, 1e3);
    model.armature[6 + joint] = drives.back().armature;
    seen[joint] = true;
  }
  for (int j = 0; j < model.njoints(); ++j) {
    if (!seen[j]) {
      node.fail(model.jointName(j), "actuated joint of the URDF has no drive");
    }
  }
  return drives;
}

// `sensors` (optional): the IMU on the floating base's link and the force/torque sensors at the
// soles unless given; a force/torque sensor must be on its foot's body.
SensorFrames readSensors(const Model& model, const YamlReader& root, const Foot& left,
                         const Foot& right) {
  SensorFrames out;
  out.imu = *model.findFrame(model.body_names[0]);
  out.force_torque = {left.frame, right.frame};
  if (!root.has("sensors")) {
    return out;
  }
  const YamlReader sensors = root.child("sensors");
  if (sensors.has("imu")) {
    out.imu = frameOf(model, sensors.child("imu"), "frame");
  }
  if (sensors.has("force_torque")) {
    const YamlReader force = sensors.child("force_torque");
    const std::array<const char*, 2> sides{"left", "right"};
    const std::array<const Foot*, 2> feet{&left, &right};
    for (int side = 0; side < 2; ++side) {
      const YamlReader sensor = force.child(sides[side]);
      const int frame = frameOf(model, sensor, "frame");
      const int foot_body = model.frames[feet[side]->frame].body;
      if (model.frames[frame].body != foot_body) {
        sensor.fail("frame", "must be on the " + std::string(sides[side]) + " foot's body (" +
                                 model.body_names[foot_body] + ")");
      }
      out.force_torque[side] = frame;
    }
  }
  return out;
}

// `controller` (optional): {TASK: {stiffness, weight}}, either field optional.
std::map<std::string, TaskGainsOverride> readTaskGains(const YamlReader& root) {
  std::map<std::string, TaskGainsOverride> out;
  if (!root.has("controller")) {
    return out;
  }
  const YamlReader controller = root.child("controller");
  for (const std::string& task : controller.keys()) {
    if (std::find(kModuleTaskNames.begin(), kModuleTaskNames.end(), task) ==
        kModuleTaskNames.end()) {
      controller.fail(task, "not a controller task (posture, com, foot, torso, pelvis, hand)");
    }
    const YamlReader gains = controller.child(task);
    for (const std::string& key : gains.keys()) {
      if (key != "stiffness" && key != "weight") {
        gains.fail(key, "not a task gain (stiffness, weight)");
      }
    }
    TaskGainsOverride& setting = out[task];
    if (gains.has("stiffness")) {
      setting.stiffness = gains.number("stiffness", 0.0, 1e5);
    }
    if (gains.has("weight")) {
      setting.weight = gains.number("weight", 0.0, 1e6);
    }
  }
  return out;
}

}  // namespace

RobotModule loadRobotModule(const std::string& path) {
  const YamlReader root = YamlReader::loadFile(path);
  RobotModule module;
  module.file = path;
  module.name = root.string("name");
  const std::filesystem::path module_dir = std::filesystem::path(path).parent_path();
  const std::filesystem::path urdf = module_dir / root.string("urdf");
  try {
    module.model =
        loadUrdf(urdf.string(), readLockedJoints(root), readPackagePaths(root, module_dir));
  } catch (const UnknownLockedJoint& error) {
    root.child("locked_joints")
        .fail(error.joint(), "no moving joint of that name in " + urdf.string());
  }
  readFrames(module.model, root);
  const Model& model = module.model;
  module.friction = root.number("friction", 0.01, 5.0);
  const YamlReader feet = root.child("feet");
  module.left_foot = readFoot(model, feet.child("left"));
  module.right_foot = readFoot(model, feet.child("right"));
  const YamlReader hands = root.child("hands");
  module.left_hand = frameOf(model, hands.child("left"), "frame");
  module.right_hand = frameOf(model, hands.child("right"), "frame");
  module.torso = frameOf(model, root.child("torso"), "frame");
  module.camera = readCamera(model, root.child("camera"));
  module.sensors = readSensors(model, root, module.left_foot, module.right_foot);
  module.half_sitting = readHalfSitting(model, root.child("half_sitting_deg"));
  Data half_sitting(model);
  forwardKinematics(model, half_sitting, module.half_sitting, Eigen::VectorXd::Zero(model.nv));
  checkSole(model, half_sitting, module.left_foot, feet.child("left"));
  checkSole(model, half_sitting, module.right_foot, feet.child("right"));
  module.drives = readDrives(module.model, root.child("joints"));
  module.task_gains = readTaskGains(root);
  root.rejectUnknownKeys();
  return module;
}

}  // namespace servowalk::model
