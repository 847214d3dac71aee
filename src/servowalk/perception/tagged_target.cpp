#include "servowalk/perception/tagged_target.hpp"

#include <mujoco/mujoco.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "servowalk/config/load_error.hpp"
#include "servowalk/perception/png_writer.hpp"
#include "servowalk/perception/tag_image.hpp"

namespace servowalk::perception {

namespace {

constexpr const char* kSpecName = "tagged target";
constexpr double kPlateThickness_m = 0.001;

std::string join(const Eigen::VectorXd& values) {
  std::ostringstream out;
  out.precision(17);
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    out << (i == 0 ? "" : " ") << values(i);
  }
  return out.str();
}

// MuJoCo quaternion order: w, x, y, z.
std::string mujocoQuat(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond quat(R);
  return join(Eigen::Vector4d(quat.w(), quat.x(), quat.y(), quat.z()));
}

void check(const TaggedTargetSpec& spec) {
  const auto fail = [](const std::string& key, const std::string& what) {
    throw config::LoadError(kSpecName, key, what);
  };
  if (spec.name.empty()) {
    fail("name", "must not be empty");
  }
  if (spec.tag_id < 0 || spec.tag_id >= tag36h11CodeCount()) {
    fail("tag_id", "tag36h11 has ids 0.." + std::to_string(tag36h11CodeCount() - 1) + " (got " +
                       std::to_string(spec.tag_id) + ")");
  }
  if (!(spec.tag_size_m > 0.0)) {
    fail("tag_size_m", "must be positive");
  }
  // AprilTag needs light around the black square; one cell is its documented minimum.
  if (!(spec.border_m >= 0.99 * spec.tag_size_m / kTag36h11CellsAcross)) {
    fail("border_m", "must be at least one tag cell (tag_size_m / 8)");
  }
  if (!(spec.backing_depth_m > 0.0)) {
    fail("backing_depth_m", "must be positive");
  }
  if (spec.pixels_per_cell < 1 || spec.pixels_per_cell > 128) {
    fail("pixels_per_cell", "must be within 1..128");
  }
}

std::filesystem::path textureDirectory(const TaggedTargetSpec& spec) {
  return spec.texture_dir.empty() ? std::filesystem::temp_directory_path() / "servowalk_tags"
                                  : std::filesystem::path(spec.texture_dir);
}

}  // namespace

std::array<Eigen::Vector3d, 4> tagCornersInTarget(double tag_size_m) {
  const double h = 0.5 * tag_size_m;
  return {Eigen::Vector3d(-h, -h, 0.0), Eigen::Vector3d(h, -h, 0.0), Eigen::Vector3d(h, h, 0.0),
          Eigen::Vector3d(-h, h, 0.0)};
}

namespace {

// The post the target stands on, for pictures: a slim cylinder from the backing's centre down to
// the floor below it and a disc on the floor, in the target's body frame (so a moving target
// carries it), drawn only (no contact). None for a target at or below the floor.
std::string postGeoms(const TaggedTargetSpec& spec, double plate_half_m) {
  const model::SE3& X = spec.X_world_target;
  const Eigen::Vector3d top_target(0.0, 0.0, -kPlateThickness_m - 0.5 * spec.backing_depth_m);
  const Eigen::Vector3d top_world = X.actPoint(top_target);
  if (!(top_world.z() - plate_half_m > 0.05)) {
    return "";
  }
  const Eigen::Vector3d floor_target =
      X.R.transpose() * (Eigen::Vector3d(top_world.x(), top_world.y(), 0.0) - X.p);
  const Eigen::Vector3d disc_target =
      X.R.transpose() * (Eigen::Vector3d(top_world.x(), top_world.y(), 0.01) - X.p);
  const Eigen::Vector3d disc_top =
      X.R.transpose() * (Eigen::Vector3d(top_world.x(), top_world.y(), 0.0) - X.p);
  std::ostringstream out;
  out << "      <geom name=\"" << spec.name << "_post\" type=\"cylinder\" size=\"0.02\" fromto=\""
      << join(top_target) << " " << join(floor_target)
      << "\" rgba=\"0.3 0.3 0.33 1\" contype=\"0\" conaffinity=\"0\"/>\n"
      << "      <geom name=\"" << spec.name
      << "_post_base\" type=\"cylinder\" size=\"0.12\" fromto=\"" << join(disc_target) << " "
      << join(disc_top) << "\" rgba=\"0.3 0.3 0.33 1\" contype=\"0\" conaffinity=\"0\"/>\n";
  return out.str();
}

}  // namespace

