#include "servowalk/sim/mjcf_writer.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "servowalk/sim/mesh_files.hpp"

namespace servowalk::sim {

// Actuation choice: each joint gets a plain torque motor and the position servo (PositionServo)
// computes τ = kp (q_ref - q) + kd (q̇_ref - q̇) from fresh qpos/qvel before every physics step,
// as mc_mujoco does, rather than MuJoCo `<general>` position actuators:
//  - one actuator kind serves both modes of the controller (position: our PD; torque: the QP's
//    τ), so switching mode changes no scene;
//  - the torque actually applied is known exactly, for the logs and the τ/τ_max ratio;
//  - explicit PD at 1 ms is stable because the module gives each joint a realistic armature
//    (the effective inertia must exceed h·kd/2 + h²·kp/4, which
//    PositionServo::firstUnstableJoint checks at load time), and the Euler integrator then
//    needs no implicit actuator terms.
namespace {

using model::Geometry;
using model::Model;
using model::SE3;

std::string integratorName(Integrator integrator) {
  switch (integrator) {
    case Integrator::kEuler:
      return "Euler";
    case Integrator::kRk4:
      return "RK4";
    case Integrator::kImplicit:
      return "implicit";
  }
  return "Euler";
}

// Streams numbers at full precision, so that the scene reproduces the Model to round-off.
class Numbers {
 public:
  template <typename Derived>
  static std::string join(const Eigen::DenseBase<Derived>& values) {
    std::ostringstream out;
    out.precision(17);
    for (Eigen::Index i = 0; i < values.size(); ++i) {
      out << (i == 0 ? "" : " ") << values(i);
    }
    return out.str();
  }
  static std::string one(double value) { return join(Eigen::Matrix<double, 1, 1>(value)); }
  // MuJoCo quaternion order: w, x, y, z.
  static std::string quat(const Eigen::Matrix3d& R) {
    const Eigen::Quaterniond quat(R);
    return join(Eigen::Vector4d(quat.w(), quat.x(), quat.y(), quat.z()));
  }
  static std::string pose(const SE3& X) {
    return "pos=\"" + join(X.p) + "\" quat=\"" + quat(X.R) + "\"";
  }
};

class MjcfWriter {
 public:
  MjcfWriter(const Model& model, const model::RobotModule* module, const SceneOptions& options)
      : model_(model), module_(module), options_(options), children_(model.nbodies) {
    for (int i = 1; i < model.nbodies; ++i) {
      children_[model.parents[i]].push_back(i);
    }
    const bool meshes = std::any_of(model.geometries.begin(), model.geometries.end(),
                                    [](const Geometry& g) { return isMesh(g); });
    sole_boxes_.assign(model.nbodies, nullptr);
    if (module != nullptr) {
      for (const model::Foot* foot : {&module->left_foot, &module->right_foot}) {
        const int body = model.frames[foot->frame].body;
        if (std::any_of(
                model.geometries.begin(), model.geometries.end(),
                [body](const Geometry& g) { return g.body == body && g.collision && isMesh(g); })) {
          sole_boxes_[body] = foot;
        }
      }
    }
    if (meshes) {
      mesh_files_ =
          prepareMeshFiles(model, options.mesh_cache_dir.empty()
                                      ? std::filesystem::temp_directory_path() / "servowalk-meshes"
                                      : options.mesh_cache_dir);
    }
  }

  std::string write() {
    out_ << "<mujoco model=\"" << model_.name << "\">\n";
    writeHeader();
    out_ << "  <worldbody>\n";
    writeWorld();
    writeBody(0, 2);
    // After the robot: its MuJoCo body ids stay our body indices + 1 (Simulation and
    // FootContactSensor rely on it).
    out_ << options_.extra_worldbody;
    out_ << "  </worldbody>\n";
    writeEqualities();
    writeActuators();
    writeSensors();
    out_ << "</mujoco>\n";
    return out_.str();
  }

