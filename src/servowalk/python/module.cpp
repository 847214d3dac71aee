// The extension module behind the `servowalk` Python package (docs/python.md): the model's
// algorithms, the controller and the scenario runner, with numpy arrays for Eigen's.
#include <pybind11/pybind11.h>

#include "servowalk/config/load_error.hpp"
#include "servowalk/python/bindings.hpp"

PYBIND11_MODULE(_servowalk, module) {
  module.doc() = "servowalk's C++ layers: see the servowalk package";
  // A file or key a loader refused: its one-line message names them.
  pybind11::register_exception<servowalk::config::LoadError>(module, "LoadError", PyExc_ValueError);
  servowalk::python::bindModel(module);
  servowalk::python::bindControl(module);
  servowalk::python::bindApp(module);
}
