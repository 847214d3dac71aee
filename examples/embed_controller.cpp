// Embedding servowalk's controller in a loop of one's own, without its simulator: the robot
// is a module (URDF + YAML), the "robot" a plain integrator of the controller's joint-space
// accelerations, the camera a made-up observation of a target 1.5 m ahead that moves 0.4 m
// sideways over 2 s, then stands. The controller stands and gazes at it for 6 s; the program
// exits 0 when every command was finite, the feet and the CoM held still and the gaze brought
// the target back to the image centre (within 1 px).
//   embed_controller [ROBOT_MODULE.yaml]
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>

#include "servowalk/control/visual_walking_controller.hpp"
#include "servowalk/model/configuration.hpp"
#include "servowalk/model/forward_kinematics.hpp"
#include "servowalk/model/frames.hpp"
#include "servowalk/model/standing_pose.hpp"

namespace sw = servowalk;

namespace {

// What a camera driver and a tag detector would report: the target centre seen from the
// camera pose of the robot's current state, if it is in front of the camera.
sw::vision::TargetObservation observe(const sw::model::RobotModule& robot,
                                      const sw::vision::PinholeCamera& camera,
                                      sw::model::Data& data, const sw::wbc::RobotState& state,
                                      const Eigen::Vector3d& p_world_target, double t) {
  sw::model::forwardKinematics(robot.model, data, state.q, state.v);
  const sw::model::SE3 X_world_camera =
      sw::model::framePlacement(robot.model, data, robot.camera.frame);
  sw::vision::TargetObservation seen;
  seen.stamp = t;
  seen.X_camera_target.p = X_world_camera.actInvPoint(p_world_target);
  seen.X_camera_target.R = X_world_camera.R.transpose();
  seen.depth = seen.X_camera_target.p.z();
  seen.normalised = seen.X_camera_target.p.head<2>() / seen.depth;
  seen.pixel = camera.toPixel(seen.normalised);
  seen.visible = seen.depth > 0.05 && camera.inImage(seen.pixel);
  return seen;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path =
      argc > 1 ? argv[1] : std::string(SERVOWALK_ROBOTS_DIR) + "/hrp4like/module.yaml";
  sw::model::RobotModule robot;
  try {
    robot = sw::model::loadRobotModule(path);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "%s\n", error.what());
    return 2;
  }

  // The controller: the whole-body QP's defaults and the IBVS gaze; no walk, no hand task.
  // The robot module's own task gains (its `controller` key) fill those not set here.
  sw::control::VisualWalkingSettings settings;
  settings.whole_body.hand.weight = 0.0;
  sw::wbc::applyModuleTaskGains(robot, {"hand.weight"}, settings.whole_body);
  settings.visual.emplace().gaze.emplace().gains = {10.0, 500.0};
  sw::control::VisualWalkingController controller(robot, settings);

  const sw::model::Model& model = robot.model;
  sw::wbc::RobotState state{sw::model::halfSittingOnFloor(robot), Eigen::VectorXd::Zero(model.nv)};
  controller.reset(state, 0.0);
  sw::model::Data data(model);
  sw::model::forwardKinematics(model, data, state.q, state.v);
  const Eigen::Vector3d p_left0 = sw::model::framePlacement(model, data, robot.left_foot.frame).p;
  const Eigen::Vector3d com0 = controller.wholeBody().com().referencePosition();

  const double dt = settings.whole_body.dt;
  const sw::vision::PinholeCamera camera = sw::vision::PinholeCamera::fromSpec(robot.camera);
  Eigen::VectorXd q_next(model.nq);
  Eigen::VectorXd step(model.nv);
  sw::vision::TargetObservation observation;
  bool finite = true;
  double gaze_error_px = 0.0;
  for (int k = 0; k * dt < 6.0; ++k) {
    const double t = k * dt;
    if (k % 6 == 0) {  // a 33 Hz camera
      const double s = std::min(t / 2.0, 1.0);
      const Eigen::Vector3d target(1.5, 0.3 - 0.4 * s * s * (3.0 - 2.0 * s), 0.9);
      observation = observe(robot, camera, data, state, target, t);
    }
    const sw::wbc::Command& command = controller.tick(state, observation, t);
    finite =
        finite && command.q_desired.allFinite() && command.tau.allFinite() && !command.fallback;
    // The "robot": semi-implicit Euler of the controller's accelerations.
    state.v += dt * controller.wholeBody().acceleration();
    step = dt * state.v;
    sw::model::integrate(model, state.q, step, q_next);
    state.q = q_next;
    const sw::vision::ImagePointTask& gaze = controller.visualServo()->gaze();
    gaze_error_px = gaze.error().norm() * camera.fx;
  }

  sw::model::forwardKinematics(model, data, state.q, state.v);
  const double foot_moved =
      (sw::model::framePlacement(model, data, robot.left_foot.frame).p - p_left0).norm();
  const double com_moved = (controller.wholeBody().data().p_world_com - com0).norm();
  std::printf(
      "embed_controller: %s, %d QP failures, left foot moved %.2e m, CoM %.2e m, "
      "gaze error %.2f px\n",
      robot.name.c_str(), controller.wholeBody().qpFailures(), foot_moved, com_moved,
      gaze_error_px);
  const bool held = foot_moved < 1e-3 && com_moved < 0.01 && gaze_error_px < 1.0;
  return finite && held ? 0 : 1;
}