 private:
  // <size>: room for 100 contacts (4 pyramid rows each) and the joint limits, well above what a
  // walk uses (d->maxuse_*). The stack is set explicitly (16 MB, room for dense nefc x nefc
  // work at the full njmax): the stack MuJoCo would size from njmax is many times larger and
  // is zeroed at load, which slows every run's start.
  void writeHeader() {
    out_ << "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
         << "  <size njmax=\"500\" nconmax=\"100\" nstack=\"2000000\"/>\n"
         << "  <option timestep=\"" << Numbers::one(options_.timestep) << "\" integrator=\""
         << integratorName(options_.integrator) << "\" gravity=\"" << Numbers::join(model_.gravity)
         << "\">\n";
    if (options_.oracle) {
      out_ << "    <flag contact=\"disable\"/>\n";
    }
    out_
        << "  </option>\n"
        << "  <visual>\n"
        << "    <global offwidth=\"" << options_.offscreen_width << "\" offheight=\""
        << options_.offscreen_height << "\"/>\n"
        << "    <quality shadowsize=\"" << options_.shadow_size << "\" offsamples=\"0\"/>\n"
        << "    <map znear=\"0.01\"/>\n"
        << "  </visual>\n"
        << "  <asset>\n"
        << "    <texture name=\"grid\" type=\"2d\" builtin=\"checker\" rgb1=\"0.3 0.35 0.4\" "
           "rgb2=\"0.45 0.5 0.55\" width=\"256\" height=\"256\"/>\n"
        << "    <material name=\"floor\" texture=\"grid\" texrepeat=\"8 8\" reflectance=\"0\"/>\n"
        << "    <texture name=\"sky\" type=\"skybox\" builtin=\"gradient\" rgb1=\"0.78 0.85 0.93\" "
           "rgb2=\"0.42 0.52 0.66\" width=\"64\" height=\"64\"/>\n"
        << meshAssets() << options_.extra_assets << "  </asset>\n";
  }

  static bool isMesh(const Geometry& geometry) { return geometry.shape == Geometry::Shape::kMesh; }

  static std::string meshName(const Geometry& geometry) { return geometry.name + "/mesh"; }

  // One <mesh> per mesh geometry: each has its own scale.
  std::string meshAssets() const {
    std::string out;
    for (std::size_t i = 0; i < model_.geometries.size(); ++i) {
      const Geometry& geometry = model_.geometries[i];
      if (isMesh(geometry)) {
        out += "    <mesh name=\"" + meshName(geometry) + "\" file=\"" + mesh_files_[i].string() +
               "\" scale=\"" + Numbers::join(geometry.size) + "\"/>\n";
      }
    }
    return out;
  }

  void writeWorld() {
    out_ << "    <light name=\"sun\" directional=\"true\" pos=\"0 0 4\" dir=\"0.3 0.2 -1\" "
            "castshadow=\"false\" diffuse=\"0.7 0.7 0.7\"/>\n"
         << "    <light name=\"fill\" directional=\"true\" pos=\"0 0 4\" dir=\"-0.3 -0.2 -1\" "
            "castshadow=\"false\" diffuse=\"0.3 0.3 0.3\"/>\n"
         << "    <geom name=\"" << kFloorGeomName
         << "\" type=\"plane\" size=\"0 0 0.05\" material=\"floor\" friction=\"" << friction()
         << "\"/>\n";
  }

  void writeBody(int body, int depth) {
    const std::string indent(2 * static_cast<std::size_t>(depth), ' ');
    out_ << indent << "<body name=\"" << model_.body_names[body] << "\" "
         << Numbers::pose(body == 0 ? SE3::identity() : model_.X_parent_body[body]) << ">\n";
    writeJoint(body, indent + "  ");
    writeInertial(body, indent + "  ");
    for (const Geometry& geometry : model_.geometries) {
      if (geometry.body == body) {
        writeGeom(geometry, indent + "  ");
      }
    }
    writeSoleBox(body, indent + "  ");
    writeCamera(body, indent + "  ");
    writeSensorSites(body, indent + "  ");
    for (int child : children_[body]) {
      writeBody(child, depth + 1);
    }
    out_ << indent << "</body>\n";
  }

