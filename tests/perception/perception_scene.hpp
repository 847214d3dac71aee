#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <string>

#include "servowalk/model/robot_module.hpp"
#include "servowalk/model/standing_pose.hpp"
#include "servowalk/perception/tagged_target.hpp"
#include "servowalk/sim/mjcf_writer.hpp"
#include "servowalk/sim/simulation.hpp"
#include "servowalk/vision/pinhole_camera.hpp"
#include "servowalk/vision/target_observation.hpp"

namespace servowalk::perception::testing {

// Every field of an observation is finite (visible or not, none may be NaN).
inline bool allFinite(const vision::TargetObservation& o) {
  return std::isfinite(o.stamp) && o.pixel.allFinite() && o.normalised.allFinite() &&
         std::isfinite(o.depth) && o.X_camera_target.R.allFinite() &&
         o.X_camera_target.p.allFinite();
}

// hrp4like standing still in half-sitting on the floor (no physics steps: poses come from
// mj_forward) with a tagged target, which tests place relative to the head camera.
class PerceptionScene {
 public:
  explicit PerceptionScene(const TaggedTargetSpec& spec = {}, int offscreen_width = 640,
                           int offscreen_height = 480)
      : spec_(spec),
        module_(model::loadRobotModule(std::string(SERVOWALK_SOURCE_DIR) +
                                       "/robots/hrp4like/module.yaml")) {
    sim::SceneOptions options;
    options.offscreen_width = offscreen_width;
    options.offscreen_height = offscreen_height;
    options.shadow_size = 256;
    addTaggedTarget(spec_, options);
    simulation_ = std::make_unique<sim::Simulation>(writeSceneMjcf(module_, options),
                                                    "perception test scene");
    q_ = model::halfSittingOnFloor(module_);
    simulation_->setState(q_, Eigen::VectorXd::Zero(module_.model.nv));
    target_ = std::make_unique<TargetBody>(*simulation_, spec_.name);
    camera_id_ = findCamera(*simulation_, sim::kHeadCameraName);
  }

  sim::Simulation& simulation() { return *simulation_; }
  const model::RobotModule& module() const { return module_; }
  // The robot's configuration (nq): half-sitting on the floor.
  const Eigen::VectorXd& q() const { return q_; }
  const TaggedTargetSpec& spec() const { return spec_; }
  const TargetBody& target() const { return *target_; }
  int cameraId() const { return camera_id_; }
  vision::PinholeCamera nominalCamera() const {
    return vision::PinholeCamera::fromSpec(module_.camera);
  }
  model::SE3 X_world_camera() const { return opticalCameraPose(*simulation_, camera_id_); }

  // Places the target at X_camera_target and refreshes MuJoCo's derived poses.
  void placeInCamera(const model::SE3& X_camera_target) {
    target_->setPose(*simulation_, X_world_camera() * X_camera_target);
    mj_forward(simulation_->mujocoModel(), simulation_->mujocoData());
  }

  // The target facing the camera (its z toward the camera, its y up in the image) at p_camera,
  // then turned by `yaw` about its own y and `pitch` about its own x (rad).
  static model::SE3 facing(const Eigen::Vector3d& p_camera, double yaw = 0.0, double pitch = 0.0) {
    model::SE3 X;
    X.R = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal() *
          Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()).toRotationMatrix() *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitX()).toRotationMatrix();
    X.p = p_camera;
    return X;
  }

 private:
  TaggedTargetSpec spec_;
  model::RobotModule module_;
  std::unique_ptr<sim::Simulation> simulation_;
  std::unique_ptr<TargetBody> target_;
  int camera_id_ = -1;
  Eigen::VectorXd q_;
};

}  // namespace servowalk::perception::testing
