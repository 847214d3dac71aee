// The C++ side of the Python controller test: the controller a scenario runs (argv[1], its
// overrides after it), stepped for argv[2] seconds against a plain integrator of its
// accelerations while a 33 Hz made-up camera sees the scenario's target, within reach, moving
// 0.1 m to the left over 2 s: the loop tests/python/test_servowalk.py runs from Python. Prints, as
// JSON, the last command and the integrated state.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "servowalk/app/control_loop.hpp"
#include "servowalk/app/scenario.hpp"
#include "servowalk/control/visual_walking_controller.hpp"
#include "servowalk/model/configuration.hpp"
#include "servowalk/model/forward_kinematics.hpp"
#include "servowalk/model/frames.hpp"
#include "servowalk/model/standing_pose.hpp"
#include "servowalk/vision/pinhole_camera.hpp"

namespace {

namespace sw = servowalk;

std::vector<double> valuesOf(const Eigen::VectorXd& vector) {
  return {vector.data(), vector.data() + vector.size()};
}

}  // namespace

int main(int argc, char** argv) try {
  if (argc < 3) {
    std::cerr << "usage: controller_reference SCENARIO SECONDS [key=value ...]\n";
    return 2;
  }
  const std::vector<std::string> overrides(argv + 3, argv + argc);
  sw::app::Scenario scenario = sw::app::loadScenario(argv[1], overrides);
  const sw::model::RobotModule robot = sw::model::loadRobotModule(scenario.robot_module);
  sw::app::applyModuleTaskGains(robot, scenario);
  sw::control::VisualWalkingController controller(
      robot, sw::app::ControlLoop::controllerSettings(scenario));
  const sw::model::Model& model = robot.model;
  sw::wbc::RobotState state{sw::model::halfSittingOnFloor(robot), Eigen::VectorXd::Zero(model.nv)};
  controller.reset(state, 0.0);
  sw::model::Data data(model);
  const sw::vision::PinholeCamera camera = sw::vision::PinholeCamera::fromSpec(robot.camera);
  const double dt = controller.settings().whole_body.dt;
  const int ticks = static_cast<int>(std::lround(std::stod(argv[2]) / dt));
  const sw::model::SE3 X_world_target0 = scenario.visual->target.X_world_target;
  sw::vision::TargetObservation seen;
  Eigen::VectorXd q_next(model.nq);
  sw::wbc::Command command;
  for (int k = 0; k < ticks; ++k) {
    const double t = k * dt;
    if (k % 6 == 0) {
      const double s = std::min(t / 2.0, 1.0);
      const Eigen::Vector3d p_world_target =
          X_world_target0.p + Eigen::Vector3d(0.0, 0.1 * s * s * (3.0 - 2.0 * s), 0.0);
      sw::model::forwardKinematics(model, data, state.q, state.v);
      const sw::model::SE3 X_world_camera =
          sw::model::framePlacement(model, data, robot.camera.frame);
      seen.stamp = t;
      seen.X_camera_target.p = X_world_camera.actInvPoint(p_world_target);
      seen.X_camera_target.R = X_world_camera.R.transpose() * X_world_target0.R;
      seen.depth = seen.X_camera_target.p.z();
      seen.normalised = seen.X_camera_target.p.head<2>() / seen.depth;
      seen.pixel = camera.toPixel(seen.normalised);
      seen.visible = seen.depth > 0.05 && camera.inImage(seen.pixel);
    }
    command = controller.tick(state, seen, t);
    state.v += dt * controller.wholeBody().acceleration();
    sw::model::integrate(model, state.q, dt * state.v, q_next);
    state.q = q_next;
  }
  nlohmann::json out;
  out["q_desired"] = valuesOf(command.q_desired);
  out["tau"] = valuesOf(command.tau);
  out["q"] = valuesOf(state.q);
  out["v"] = valuesOf(state.v);
  std::cout << out.dump() << "\n";
  return 0;
} catch (const std::exception& error) {
  std::cerr << error.what() << "\n";
  return 1;
}