  void writeJoint(int body, const std::string& indent) {
    if (body == 0) {
      out_ << indent << "<freejoint name=\"" << model_.joint_names[0] << "\"/>\n";
      return;
    }
    const bool revolute = model_.joint_types[body] == model::JointType::kRevolute;
    const bool mimic = model_.mimic_leader[body] >= 0;
    const int iv = model_.idx_v[body];
    // A mimic joint has no drive, so no rotor, and no range: its leader's keeps it in its own
    // (the loader narrows the leader's to it), through the joint equality (writeEqualities).
    out_ << indent << "<joint name=\"" << model_.joint_names[body] << "\" type=\""
         << (revolute ? "hinge" : "slide") << "\" axis=\"" << Numbers::join(model_.joint_axes[body])
         << "\" damping=\"0\" armature=\""
         << Numbers::one(options_.oracle || mimic ? 0.0 : model_.armature[iv]) << "\"";
    const double lower = model_.q_lower[iv - 6];
    const double upper = model_.q_upper[iv - 6];
    if (!mimic && std::isfinite(lower) && std::isfinite(upper)) {
      out_ << " limited=\"true\" range=\"" << Numbers::join(Eigen::Vector2d(lower, upper)) << "\"";
    }
    out_ << "/>\n";
  }

  // Principal axes computed here rather than with `fullinertia`: MuJoCo's iterative 3x3
  // eigensolver leaves ≈1e-10 relative errors, Eigen's closed form round-off only.
  void writeInertial(int body, const std::string& indent) {
    const model::Inertia& inertia = model_.inertias[body];
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> principal(inertia.I_com);
    Eigen::Matrix3d R_body_principal = principal.eigenvectors();
    if (R_body_principal.determinant() < 0.0) {
      R_body_principal.col(2) *= -1.0;
    }
    out_ << indent << "<inertial pos=\"" << Numbers::join(inertia.com) << "\" quat=\""
         << Numbers::quat(R_body_principal) << "\" mass=\"" << Numbers::one(inertia.mass)
         << "\" diaginertia=\"" << Numbers::join(principal.eigenvalues()) << "\"/>\n";
  }

  void writeGeom(const Geometry& geometry, const std::string& indent) {
    out_ << indent << "<geom name=\"" << geometry.name << "\" "
         << Numbers::pose(geometry.X_body_geom) << " " << shapeAttributes(geometry) << " rgba=\""
         << Numbers::join(geometry.rgba) << "\"";
    if (geometry.collision) {
      out_ << collisionBits(geometry.body, !(isMesh(geometry) && hasSoleBox(geometry.body)))
           << " friction=\"" << friction() << "\"";
    } else {
      out_ << " contype=\"0\" conaffinity=\"0\" group=\"" << kVisualGeomGroup << "\"";
    }
    out_ << "/>\n";
  }

  // A foot whose collision geometry has a mesh meets the floor through the module's sole
  // rectangle: a box on the sole frame, its bottom face the sole, kSoleBoxThickness thick.
  bool hasSoleBox(int body) const { return sole_boxes_[body] != nullptr; }

  void writeSoleBox(int body, const std::string& indent) {
    if (!hasSoleBox(body)) {
      return;
    }
    constexpr double kSoleBoxThickness = 0.01;  // m
    const model::Foot& foot = *sole_boxes_[body];
    const model::Frame& sole = model_.frames[foot.frame];
    const SE3 X_body_box =
        sole.X_body_frame *
        SE3{Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.0, 0.0, kSoleBoxThickness / 2)};
    out_ << indent << "<geom name=\"" << sole.name << "/sole_box\" " << Numbers::pose(X_body_box)
         << " type=\"box\" size=\""
         << Numbers::join(Eigen::Vector3d(foot.length, foot.width, kSoleBoxThickness) / 2.0)
         << "\" rgba=\"0.5 0.5 0.5 1\"" << collisionBits(body, true) << " friction=\"" << friction()
         << "\"/>\n";
  }

  // contype and conaffinity. The floor keeps MuJoCo's defaults (1, 1); the robot's geoms meet
  // each other through bit 2 when self_collision is on, and the floor through bit 1 in their
  // contype: all of them, or with kFeetOnly the feet's only; never a foot's meshes when a sole
  // box stands for them (`floor_allowed` false).
  std::string collisionBits(int body, bool floor_allowed) const {
    const bool floor =
        floor_allowed && (options_.floor_collision == FloorCollision::kAllGeoms || isFoot(body));
    const int self = options_.self_collision ? 2 : 0;
    return " contype=\"" + std::to_string((floor ? 1 : 0) | self) + "\" conaffinity=\"" +
           std::to_string(self) + "\"";
  }

