#pragma once

#include <string>
#include <vector>

#include "servowalk/app/campaign_runner.hpp"
#include "servowalk/app/summary.hpp"

namespace servowalk::app {

// What a run in a directory did: its summary, and whether it wrote out_dir/log.csv.
struct DirectoryRun {
  RunSummary summary;
  bool wrote_log = false;
};

// `servowalk run`'s work: loads the scenario with `overrides` ("dotted.key=value"), creates
// `out_dir`, runs, and writes out_dir/summary.json, log.csv and scene.xml (as the scenario's
// outputs say) and its pictures; prints the progress bar when `show_progress` and the scenario's
// outputs.progress. Bad input — anything that fails before the run starts — throws
// config::LoadError before anything runs.
DirectoryRun runScenarioInDirectory(const std::string& scenario_path,
                                    const std::vector<std::string>& overrides,
                                    const std::string& out_dir, bool show_progress);

// The `servowalk` command line (run, campaign; docs/scenario.md) on argv (argv[0] the program's
// name); returns the process's exit code: 0 success, 1 a criterion failed, 2 bad input.
// Campaigns start their runs as `self`.
int runCommandLine(int argc, const char* const* argv, const SelfInvocation& self);

}  // namespace servowalk::app