TaggedTargetMjcf writeTaggedTargetMjcf(const TaggedTargetSpec& spec) {
  check(spec);
  const double cell_m = spec.tag_size_m / kTag36h11CellsAcross;
  const double px_per_m = spec.pixels_per_cell / cell_m;
  const int border_px = static_cast<int>(std::lround(spec.border_m * px_per_m));
  const GrayImage image = makeTag36h11Image(spec.tag_id, spec.pixels_per_cell, border_px);
  const double plate_half_m = 0.5 * image.width / px_per_m;

  // MuJoCo maps a 2D texture onto a box's +z face with the image's first row at +y and its
  // columns along +x (checked by ImagePerceptionTest: estimate and truth agree to 0.1°): the PNG is
  // written as printed, top row first.
  std::error_code ignored;
  const std::filesystem::path directory = textureDirectory(spec);
  std::filesystem::create_directories(directory, ignored);
  const std::filesystem::path path =
      std::filesystem::absolute(directory / ("tag36h11_" + std::to_string(spec.tag_id) + "_" +
                                             std::to_string(spec.pixels_per_cell) + "_" +
                                             std::to_string(border_px) + ".png"));
  const std::filesystem::path partial =
      path.string() + ".partial." + std::to_string(static_cast<long>(::getpid()));
  std::string error;
  if (!writePng(partial.string(), image.pixels.data(), image.width, image.height,
                PngChannels::kGray, &error)) {
    throw config::LoadError(kSpecName, "texture_dir", error);
  }
  std::filesystem::rename(partial, path, ignored);
  if (ignored) {
    throw config::LoadError(kSpecName, "texture_dir",
                            "cannot move " + partial.string() + " to " + path.string());
  }

  const std::string& name = spec.name;
  TaggedTargetMjcf mjcf;
  mjcf.texture_path = path.string();
  std::ostringstream assets;
  assets << "    <texture name=\"" << name << "_tag\" type=\"2d\" file=\"" << mjcf.texture_path
         << "\"/>\n"
         << "    <material name=\"" << name << "_tag\" texture=\"" << name
         << "_tag\" specular=\"0\" shininess=\"0\" reflectance=\"0\"/>\n";
  mjcf.assets = assets.str();

  const std::string contact = spec.collides ? "" : " contype=\"0\" conaffinity=\"0\"";
  const Eigen::Vector3d plate_size(plate_half_m, plate_half_m, 0.5 * kPlateThickness_m);
  const Eigen::Vector3d backing_size(plate_half_m, plate_half_m, 0.5 * spec.backing_depth_m);
  std::ostringstream body;
  body << "    <body name=\"" << name << "\" mocap=\"true\" pos=\"" << join(spec.X_world_target.p)
       << "\" quat=\"" << mujocoQuat(spec.X_world_target.R) << "\">\n"
       << "      <geom name=\"" << name << "_tag\" type=\"box\" size=\"" << join(plate_size)
       << "\" pos=\"0 0 " << join(Eigen::Matrix<double, 1, 1>(-0.5 * kPlateThickness_m))
       << "\" material=\"" << name << "_tag\"" << contact << "/>\n"
       << "      <geom name=\"" << name << "_backing\" type=\"box\" size=\"" << join(backing_size)
       << "\" pos=\"0 0 "
       << join(Eigen::Matrix<double, 1, 1>(-kPlateThickness_m - 0.5 * spec.backing_depth_m))
       << "\" rgba=\"0.55 0.55 0.6 1\"" << contact << "/>\n"
       << postGeoms(spec, plate_half_m) << "    </body>\n";
  mjcf.worldbody = body.str();
  return mjcf;
}

void addTaggedTarget(const TaggedTargetSpec& spec, sim::SceneOptions& scene) {
  const TaggedTargetMjcf mjcf = writeTaggedTargetMjcf(spec);
  scene.extra_assets += mjcf.assets;
  scene.extra_worldbody += mjcf.worldbody;
}

TargetBody::TargetBody(const sim::Simulation& simulation, const std::string& name) {
  const mjModel* m = simulation.mujocoModel();
  body_id_ = mj_name2id(m, mjOBJ_BODY, name.c_str());
  if (body_id_ < 0 || m->body_mocapid[body_id_] < 0) {
    throw config::LoadError("scene", name, "no mocap body of this name (the tagged target)");
  }
  mocap_id_ = m->body_mocapid[body_id_];
}

model::SE3 TargetBody::pose(const sim::Simulation& simulation) const {
  const mjData* d = simulation.mujocoData();
  const double* q = d->xquat + 4 * body_id_;
  model::SE3 X_world_target;
  X_world_target.R = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  X_world_target.p = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * body_id_);
  return X_world_target;
}

void TargetBody::setPose(sim::Simulation& simulation, const model::SE3& X_world_target) const {
  mjData* d = simulation.mujocoData();
  Eigen::Map<Eigen::Vector3d>(d->mocap_pos + 3 * mocap_id_) = X_world_target.p;
  const Eigen::Quaterniond quat(X_world_target.R);
  double* q = d->mocap_quat + 4 * mocap_id_;
  q[0] = quat.w();
  q[1] = quat.x();
  q[2] = quat.y();
  q[3] = quat.z();
}

int findCamera(const sim::Simulation& simulation, const std::string& name) {
  const int id = mj_name2id(simulation.mujocoModel(), mjOBJ_CAMERA, name.c_str());
  if (id < 0) {
    throw config::LoadError("scene", name, "no camera of this name");
  }
  return id;
}

model::SE3 opticalCameraPose(const sim::Simulation& simulation, int camera_id) {
  const mjData* d = simulation.mujocoData();
  // cam_xmat is row-major R_world_mjcam; the optical frame flips MuJoCo's y and z.
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_world_mjcam(d->cam_xmat +
                                                                                     9 * camera_id);
  model::SE3 X_world_camera;
  X_world_camera.R = R_world_mjcam * Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  X_world_camera.p = Eigen::Map<const Eigen::Vector3d>(d->cam_xpos + 3 * camera_id);
  return X_world_camera;
}

}  // namespace servowalk::perception
