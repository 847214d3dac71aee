// servowalk.model's Model, Data, RobotModule and algorithms, Pinocchio-style: plain functions
// over an immutable Model and its Data. Vectors and matrices are numpy arrays (copies).
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "servowalk/model/center_of_mass.hpp"
#include "servowalk/model/configuration.hpp"
#include "servowalk/model/crba.hpp"
#include "servowalk/model/data.hpp"
#include "servowalk/model/forward_kinematics.hpp"
#include "servowalk/model/frames.hpp"
#include "servowalk/model/rnea.hpp"
#include "servowalk/model/robot_module.hpp"
#include "servowalk/model/standing_pose.hpp"
#include "servowalk/python/bindings.hpp"

namespace servowalk::python {

namespace py = pybind11;

namespace {

model::Reference reference(const std::string& name) {
  if (name == "local") {
    return model::Reference::kLocal;
  }
  if (name == "local_world_aligned") {
    return model::Reference::kLocalWorldAligned;
  }
  throw py::value_error("reference: 'local' or 'local_world_aligned' (got '" + name + "')");
}

// A frame given by index or by name.
int frameIndex(const model::Model& model, const py::object& frame) {
  if (py::isinstance<py::str>(frame)) {
    const std::string name = frame.cast<std::string>();
    if (const std::optional<int> index = model.findFrame(name)) {
      return *index;
    }
    throw py::key_error("no frame '" + name + "' in " + model.name);
  }
  const int index = frame.cast<int>();
  if (index < 0 || index >= static_cast<int>(model.frames.size())) {
    throw py::index_error("frame " + std::to_string(index) + " of " +
                          std::to_string(model.frames.size()));
  }
  return index;
}

void checkSize(const char* what, Eigen::Index size, int expected) {
  if (size != expected) {
    throw py::value_error(std::string(what) + ": size " + std::to_string(size) + ", expected " +
                          std::to_string(expected));
  }
}

void forwardKinematics(const model::Model& model, model::Data& data, const Eigen::VectorXd& q,
                       const std::optional<Eigen::VectorXd>& v) {
  const Eigen::VectorXd velocity = v.value_or(Eigen::VectorXd::Zero(model.nv));
  checkState(model, q, velocity);
  model::forwardKinematics(model, data, q, velocity);
}

void bindModelTypes(py::module_& m) {
  py::class_<model::Model>(m, "Model",
                           "An immutable kinematic tree with a free-flyer root (servowalk::model). "
                           "q = [p_world_base (m); quat_world_base (x, y, z, w); joints], "
                           "v = [v_base; w_base (base frame); joint rates].")
      .def_readonly("name", &model::Model::name)
      .def_readonly("nq", &model::Model::nq)
      .def_readonly("nv", &model::Model::nv)
      .def_readonly("nbodies", &model::Model::nbodies)
      .def_property_readonly("njoints", &model::Model::njoints)
      .def_property_readonly(
          "joint_names",
          [](const model::Model& model) {
            std::vector<std::string> names;
            names.reserve(static_cast<std::size_t>(model.njoints()));
            for (int j = 0; j < model.njoints(); ++j) {
              names.push_back(model.jointName(j));
            }
            return names;
          },
          "Actuated joints' URDF names, in q[7:] order.")
      .def_property_readonly("frame_names",
                             [](const model::Model& model) {
                               std::vector<std::string> names;
                               for (const model::Frame& frame : model.frames) {
                                 names.push_back(frame.name);
                               }
                               return names;
                             })
      .def_readonly("body_names", &model::Model::body_names)
      .def_readonly("q_lower", &model::Model::q_lower, "rad or m, per actuated joint")
      .def_readonly("q_upper", &model::Model::q_upper, "rad or m, per actuated joint")
      .def_readonly("v_max", &model::Model::v_max, "rad/s or m/s, per actuated joint")
      .def_readonly("tau_max", &model::Model::tau_max, "N m or N, per actuated joint")
      .def_readonly("gravity", &model::Model::gravity, "m/s^2, world frame")
      .def_property_readonly("total_mass", &model::Model::totalMass, "kg")
      .def(
          "frame",
          [](const model::Model& model, const std::string& name) {
            return frameIndex(model, py::str(name));
          },
          py::arg("name"), "A frame's index by name (KeyError when there is none).");

  py::class_<model::Data>(m, "Data", "The preallocated workspace of a Model's algorithms.")
      .def(py::init<const model::Model&>(), py::arg("model"))
      .def_readonly("M", &model::Data::M, "nv x nv joint-space inertia (crba)")
      .def_readonly("nle", &model::Data::nle, "C(q, v) v + g (nonlinear_effects)")
      .def_readonly("tau", &model::Data::tau, "M a + C v + g (rnea)")
      .def_readonly("p_world_com", &model::Data::p_world_com, "m (center_of_mass)")
      .def_readonly("v_world_com", &model::Data::v_world_com, "m/s (center_of_mass)")
      .def_readonly("J_com", &model::Data::J_com, "3 x nv, world frame (center_of_mass)");

  py::class_<model::RobotModule>(m, "RobotModule",
                                 "A robot: its URDF's Model and the YAML module's frames, "
                                 "drives and half-sitting (robots/README.md).")
      .def(py::init(&model::loadRobotModule), py::arg("path"),
           "Loads the module YAML and its URDF; raises LoadError naming the file and key.")
      .def_readonly("name", &model::RobotModule::name)
      .def_readonly("file", &model::RobotModule::file)
      .def_readonly("model", &model::RobotModule::model)
      .def_readonly("friction", &model::RobotModule::friction)
      .def_readonly("half_sitting", &model::RobotModule::half_sitting, "q (nq), base at the origin")
      .def_property_readonly("left_sole",
                             [](const model::RobotModule& r) { return r.left_foot.frame; })
      .def_property_readonly("right_sole",
                             [](const model::RobotModule& r) { return r.right_foot.frame; })
      .def_readonly("left_hand", &model::RobotModule::left_hand)
      .def_readonly("right_hand", &model::RobotModule::right_hand)
      .def_readonly("torso", &model::RobotModule::torso)
      .def_property_readonly(
          "camera", [](const model::RobotModule& r) { return r.camera.frame; },
          "The head camera's optical frame (z forward, x right, y down).");
}

}  // namespace

Eigen::Matrix4d homogeneous(const model::SE3& X) {
  Eigen::Matrix4d out = Eigen::Matrix4d::Identity();
  out.topLeftCorner<3, 3>() = X.R;
  out.topRightCorner<3, 1>() = X.p;
  return out;
}

void checkState(const model::Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  checkSize("q", q.size(), model.nq);
  checkSize("v", v.size(), model.nv);
}

model::SE3 fromHomogeneous(const Eigen::Matrix4d& X) {
  return {X.topLeftCorner<3, 3>(), X.topRightCorner<3, 1>()};
}

void bindModel(py::module_& m) {
  bindModelTypes(m);
  m.def("forward_kinematics", &forwardKinematics, py::arg("model"), py::arg("data"), py::arg("q"),
        py::arg("v") = py::none(),
        "Placements and velocities of every body for q (nq) and v (nv, default 0).");
  m.def(
      "frame_placement",
      [](const model::Model& model, const model::Data& data, const py::object& frame) {
        return homogeneous(model::framePlacement(model, data, frameIndex(model, frame)));
      },
      py::arg("model"), py::arg("data"), py::arg("frame"),
      "X_world_frame as a 4 x 4 matrix; the frame by index or name; after forward_kinematics.");
  m.def(
      "frame_velocity",
      [](const model::Model& model, const model::Data& data, const py::object& frame,
         const std::string& in) {
        return model::frameVelocity(model, data, frameIndex(model, frame), reference(in));
      },
      py::arg("model"), py::arg("data"), py::arg("frame"),
      py::arg("reference") = "local_world_aligned",
      "The frame's [linear; angular] velocity (m/s, rad/s) in 'local' or 'local_world_aligned'.");
  m.def(
      "frame_jacobian",
      [](const model::Model& model, const model::Data& data, const py::object& frame,
         const std::string& in) {
        Eigen::MatrixXd J(6, model.nv);
        model::frameJacobian(model, data, frameIndex(model, frame), reference(in), J);
        return J;
      },
      py::arg("model"), py::arg("data"), py::arg("frame"),
      py::arg("reference") = "local_world_aligned", "The 6 x nv Jacobian: frame_velocity = J v.");
  m.def(
      "crba",
      [](const model::Model& model, model::Data& data) {
        model::crba(model, data);
        return Eigen::MatrixXd(data.M);
      },
      py::arg("model"), py::arg("data"),
      "The joint-space inertia matrix M (nv x nv, armature included); after forward_kinematics.");
  m.def(
      "nonlinear_effects",
      [](const model::Model& model, model::Data& data) {
        model::nonLinearEffects(model, data);
        return Eigen::VectorXd(data.nle);
      },
      py::arg("model"), py::arg("data"), "C(q, v) v + g (nv); after forward_kinematics.");
  m.def(
      "rnea",
      [](const model::Model& model, model::Data& data, const Eigen::VectorXd& q,
         const Eigen::VectorXd& v, const Eigen::VectorXd& a) {
        checkState(model, q, v);
        checkSize("a", a.size(), model.nv);
        model::rnea(model, data, q, v, a);
        return Eigen::VectorXd(data.tau);
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"), py::arg("a"),
      "Inverse dynamics M a + C v + g (nv).");
  m.def(
      "center_of_mass",
      [](const model::Model& model, model::Data& data) {
        model::centerOfMass(model, data);
        return Eigen::Vector3d(data.p_world_com);
      },
      py::arg("model"), py::arg("data"),
      "The CoM (world, m); sets data.J_com and data.v_world_com; after forward_kinematics.");
  m.def(
      "integrate",
      [](const model::Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
        checkState(model, q, v);
        Eigen::VectorXd out(model.nq);
        model::integrate(model, q, v, out);
        return out;
      },
      py::arg("model"), py::arg("q"), py::arg("v"), "q ⊕ v (the base by SE(3)'s exponential).");
  m.def(
      "difference",
      [](const model::Model& model, const Eigen::VectorXd& q0, const Eigen::VectorXd& q1) {
        checkSize("q0", q0.size(), model.nq);
        checkSize("q1", q1.size(), model.nq);
        Eigen::VectorXd out(model.nv);
        model::difference(model, q0, q1, out);
        return out;
      },
      py::arg("model"), py::arg("q0"), py::arg("q1"), "q1 ⊖ q0: v with integrate(q0, v) = q1.");
  m.def("half_sitting_on_floor", &model::halfSittingOnFloor, py::arg("robot"),
        "The module's half-sitting q with the left sole flat on the floor (z = 0).");
}

}  // namespace servowalk::python