  bool isFoot(int body) const {
    if (module_ == nullptr) {
      throw std::invalid_argument("SceneOptions::floor_collision kFeetOnly needs a robot module");
    }
    return body == model_.frames[module_->left_foot.frame].body ||
           body == model_.frames[module_->right_foot.frame].body;
  }

  static std::string shapeAttributes(const Geometry& geometry) {
    switch (geometry.shape) {
      case Geometry::Shape::kMesh:
        return "type=\"mesh\" mesh=\"" + meshName(geometry) + "\"";
      case Geometry::Shape::kBox:
        return "type=\"box\" size=\"" + Numbers::join(geometry.size / 2.0) + "\"";
      case Geometry::Shape::kCylinder:
        return "type=\"cylinder\" size=\"" +
               Numbers::join(Eigen::Vector2d(geometry.size.x(), geometry.size.y() / 2.0)) + "\"";
      case Geometry::Shape::kSphere:
        return "type=\"sphere\" size=\"" + Numbers::one(geometry.size.x()) + "\"";
    }
    return "";
  }

  // MuJoCo cameras look along their -z with y up; our optical frame looks along z with y down.
  void writeCamera(int body, const std::string& indent) {
    if (module_ == nullptr || options_.oracle) {
      return;
    }
    const model::CameraSpec& camera = module_->camera;
    const model::Frame& frame = model_.frames[camera.frame];
    if (frame.body != body || camera.width <= 0 || camera.height <= 0) {
      return;
    }
    const Eigen::Matrix3d R_optical_mjcam = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
    const SE3 X_body_mjcam{frame.X_body_frame.R * R_optical_mjcam, frame.X_body_frame.p};
    const double fovy_rad =
        2.0 * std::atan(std::tan(camera.hfov / 2.0) * camera.height / camera.width);
    out_ << indent << "<camera name=\"" << kHeadCameraName << "\" " << Numbers::pose(X_body_mjcam)
         << " fovy=\"" << Numbers::one(fovy_rad * 180.0 / std::numbers::pi) << "\"/>\n";
  }

  bool hasSensors() const { return module_ != nullptr && !options_.oracle; }

  void writeSite(const char* name, int frame, const std::string& indent,
                 const std::string& shape = "size=\"0.005\"") {
    out_ << indent << "<site name=\"" << name << "\" "
         << Numbers::pose(model_.frames[frame].X_body_frame) << " " << shape << " group=\""
         << kSensorSiteGroup << "\"/>\n";
  }

  void writeSensorSites(int body, const std::string& indent) {
    if (!hasSensors()) {
      return;
    }
    const model::SensorFrames& sensors = module_->sensors;
    if (model_.frames[sensors.imu].body == body) {
      writeSite(kImuSiteName, sensors.imu, indent);
    }
    for (int side = 0; side < 2; ++side) {
      if (model_.frames[sensors.force_torque[side]].body == body) {
        writeSite(kForceTorqueSiteNames[side], sensors.force_torque[side], indent);
      }
    }
    const std::array<const model::Foot*, 2> feet{&module_->left_foot, &module_->right_foot};
    const std::array<int, 2> palms{module_->left_hand, module_->right_hand};
    for (int side = 0; side < 2; ++side) {
      const model::Foot& foot = *feet[side];
      if (model_.frames[foot.frame].body == body) {
        constexpr double kSoleSiteThickness = 0.001;  // m
        const Eigen::Vector3d half(foot.length / 2.0, foot.width / 2.0, kSoleSiteThickness / 2.0);
        writeSite(kSoleSiteNames[side], foot.frame, indent,
                  "type=\"box\" size=\"" + Numbers::join(half) + "\"");
      }
      if (model_.frames[palms[side]].body == body) {
        writeSite(kPalmSiteNames[side], palms[side], indent);
      }
    }
  }

