// servowalk.control's VisualWalkingController stepped from Python: a robot state and the latest
// target observation in, the joint command out (numpy arrays).
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "servowalk/app/control_loop.hpp"
#include "servowalk/app/scenario.hpp"
#include "servowalk/control/visual_walking_controller.hpp"
#include "servowalk/python/bindings.hpp"
#include "servowalk/vision/pinhole_camera.hpp"

namespace servowalk::python {

namespace py = pybind11;

namespace {

using Controller = control::VisualWalkingController;

// The controller a scenario runs (its whole-body gains, walk, visual servoing, coupling and
// stabiliser, the robot's own task gains filling those it leaves), or without a scenario the
// whole-body controller's defaults: standing, no walk, no visual task.
control::VisualWalkingSettings settingsFor(const model::RobotModule& robot,
                                           const std::optional<std::string>& scenario_path,
                                           const std::vector<std::string>& overrides) {
  if (scenario_path) {
    app::Scenario scenario = app::loadScenario(*scenario_path, overrides);
    app::applyModuleTaskGains(robot, scenario);
    return app::ControlLoop::controllerSettings(scenario);
  }
  if (!overrides.empty()) {
    throw py::value_error("overrides need a scenario");
  }
  control::VisualWalkingSettings settings;
  wbc::applyModuleTaskGains(robot, {}, settings.whole_body);
  settings.whole_body.hand.weight = 0.0;
  return settings;
}

// The state from the arrays pybind has already copied out of numpy, moved in.
wbc::RobotState stateOf(const model::Model& model, Eigen::VectorXd q, Eigen::VectorXd v) {
  checkState(model, q, v);
  return {std::move(q), std::move(v)};
}

void bindObservation(py::module_& m) {
  py::class_<vision::TargetObservation>(
      m, "TargetObservation",
      "The target as the camera saw it at `stamp` (s): its centre in pixels and normalised "
      "coordinates, its depth (m) and X_camera_target (4 x 4, the tag's pose in the optical "
      "frame). When `visible` is false the rest is ignored.")
      .def(py::init([](bool visible, double stamp, const Eigen::Vector2d& pixel,
                       const Eigen::Vector2d& normalised, double depth,
                       const Eigen::Matrix4d& X_camera_target) {
             return vision::TargetObservation{visible,    stamp, pixel,
                                              normalised, depth, fromHomogeneous(X_camera_target)};
           }),
           py::kw_only(), py::arg("visible") = false, py::arg("stamp") = 0.0,
           py::arg("pixel") = Eigen::Vector2d::Zero(),
           py::arg("normalised") = Eigen::Vector2d::Zero(), py::arg("depth") = 0.0,
           py::arg("X_camera_target") = Eigen::Matrix4d::Identity())
      .def_readwrite("visible", &vision::TargetObservation::visible)
      .def_readwrite("stamp", &vision::TargetObservation::stamp)
      .def_readwrite("pixel", &vision::TargetObservation::pixel)
      .def_readwrite("normalised", &vision::TargetObservation::normalised)
      .def_readwrite("depth", &vision::TargetObservation::depth)
      .def_property(
          "X_camera_target",
          [](const vision::TargetObservation& o) { return homogeneous(o.X_camera_target); },
          [](vision::TargetObservation& o, const Eigen::Matrix4d& X) {
            o.X_camera_target = fromHomogeneous(X);
          });

  py::class_<vision::PinholeCamera>(m, "PinholeCamera",
                                    "A pinhole camera without distortion (optical frame: z "
                                    "forward, x right, y down; pixel (0, 0) the top-left "
                                    "pixel's centre).")
      .def(py::init([](const model::RobotModule& robot) {
             return vision::PinholeCamera::fromSpec(robot.camera);
           }),
           py::arg("robot"), "The robot module's head camera.")
      .def_readonly("width", &vision::PinholeCamera::width)
      .def_readonly("height", &vision::PinholeCamera::height)
      .def_readonly("fx", &vision::PinholeCamera::fx)
      .def_readonly("fy", &vision::PinholeCamera::fy)
      .def_readonly("cx", &vision::PinholeCamera::cx)
      .def_readonly("cy", &vision::PinholeCamera::cy)
      .def("to_pixel", &vision::PinholeCamera::toPixel, py::arg("normalised"))
      .def("in_image", &vision::PinholeCamera::inImage, py::arg("pixel"));
}

void bindCommand(py::module_& m) {
  py::class_<wbc::Command>(m, "Command",
                           "What the controller sends the actuated joints, in joint order: "
                           "q_desired (rad), v_desired (rad/s), tau (N m), the drives' "
                           "stiffness (N m/rad) and damping (N m s/rad), and whether the QP "
                           "failed and this is the safe command.")
      .def_readonly("q_desired", &wbc::Command::q_desired)
      .def_readonly("v_desired", &wbc::Command::v_desired)
      .def_readonly("tau", &wbc::Command::tau)
      .def_readonly("stiffness", &wbc::Command::stiffness)
      .def_readonly("damping", &wbc::Command::damping)
      .def_readonly("fallback", &wbc::Command::fallback);
}

void bindController(py::module_& m) {
  py::class_<Controller, std::unique_ptr<Controller>>(
      m, "Controller",
      "The paper's whole controller (servowalk::control::VisualWalkingController): the "
      "whole-body QP, and as the settings have them the walk, the visual servoing, the coupling "
      "and the stabiliser. Tick it every `dt` seconds with the measured state.")
      .def(py::init([](const model::RobotModule& robot, const std::optional<std::string>& scenario,
                       const std::vector<std::string>& overrides) {
             return std::make_unique<Controller>(robot, settingsFor(robot, scenario, overrides));
           }),
           py::arg("robot"), py::arg("scenario") = py::none(),
           py::arg("overrides") = std::vector<std::string>{}, py::keep_alive<1, 2>(),
           "The controller `scenario` (a scenario YAML, with 'dotted.key=value' overrides) "
           "runs, for `robot`; without a scenario, the whole-body defaults (standing).")
      .def(
          "reset",
          [](Controller& c, Eigen::VectorXd q, Eigen::VectorXd v, double t) {
            c.reset(stateOf(c.wholeBody().model(), std::move(q), std::move(v)), t);
          },
          py::arg("q"), py::arg("v"), py::arg("t") = 0.0,
          "Starts at the measured state (q, v) at time t (s).")
      .def(
          "tick",
          [](Controller& c, Eigen::VectorXd q, Eigen::VectorXd v, double t,
             const std::optional<vision::TargetObservation>& observation) {
            const wbc::RobotState state =
                stateOf(c.wholeBody().model(), std::move(q), std::move(v));
            return observation ? c.tick(state, *observation, t) : c.tick(state, t);
          },
          py::arg("q"), py::arg("v"), py::arg("t"), py::arg("observation") = py::none(),
          "One control tick at time t (s) from the measured state and the latest observation; "
          "returns the Command (a copy).")
      .def_property_readonly(
          "acceleration", [](const Controller& c) { return c.wholeBody().acceleration(); },
          "The last tick's joint-space acceleration q̈ (nv).")
      .def_property_readonly(
          "dt", [](const Controller& c) { return c.settings().whole_body.dt; },
          "Control period (s).")
      .def_property_readonly("mode",
                             [](const Controller& c) {
                               return c.settings().whole_body.mode == wbc::ControlMode::kTorque
                                          ? "torque"
                                          : "position";
                             })
      .def_property_readonly("qp_failures",
                             [](const Controller& c) { return c.wholeBody().qpFailures(); })
      .def_property_readonly(
          "com_reference",
          [](Controller& c) { return Eigen::Vector3d(c.wholeBody().com().referencePosition()); },
          "The CoM task's reference position (world, m).")
      .def_property_readonly(
          "gaze_error",
          [](const Controller& c) -> std::optional<Eigen::VectorXd> {
            const control::VisualServo* servo = c.visualServo();
            if (servo == nullptr || !c.settings().visual->gaze) {
              return std::nullopt;
            }
            return Eigen::VectorXd(servo->gaze().error());
          },
          "The gaze task's image error (normalised coordinates), None without a gaze.")
      .def(
          "set_walk_velocity",
          [](Controller& c, const Eigen::Vector3d& velocity) {
            control::WalkingBridge* walk = c.walking();
            if (walk == nullptr) {
              throw py::value_error("set_walk_velocity: the controller has no walk");
            }
            walk->setVelocity(velocity);
          },
          py::arg("velocity"),
          "The walk's velocity reference (vx m/s, vy m/s, yaw rate rad/s, in the walking frame); "
          "with a coupling, the coupling sets it every tick.");
}

}  // namespace

void bindControl(py::module_& m) {
  bindObservation(m);
  bindCommand(m);
  bindController(m);
}

}  // namespace servowalk::python
