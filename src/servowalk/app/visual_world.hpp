#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "servowalk/app/visual_scenario.hpp"
#include "servowalk/model/robot_module.hpp"
#include "servowalk/perception/ground_truth_perception.hpp"
#include "servowalk/perception/image_perception.hpp"
#include "servowalk/perception/tagged_target.hpp"
#include "servowalk/sim/simulation.hpp"
#include "servowalk/vision/pinhole_camera.hpp"
#include "servowalk/vision/target_observation.hpp"

namespace servowalk::app {

// The simulated world of a visual-servoing run: the tagged target in the scene, moved as the
// scenario scripts it, and the perception backend that observes it through the head camera
// (ground truth or rendered images with AprilTag detection).
class VisualWorld {
 public:
  // The scene's target for a scenario's `target`.
  [[nodiscard]] static perception::TaggedTargetSpec targetSpec(const Target& target);

  // `out_dir` receives the image backend's frames and perception.csv (empty: nothing saved).
  VisualWorld(const Visual& visual, const model::RobotModule& module, sim::Simulation& simulation,
              const std::string& out_dir);
  VisualWorld(const VisualWorld&) = delete;
  VisualWorld& operator=(const VisualWorld&) = delete;
  ~VisualWorld();

  // Once a control tick, after the physics steps: captures if one is due and returns the
  // observation perception delivered by now.
  const vision::TargetObservation& observe(sim::Simulation& simulation);
  // Puts the target where the scenario has it at time t (s); call before the physics steps
  // that lead to t.
  void moveTarget(double t, sim::Simulation& simulation) const;

  // The ground truth: the target's scripted pose at t (world, where it is also while hidden
  // from the camera) and the head camera's optical pose in the simulator (world).
  [[nodiscard]] model::SE3 targetPose(double t) const { return visual_.target.poseAt(t); }
  [[nodiscard]] model::SE3 cameraPose(const sim::Simulation& simulation) const;
  // The noise-free observation the nominal camera at `X_world_camera` makes of a target at
  // `X_world_target`.
  [[nodiscard]] vision::TargetObservation project(const model::SE3& X_world_camera,
                                                  const model::SE3& X_world_target, double t) const;

  [[nodiscard]] const vision::PinholeCamera& camera() const { return camera_; }
  [[nodiscard]] bool imageBackend() const { return image_ != nullptr; }
  // True once perception delivered a capture (its observation is then a result).
  [[nodiscard]] bool hasDelivered() const;
  [[nodiscard]] std::int64_t captures() const;
  // The image backend's statistics; nullopt with ground truth.
  [[nodiscard]] std::optional<perception::ImagePerceptionStats> imageStats() const;

 private:
  const Visual& visual_;
  vision::PinholeCamera camera_;
  int camera_id_;  // MuJoCo's head camera
  perception::TargetBody body_;
  std::unique_ptr<perception::GroundTruthPerception> ground_truth_;
  std::unique_ptr<perception::ImagePerception> image_;
};

}  // namespace servowalk::app
