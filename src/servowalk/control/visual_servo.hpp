#pragma once

#include <Eigen/Core>
#include <optional>

#include "servowalk/model/data.hpp"
#include "servowalk/model/robot_module.hpp"
#include "servowalk/model/se3.hpp"
#include "servowalk/vision/image_point_task.hpp"
#include "servowalk/vision/pbvs_task.hpp"
#include "servowalk/vision/pinhole_camera.hpp"
#include "servowalk/vision/target_observation.hpp"
#include "servowalk/vision/target_tracker.hpp"
#include "servowalk/wbc/controller.hpp"

namespace servowalk::control {

// The IBVS gaze: the target centre driven to a point of the head camera's image.
struct GazeSettings {
  double start = 0.5;                      // s, on the clock of the controller's tick(t)
  std::optional<Eigen::Vector2d> desired;  // px of the module's camera; default: the centre
  wbc::TaskSetting gains{2.0, 500.0};      // stiffness 1/s², weight
};

// The PBVS hand task: a hand frame driven to the target pose composed with a grasp offset.
struct HandServoSettings {
  wbc::Foot hand = wbc::Foot::kRight;  // which hand (the feet's indexing)
  double start = 0.5;                  // s, on the clock of the controller's tick(t)
  model::SE3 X_target_desired;         // the desired hand pose in the target's frame
  wbc::TaskSetting gains{2.0, 500.0};
};

// Visual servoing's settings: the tracker and either task or both.
struct VisualServoSettings {
  vision::TargetTracker::Settings tracker;
  std::optional<GazeSettings> gaze;
  std::optional<HandServoSettings> hand;

  // Start of the later of the two tasks, s.
  [[nodiscard]] double start() const;
};

// Visual servoing inside the whole-body QP (Agravante & Chaumette): a vision::TargetTracker and
// the IBVS gaze (vision::ImagePointTask on the module's camera frame) and PBVS hand
// (vision::PbvsTask) tasks, added to a WholeBodyController's QP. Each tick, before the
// controller's: the latest observation is placed in the world with the camera pose of its
// capture time, in the kinematics of the state the QP solves at (the integrated one in
// position mode: the world the tasks servo in, so that a drift of the controller's floating
// base from the real one does not bias them); the tracker's estimate becomes both tasks'
// target. A task has weight 0 before its start and until the target was first seen; a target
// lost is held at its last estimate, so the robot holds still. Allocates only when built.
class VisualServo {
 public:
  // Adds the tasks to `controller`'s QP, which must outlive this.
  VisualServo(const model::RobotModule& robot, const VisualServoSettings& settings,
              wbc::WholeBodyController& controller);
  VisualServo(const VisualServo&) = delete;
  VisualServo& operator=(const VisualServo&) = delete;

  // Forgets the target (the tracker starts anew) and opens the hand's gate.
  void reset();
  // At time t (s), before the controller's tick: the tracker, the tasks' targets and weights.
  // `solved`: the kinematics of the state this tick's QP solves at.
  void update(double t, const vision::TargetObservation& observation, const model::Data& solved);

  // The hand's desired pose (world) from the tracker's estimate at time t; nullopt before the
  // target was first seen or without the hand task.
  [[nodiscard]] std::optional<model::SE3> desiredHandPose(double t) const;
  // True when the target was seen and then lost at time t, or was never seen.
  [[nodiscard]] bool targetLost(double t) const { return tracker_.lost(t); }
  // While the target has no estimate: the gaze's target for this tick is the point p_world
  // (m, world) moving at v_world (m/s), with the gaze task's weight (a search's look); ignored
  // once the target was seen or before the gaze's start. Call after update().
  void lookAt(const Eigen::Vector3d& p_world, const Eigen::Vector3d& v_world);
  // Gates the hand task (on by default): its weight is 0 while disabled, from the next update.
  void enableHand(bool enabled) { hand_enabled_ = enabled; }
  [[nodiscard]] bool handEnabled() const { return hand_enabled_; }

  // The head camera's pose (world) in the solved state's kinematics at the last update.
  [[nodiscard]] const model::SE3& cameraPose() const { return X_world_camera_; }
  [[nodiscard]] const vision::TargetTracker& tracker() const { return tracker_; }
  [[nodiscard]] const vision::ImagePointTask& gaze() const { return gaze_; }
  [[nodiscard]] const vision::PbvsTask& hand() const { return pbvs_; }
  // The gaze's desired image point, normalised and in the camera's pixels.
  [[nodiscard]] const Eigen::Vector2d& desiredFeature() const { return s_desired_; }
  [[nodiscard]] Eigen::Vector2d desiredPixel() const { return camera_.toPixel(s_desired_); }
  [[nodiscard]] const VisualServoSettings& settings() const { return settings_; }

 private:
  void setWeights(double t);

  VisualServoSettings settings_;
  const model::RobotModule& robot_;
  wbc::WholeBodyController& controller_;
  vision::PinholeCamera camera_;
  Eigen::Vector2d s_desired_;  // normalised
  vision::TargetTracker tracker_;
  vision::ImagePointTask gaze_;
  vision::PbvsTask pbvs_;
  model::SE3 X_world_camera_;
  bool hand_enabled_ = true;
  double t_ = 0.0;  // s, the last update's time
};

}  // namespace servowalk::control