  // Encoders, IMU and force/torque sensors, then the base's true state (for grading). The
  // sensors' names are SensorReader's.
  void writeSensors() {
    if (!hasSensors()) {
      return;
    }
    out_ << "  <sensor>\n";
    for (int joint = 0; joint < model_.njoints(); ++joint) {
      const std::string& name = model_.jointName(joint);
      out_ << "    <jointpos name=\"q_" << name << "\" joint=\"" << name << "\"/>\n"
           << "    <jointvel name=\"v_" << name << "\" joint=\"" << name << "\"/>\n";
    }
    out_ << "    <framequat name=\"imu_quat\" objtype=\"site\" objname=\"" << kImuSiteName
         << "\"/>\n"
         << "    <gyro name=\"imu_gyro\" site=\"" << kImuSiteName << "\"/>\n"
         << "    <accelerometer name=\"imu_accelerometer\" site=\"" << kImuSiteName << "\"/>\n";
    for (const char* site : kForceTorqueSiteNames) {
      out_ << "    <force name=\"" << site << "_force\" site=\"" << site << "\"/>\n"
           << "    <torque name=\"" << site << "_torque\" site=\"" << site << "\"/>\n";
    }
    const std::string& base = model_.body_names[0];
    for (const char* kind : {"framepos", "framequat", "framelinvel", "frameangvel"}) {
      out_ << "    <" << kind << " name=\"truth_" << kind << "\" objtype=\"xbody\" objname=\""
           << base << "\"/>\n";
    }
    out_ << "  </sensor>\n";
  }

  // A mimic joint follows its leader through MuJoCo's joint equality, q = offset + multiplier ·
  // q_leader (polycoef's constant and linear terms).
  void writeEqualities() {
    std::string out;
    for (int body = 1; body < model_.nbodies; ++body) {
      const int leader = model_.mimic_leader[body];
      if (leader >= 0) {
        out += "    <joint name=\"" + model_.joint_names[body] + "/mimic\" joint1=\"" +
               model_.joint_names[body] + "\" joint2=\"" + model_.joint_names[leader] +
               "\" polycoef=\"" + Numbers::one(model_.mimic_offset[body]) + " " +
               Numbers::one(model_.mimic_multiplier[body]) + " 0 0 0\"/>\n";
      }
    }
    if (!out.empty()) {
      out_ << "  <equality>\n" << out << "  </equality>\n";
    }
  }

  // Torque motors in actuated-joint order: ctrl[j] is the torque of joint j (N m or N).
  void writeActuators() {
    if (options_.oracle || model_.njoints() == 0) {
      return;
    }
    out_ << "  <actuator>\n";
    for (int joint = 0; joint < model_.njoints(); ++joint) {
      const std::string& name = model_.jointName(joint);
      const double tau_max = model_.tau_max[joint];
      out_ << "    <motor name=\"" << name << "\" joint=\"" << name
           << "\" gear=\"1\" ctrllimited=\"true\" ctrlrange=\""
           << Numbers::join(Eigen::Vector2d(-tau_max, tau_max)) << "\"/>\n";
    }
    out_ << "  </actuator>\n";
  }

  // Sliding, torsional and rolling coefficients; MuJoCo takes the larger of two geoms'.
  std::string friction() const {
    const double mu = module_ != nullptr ? module_->friction : 1.0;
    return Numbers::join(Eigen::Vector3d(mu, 0.005, 0.0001));
  }

  const Model& model_;
  const model::RobotModule* module_;
  SceneOptions options_;
  std::vector<std::vector<int>> children_;
  std::vector<std::filesystem::path> mesh_files_;  // per geometry, for its MuJoCo mesh
  std::vector<const model::Foot*> sole_boxes_;     // per body: the foot its sole box is, if any
  std::ostringstream out_;
};

}  // namespace

std::string writeSceneMjcf(const model::RobotModule& module, const SceneOptions& options) {
  return MjcfWriter(module.model, &module, options).write();
}

std::string writeOracleMjcf(const model::Model& model) {
  SceneOptions options;
  options.oracle = true;
  return MjcfWriter(model, nullptr, options).write();
}

}  // namespace servowalk::sim
