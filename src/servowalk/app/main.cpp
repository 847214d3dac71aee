// servowalk: the command line. `servowalk run SCENARIO.yaml [--out DIR] [--set key=value ...]`
// runs a scenario and writes DIR/summary.json and DIR/log.csv. Exit codes: 0 the scenario's
// success criteria hold, 1 the run completed but failed them, 2 bad input (one line on stderr
// naming the file and the key).
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include "servowalk/app/run_log.hpp"
#include "servowalk/app/scenario.hpp"
#include "servowalk/app/scenario_runner.hpp"
#include "servowalk/app/summary.hpp"
#include "servowalk/config/load_error.hpp"

namespace {

using servowalk::app::RunSummary;
using servowalk::app::Scenario;
using servowalk::app::ScenarioRunner;

constexpr int kExitFailed = 1;
constexpr int kExitBadInput = 2;

struct RunArguments {
  std::string scenario;
  std::string out_dir;
  std::vector<std::string> overrides;
};

std::string defaultOutDir(const std::string& scenario) {
  return (std::filesystem::path("out") / std::filesystem::path(scenario).stem()).string();
}

void createOutDir(const std::string& out_dir) {
  std::error_code error;
  std::filesystem::create_directories(out_dir, error);
  if (error) {
    throw servowalk::config::LoadError(out_dir, "",
                                       "cannot create the output directory: " + error.message());
  }
}

// Prints the simulated time about once a simulated second (in place on a terminal).
ScenarioRunner::Progress progressPrinter(const Scenario& scenario) {
  if (!scenario.outputs.progress) {
    return {};
  }
  const bool terminal = isatty(fileno(stdout)) != 0;
  const double every = terminal ? 0.1 : 1.0;
  return [=, next = 0.0](double time) mutable {
    if (time + 1e-9 < next) {
      return;
    }
    next += every;
    std::printf(terminal ? "\rservowalk: t = %6.2f / %.2f s" : "servowalk: t = %6.2f / %.2f s\n",
                time, scenario.duration);
    std::fflush(stdout);
  };
}

void printOutcome(const RunSummary& summary, const std::string& out_dir) {
  std::printf(
      "\rservowalk: %s after %.2f s simulated in %.2f s (%.1fx real time): CoM drift "
      "%.2f mm, min ZMP margin %.1f mm, max |tau|/tau_max %.2f -> %s/summary.json\n",
      summary.success ? "success" : "FAILED", summary.sim_time_s, summary.wall_time_s,
      summary.realtime_factor, summary.com_drift_m * 1e3,
      summary.min_zmp_margin_m.value_or(NAN) * 1e3, summary.max_torque_ratio, out_dir.c_str());
  for (const std::string& failure : summary.failures) {
    std::printf("servowalk:   %s\n", failure.c_str());
  }
}

// Loads everything the run needs; throws config::LoadError (or another exception) on bad input.
std::optional<ScenarioRunner> prepare(const RunArguments& arguments, Scenario& scenario) {
  scenario = servowalk::app::loadScenario(arguments.scenario, arguments.overrides);
  scenario.outputs.dir = arguments.out_dir;
  std::optional<ScenarioRunner> runner(std::in_place, scenario);
  createOutDir(arguments.out_dir);
  if (scenario.outputs.scene) {
    std::ofstream(arguments.out_dir + "/scene.xml") << runner->sceneMjcf();
  }
  return runner;
}

int runCommand(RunArguments arguments) {
  if (arguments.out_dir.empty()) {
    arguments.out_dir = defaultOutDir(arguments.scenario);
  }
  Scenario scenario;
  std::optional<ScenarioRunner> runner;
  std::optional<servowalk::app::RunLog> log;
  try {
    runner = prepare(arguments, scenario);
    if (scenario.outputs.log) {
      log.emplace(arguments.out_dir + "/log.csv", runner->module().model, runner->logColumns());
    }
  } catch (const servowalk::config::LoadError& error) {
    std::cerr << error.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& error) {
    std::cerr << arguments.scenario << ": " << error.what() << "\n";
    return kExitBadInput;
  }
  const RunSummary summary = runner->run(log ? &*log : nullptr, progressPrinter(scenario));
  servowalk::app::writeSummaryJson(summary, arguments.out_dir + "/summary.json");
  printOutcome(summary, arguments.out_dir);
  return summary.success ? 0 : kExitFailed;
}

// Parses the command line and runs the chosen command; returns the exit code.
int parseAndRun(int argc, char** argv) {
  CLI::App cli{"servowalk: humanoid whole-body control, simulated in MuJoCo"};
  cli.require_subcommand(1);
  RunArguments arguments;
  CLI::App* run = cli.add_subcommand("run", "run a scenario; write DIR/summary.json, DIR/log.csv");
  run->add_option("scenario", arguments.scenario, "scenario YAML (docs/scenario.md)")->required();
  run->add_option("--out", arguments.out_dir, "output directory (default: out/<scenario name>)");
  run->add_option("--set", arguments.overrides, "override a scenario key: dotted.key=value")
      ->allow_extra_args(false);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    if (error.get_exit_code() == 0) {
      return cli.exit(error);
    }
    std::cerr << "servowalk: " << error.what() << " (see servowalk run --help)\n";
    return kExitBadInput;
  }
  return runCommand(arguments);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return parseAndRun(argc, argv);
  } catch (const std::exception& error) {
    std::cerr << "servowalk: " << error.what() << "\n";
    return kExitFailed;
  } catch (...) {
    std::cerr << "servowalk: unknown error\n";
    return kExitFailed;
  }
}
