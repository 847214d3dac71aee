#pragma once

#include <Eigen/Core>
#include <array>
#include <string>

#include "servowalk/model/se3.hpp"
#include "servowalk/sim/mjcf_writer.hpp"
#include "servowalk/sim/simulation.hpp"

namespace servowalk::perception {

// A target object carrying an AprilTag tag36h11 on one face, added to a generated scene as a
// MuJoCo mocap body (no joint: it does not change the robot's qpos layout, and tests and
// scenarios move it by writing its pose).
//
// Target frame (= the MuJoCo body frame): origin at the centre of the tag, z out of the tagged
// face, x to the right and y up of the tag as it is printed (seen from the front, +z toward the
// viewer). AprilTag's own tag frame has x right, y down and z into the face; it is the target
// frame turned by π about x, and the image backend converts it, so that ground truth and
// estimate are the same frame. The black square spans ±tag_size_m/2 in x and y.
//
// Geometry: a thin plate (the tagged face at z = 0, the texture covering the tag and its white
// border) in front of a grey backing box, so the tag is seen from the front only.
struct TaggedTargetSpec {
  std::string name = "target";    // MuJoCo body name; geoms and assets are prefixed with it
  int tag_id = 0;                 // tag36h11 id, 0..586
  double tag_size_m = 0.16;       // edge of the black square (AprilTag's "tag size"), m
  double border_m = 0.04;         // white margin around the black square, m (≥ one cell)
  double backing_depth_m = 0.04;  // thickness of the backing box behind the tag, m
  model::SE3 X_world_target;      // initial pose
  bool collides = false;          // whether the robot can touch it
  int pixels_per_cell = 16;       // texture resolution
  // Where the tag texture PNG is written (MuJoCo 2.2.2 reads textures from files; the scene is
  // compiled from a private VFS that holds only the scene). Empty: the system temp directory.
  std::string texture_dir;
};

// MJCF elements of a target, for sim::SceneOptions::extra_assets and extra_worldbody.
struct TaggedTargetMjcf {
  std::string assets;        // <texture> and <material>
  std::string worldbody;     // the mocap <body>
  std::string texture_path;  // the PNG the texture reads (absolute)
};

// Writes the tag texture PNG (atomically, so parallel test processes may share it) and returns
// the MJCF of the target. Throws config::LoadError naming the faulty field of the spec.
[[nodiscard]] TaggedTargetMjcf writeTaggedTargetMjcf(const TaggedTargetSpec& spec);

// writeTaggedTargetMjcf, appended to the scene's extra assets and world bodies.
void addTaggedTarget(const TaggedTargetSpec& spec, sim::SceneOptions& scene);

// The four corners of the black square in the target frame (m), in AprilTag's detection
// order: p0 bottom-left, p1 bottom-right, p2 top-right, p3 top-left (as printed).
[[nodiscard]] std::array<Eigen::Vector3d, 4> tagCornersInTarget(double tag_size_m);

// A target in a compiled simulation, found by name.
class TargetBody {
 public:
  // Throws config::LoadError if the scene has no mocap body of that name.
  TargetBody(const sim::Simulation& simulation, const std::string& name);

  // X_world_target as MuJoCo last computed it (mj_step or mj_forward), the pose that a render
  // of the current data shows.
  [[nodiscard]] model::SE3 pose(const sim::Simulation& simulation) const;
  // Moves the target (its mocap pose); renders and pose() see it after the next mj_step or
  // mj_forward, as for any MuJoCo mocap body.
  void setPose(sim::Simulation& simulation, const model::SE3& X_world_target) const;

  [[nodiscard]] int bodyId() const { return body_id_; }

 private:
  int body_id_ = -1;
  int mocap_id_ = -1;
};

// X_world_camera of a MuJoCo camera in our optical convention (z forward, x right, y down),
// from MuJoCo's cam_xpos/cam_xmat (its cameras look along -z with y up). Throws
// config::LoadError when the scene has no camera of that name.
[[nodiscard]] int findCamera(const sim::Simulation& simulation, const std::string& name);
[[nodiscard]] model::SE3 opticalCameraPose(const sim::Simulation& simulation, int camera_id);

}  // namespace servowalk::perception
