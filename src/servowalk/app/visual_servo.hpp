#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "servowalk/app/visual_result.hpp"
#include "servowalk/app/visual_scenario.hpp"
#include "servowalk/model/robot_module.hpp"
#include "servowalk/perception/ground_truth_perception.hpp"
#include "servowalk/perception/image_perception.hpp"
#include "servowalk/perception/tagged_target.hpp"
#include "servowalk/sim/simulation.hpp"
#include "servowalk/vision/image_point_task.hpp"
#include "servowalk/vision/pbvs_task.hpp"
#include "servowalk/vision/target_tracker.hpp"
#include "servowalk/wbc/controller.hpp"

namespace servowalk::app {

// The visual servoing of a run: the tagged target in the scene, a perception backend, the
// TargetTracker, and the IBVS gaze (camera frame) and PBVS hand tasks, added to the
// controller's QP. Each control tick, before the controller's: perception captures on its
// schedule; the observation, placed in the world with the camera pose of its capture time
// (the controller's own kinematics of the state its QP solves at, the integrated one in
// position mode: the world the tasks servo in, so that a drift of the controller's floating
// base from the real one does not bias them),
// updates the tracker, whose estimate becomes both tasks'
// target. A task has weight 0 before its start and until the target was first seen; when the
// target is lost the tracker holds its last estimate, so the robot holds still (docs/scenario.md).
class VisualServo {
 public:
  // Number of log columns and their names.
  [[nodiscard]] static std::vector<std::string> logColumns();

  // `out_dir` receives the image backend's frames and perception.csv (empty: nothing saved).
  VisualServo(const Visual& visual, const model::RobotModule& module, sim::Simulation& simulation,
              wbc::WholeBodyController& controller, const std::string& out_dir);
  VisualServo(const VisualServo&) = delete;
  VisualServo& operator=(const VisualServo&) = delete;
  ~VisualServo();

  // Before the controller's tick at time t (s): perception, tracker, the tasks' targets and
  // weights. `solved`: the kinematics of the state the controller's QP solves at, at t (its
  // integrated state in position mode, the measured one in torque mode).
  void update(double t, sim::Simulation& simulation, const model::Data& solved);
  // After the controller's tick, on the same state: the errors against ground truth.
  void measure(double t, const sim::Simulation& simulation, const model::Data& measured);
  // Puts the target where the scenario has it at time t (s); call before the physics steps
  // that lead to t.
  void moveTarget(double t, sim::Simulation& simulation) const;

  // The hand's desired pose (world) from the tracker's estimate at time t; nullopt before the
  // target was first seen.
  [[nodiscard]] std::optional<model::SE3> desiredHandPose(double t) const;
  // True when the target was seen and then lost at time t, or was never seen.
  [[nodiscard]] bool targetLost(double t) const { return tracker_.lost(t); }
  // Gates the hand task (on by default): its weight is 0 while disabled.
  void enableHand(bool enabled) { hand_enabled_ = enabled; }
  [[nodiscard]] bool handEnabled() const { return hand_enabled_; }
  [[nodiscard]] int handFrame() const { return hand_frame_; }
  // The head camera's pose (world) in the controller's kinematics at the last update.
  [[nodiscard]] const model::SE3& cameraPose() const { return X_world_camera_; }

  // The log columns of the last tick (logColumns() order).
  [[nodiscard]] const Eigen::VectorXd& logRow() const { return row_; }
  [[nodiscard]] VisualResult result() const;
  // The failed criteria, one line each.
  void failures(const VisualResult& result, std::vector<std::string>& out) const;

  // The scene's target for a scenario's `target`.
  [[nodiscard]] static perception::TaggedTargetSpec targetSpec(const Target& target);

 private:
  struct Truth {
    std::optional<Eigen::Vector2d> gaze_pixel;  // the target centre in the true image
    double hand_position_error = 0.0;
    double hand_orientation_error = 0.0;
  };
  [[nodiscard]] Truth truth(double t, const sim::Simulation& simulation,
                            const model::Data& measured) const;
  void setWeights(double t);
  [[nodiscard]] bool withinCriteria(const Truth& truth) const;
  void fillRow(double t, const Truth& truth);

  const Visual& visual_;
  const model::RobotModule& module_;
  wbc::WholeBodyController& controller_;
  vision::PinholeCamera camera_;
  int camera_id_;  // MuJoCo's head camera
  perception::TargetBody body_;
  Eigen::Vector2d s_desired_;   // normalised
  Eigen::Vector2d px_desired_;  // the same, px
  std::unique_ptr<perception::GroundTruthPerception> ground_truth_;
  std::unique_ptr<perception::ImagePerception> image_;
  vision::TargetTracker tracker_;
  vision::ImagePointTask gaze_;
  vision::PbvsTask pbvs_;
  int hand_frame_;
  model::SE3 X_world_camera_;
  const vision::TargetObservation* observation_ = nullptr;
  Eigen::VectorXd row_;
  // Running figures.
  double period_ = 0.0;
  int ticks_ = 0;
  int visible_ticks_ = 0;
  bool was_lost_ = false;
  int lost_ticks_ = 0;
  int lost_events_ = 0;
  std::optional<double> last_violation_;
  std::optional<double> first_within_;
  std::optional<bool> visible_at_start_;
  bool hand_enabled_ = true;
  bool violated_at_end_ = true;
  std::optional<Truth> last_truth_;
  std::optional<double> max_position_error_;
  std::optional<double> max_orientation_error_;
  std::optional<double> max_gaze_error_;
};

}  // namespace servowalk::app
