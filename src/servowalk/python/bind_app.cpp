// servowalk.app from Python: a scenario run in this process and the command line (`python3 -m
// servowalk`), whose campaigns start their runs as `python3 -m servowalk run`.
#include <pybind11/stl.h>

#include <string>
#include <utility>
#include <vector>

#include "servowalk/app/command_line.hpp"
#include "servowalk/python/bindings.hpp"

namespace servowalk::python {

namespace py = pybind11;

void bindApp(py::module_& m) {
  m.def(
      "_run_scenario",
      [](const std::string& scenario, const std::vector<std::string>& overrides,
         const std::string& out_dir, bool progress) {
        const py::gil_scoped_release release;
        const app::DirectoryRun run =
            app::runScenarioInDirectory(scenario, overrides, out_dir, progress);
        return std::pair{run.summary.success, run.wrote_log};
      },
      py::arg("scenario"), py::arg("overrides"), py::arg("out_dir"), py::arg("progress"),
      "`servowalk run`'s work in this process: (whether the criteria hold, whether it wrote "
      "out_dir/log.csv). Raises LoadError on bad input.");
  m.def(
      "_command_line",
      [](const std::vector<std::string>& argv, const std::vector<std::string>& self) {
        if (argv.empty() || self.empty()) {
          throw py::value_error("_command_line: argv and self need argv[0]");
        }
        std::vector<const char*> pointers;
        pointers.reserve(argv.size());
        for (const std::string& argument : argv) {
          pointers.push_back(argument.c_str());
        }
        const app::SelfInvocation invocation{self.front(), self};
        const py::gil_scoped_release release;
        return app::runCommandLine(static_cast<int>(pointers.size()), pointers.data(), invocation);
      },
      py::arg("argv"), py::arg("self"),
      "The servowalk command line on argv; `self` is how it starts itself for a campaign's "
      "runs (executable first, then the arguments before `run`). Returns the exit code.");
}

}  // namespace servowalk::python
