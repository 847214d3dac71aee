#pragma once

#include <pybind11/pybind11.h>

#include <Eigen/Core>

#include "servowalk/model/model.hpp"
#include "servowalk/model/se3.hpp"

namespace servowalk::python {

// A pose as Python sees it: the 4 x 4 homogeneous matrix [R p; 0 1], and back.
Eigen::Matrix4d homogeneous(const model::SE3& X);
model::SE3 fromHomogeneous(const Eigen::Matrix4d& X);
// Raises ValueError unless q has the model's nq entries and v its nv.
void checkState(const model::Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& v);

// The extension module `servowalk._servowalk`, a part per layer (docs/python.md).
void bindModel(pybind11::module_& module);
void bindControl(pybind11::module_& module);
void bindApp(pybind11::module_& module);

}  // namespace servowalk::python
