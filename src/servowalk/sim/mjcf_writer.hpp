#pragma once

#include <array>
#include <filesystem>
#include <string>

#include "servowalk/model/robot_module.hpp"

namespace servowalk::sim {

// MuJoCo's time integrators available in 2.2.2.
enum class Integrator { kEuler, kRk4, kImplicit };

// Which of the robot's collision geoms MuJoCo collides with the floor: all of them, or only the
// feet's. A floor contact of any other geom ends a run as a fall, so its physics is never used;
// with kFeetOnly, FootContactSensor finds those contacts from the geoms' poses instead
// (floor_clearance.hpp, once a control tick), and MuJoCo's collision detection, run at every
// physics step, skips them, which makes it markedly cheaper. kFeetOnly needs a robot module; with
// self_collision on, the other geoms stay in MuJoCo's collision detection (for each other).
enum class FloorCollision { kAllGeoms, kFeetOnly };

// How the generated MuJoCo scene is built.
struct SceneOptions {
  double timestep = 0.001;  // physics step, s
  Integrator integrator = Integrator::kEuler;
  // The dynamics cross-check scene: no armature, no damping, no actuators, contacts disabled,
  // so that MuJoCo's M, qfrc_bias and Jacobians are those of the bare rigid-body tree.
  bool oracle = false;
  bool self_collision = false;  // collisions between the robot's own geoms
  FloorCollision floor_collision = FloorCollision::kAllGeoms;
  int offscreen_width = 640;   // px, size of the offscreen render buffer
  int offscreen_height = 480;  // px
  int shadow_size = 1024;      // px, shadow map (small: llvmpipe renders it on the CPU)
  // Where meshes MuJoCo cannot read are converted (prepareMeshFiles); empty: a directory
  // servowalk-meshes in the system's temporary directory.
  std::filesystem::path mesh_cache_dir;
  // MJCF elements of the scene's objects (for example a tagged target), added verbatim inside
  // <asset> and <worldbody> (after the robot's bodies).
  std::string extra_assets;
  std::string extra_worldbody;
};

// The MuJoCo geom group of the robot's visual geoms (its collision geoms are in group 0).
inline constexpr int kVisualGeomGroup = 1;
// The group of the sensors' sites, which MuJoCo does not draw by default.
inline constexpr int kSensorSiteGroup = 3;

// Name of the floor geom in every generated scene.
inline constexpr const char* kFloorGeomName = "floor";
// Name of the head camera in a scene built from a robot module.
inline constexpr const char* kHeadCameraName = "head_camera";

// Names of the sites of the robot module's sensors in a scene built from a module
// (model::RobotModule::sensors): the IMU's, and the force/torque sensors' (left, right).
inline constexpr const char* kImuSiteName = "imu";
inline constexpr std::array<const char*, 2> kForceTorqueSiteNames{"left_force_torque",
                                                                  "right_force_torque"};
// Names of the sites on the robot module's soles and palms (left, right), which MuJoCo does not
// draw by default: where the replay viewer reads the soles' and hands' poses. A sole's site is
// a box of the sole's rectangle (the module's length and width), 1 mm thick, centred on it.
inline constexpr std::array<const char*, 2> kSoleSiteNames{"left_sole", "right_sole"};
inline constexpr std::array<const char*, 2> kPalmSiteNames{"left_palm", "right_palm"};

// MJCF text of a scene holding the module's robot on a free joint (its MuJoCo bodies are our
// bodies, in our order, body frame = our body frame), a floor plane and lights. Each actuated
// joint gets a torque motor limited to ±tau_max (see the .cpp for why torque and not MuJoCo
// position servos), its armature from the module and its limits. The module's sensors are
// MuJoCo sensors (SensorReader reads them): joint positions and velocities, the IMU's
// orientation, gyro and accelerometer, the feet's force and torque, and, for grading only, the
// floating base's true pose and velocity; its soles and palms are sites (kSoleSiteNames,
// kPalmSiteNames). Mesh geometries become MuJoCo meshes (their files from
// prepareMeshFiles, converted into options.mesh_cache_dir where needed); a foot whose collision
// geometry has a mesh meets the floor through a box under its sole, the module's sole
// rectangle, and its meshes do not.
[[nodiscard]] std::string writeSceneMjcf(const model::RobotModule& module,
                                         const SceneOptions& options);

// The oracle scene (SceneOptions::oracle) of a bare Model, for dynamics cross-checks.
[[nodiscard]] std::string writeOracleMjcf(const model::Model& model);

}  // namespace servowalk::sim
