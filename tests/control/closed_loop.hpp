#pragma once

// A closed loop for the control layer without a simulator: the controller's own integrated
// state is fed back as the measured one (perfect tracking), and a synthetic camera makes the
// target observations from that state's kinematics and the robot module's camera.

#include <functional>

#include "servowalk/control/visual_walking_controller.hpp"
#include "servowalk/model/data.hpp"
#include "servowalk/model/robot_module.hpp"
#include "servowalk/vision/pinhole_camera.hpp"
#include "servowalk/vision/target_observation.hpp"
#include "servowalk/wbc/sensor_readings.hpp"
#include "shipped_robots.hpp"

namespace servowalk::control::testing {

using servowalk::testing::hrp4like;

// A target pose (world) whose tagged face (z) looks horizontally back at the origin, y up.
model::SE3 targetFacingTheOrigin(const Eigen::Vector3d& p_world_target);

// What ideal sensors on `robot` would read in `state` at time t: the joints, the IMU's
// orientation and angular velocity (no accelerometer), no force.
wbc::SensorReadings idealReadings(const model::RobotModule& robot, const wbc::RobotState& state,
                                  double t);

// scenarios/mission.yaml's controller: walking, gaze, hand and coupling.
VisualWalkingSettings missionSettings();

// Observes a target point through the module's camera, at `rate_hz` and without latency: each
// capture projects the target into the optical frame of the state's kinematics; between
// captures the last observation is delivered again, as a perception backend does.
class SyntheticCamera {
 public:
  SyntheticCamera(const model::RobotModule& robot, double rate_hz);
  // The observation delivered at time t (s) for a robot in `state`; `hidden` makes the capture
  // see nothing.
  const vision::TargetObservation& observe(double t, const wbc::RobotState& state,
                                           const model::SE3& X_world_target, bool hidden = false);

 private:
  const model::RobotModule& robot_;
  vision::PinholeCamera camera_;
  double period_;
  double next_capture_ = 0.0;
  model::Data data_;
  vision::TargetObservation latest_;
};

// The controller in closed loop on its integrated state.
class ClosedLoop {
 public:
  // Called after every tick with the tick's time (s).
  using Check = std::function<void(double t)>;

  ClosedLoop(const model::RobotModule& robot, const VisualWalkingSettings& settings);

  // Ticks until `until` (s); with a target, observed by a 30 Hz synthetic camera that sees
  // nothing while `hidden(t)` holds.
  void runUntil(double until, const Check& check = {});
  void runUntil(double until, const model::SE3& X_world_target,
                const std::function<bool(double)>& hidden, const Check& check = {});

  [[nodiscard]] VisualWalkingController& controller() { return controller_; }
  [[nodiscard]] const wbc::RobotState& state() const { return state_; }
  [[nodiscard]] const wbc::Command& command() const { return *command_; }
  [[nodiscard]] double time() const { return t_; }
  [[nodiscard]] double dt() const { return dt_; }
  // True while every command so far was finite and no QP or MPC failed.
  [[nodiscard]] bool healthy() const { return healthy_; }

 private:
  void tick(const vision::TargetObservation& observation);

  VisualWalkingController controller_;
  SyntheticCamera camera_;
  wbc::RobotState state_;
  vision::TargetObservation nothing_;
  const wbc::Command* command_ = nullptr;
  double dt_;
  double t_ = 0.0;
  int ticks_ = 0;
  bool healthy_ = true;
};

}  // namespace servowalk::control::testing
