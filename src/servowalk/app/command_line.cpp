// The `servowalk` command line (docs/scenario.md): `servowalk run SCENARIO.yaml [--out DIR]
// [--set key=value ...]` runs a scenario and writes DIR/summary.json and DIR/log.csv. Exit codes:
// 0 the scenario's success criteria hold, 1 the run completed but failed them, 2 bad input (one
// line on stderr naming the file and the key). `servowalk campaign CAMPAIGN.yaml [--out DIR]
// [--shard i/N] [--jobs J]` runs many scenario runs as child processes and writes a table and a
// success rate; `servowalk campaign CAMPAIGN.yaml --merge [--out DIR]` merges the shards' tables.
// `servowalk view DIR` writes DIR/replay.html, the run's replay in a browser (docs/viewer.md).
#include "servowalk/app/command_line.hpp"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <numbers>
#include <optional>
#include <string>

#include "servowalk/app/campaign.hpp"
#include "servowalk/app/campaign_runner.hpp"
#include "servowalk/app/replay_page.hpp"
#include "servowalk/app/run_log.hpp"
#include "servowalk/app/scenario.hpp"
#include "servowalk/app/scenario_runner.hpp"
#include "servowalk/config/load_error.hpp"

namespace servowalk::app {

namespace {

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
    throw config::LoadError(out_dir, "", "cannot create the output directory: " + error.message());
  }
}

// Progress of a run: on a terminal, a bar redrawn in place about every 0.1 simulated second
// with the simulated time and the speed so far; otherwise one line a simulated second.
ScenarioRunner::Progress progressPrinter(const Scenario& scenario) {
  if (!scenario.outputs.progress) {
    return {};
  }
  const bool terminal = isatty(fileno(stdout)) != 0;
  const double every = terminal ? 0.1 : 1.0;
  const auto start = std::chrono::steady_clock::now();
  return [=, next = 0.0](double time) mutable {
    if (time + 1e-9 < next) {
      return;
    }
    next += every;
    if (!terminal) {
      std::printf("servowalk: t = %6.2f / %.2f s\n", time, scenario.duration);
      std::fflush(stdout);
      return;
    }
    constexpr int kWidth = 30;
    const double done = std::clamp(time / std::max(scenario.duration, 1e-9), 0.0, 1.0);
    const int filled = static_cast<int>(done * kWidth);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("\rservowalk: [%s%s] %3.0f %% t = %6.2f / %.2f s, %.1fx real time ",
                std::string(filled, '#').c_str(), std::string(kWidth - filled, '.').c_str(),
                100.0 * done, time, scenario.duration, time / std::max(wall, 1e-9));
    std::fflush(stdout);
  };
}

// The outcome's line: what the run was for (visual errors, walking steps, or the CoM drift
// of a standing run), then one line per failed criterion.
void printOutcome(const RunSummary& summary, const std::string& out_dir) {
  std::printf("\rservowalk: %s after %.2f s simulated in %.2f s (%.1fx real time): ",
              summary.success ? "success" : "FAILED", summary.sim_time_s, summary.wall_time_s,
              summary.realtime_factor);
  if (summary.walk) {
    std::printf("%d steps, ", summary.walk->steps);
  } else {
    std::printf("CoM drift %.2f mm, ", summary.com_drift_m * 1e3);
  }
  if (summary.visual && summary.visual->hand_position_error_m) {
    std::printf("hand %.1f mm %.2f deg, ", *summary.visual->hand_position_error_m * 1e3,
                *summary.visual->hand_orientation_error_rad * 180.0 / std::numbers::pi);
  }
  if (summary.visual && summary.visual->gaze_error_px) {
    std::printf("gaze %.2f px, ", *summary.visual->gaze_error_px);
  }
  std::printf("min ZMP margin %.1f mm -> %s/summary.json\n",
              summary.min_zmp_margin_m.value_or(NAN) * 1e3, out_dir.c_str());
  for (const std::string& failure : summary.failures) {
    std::printf("servowalk:   %s\n", failure.c_str());
  }
}

}  // namespace

DirectoryRun runScenarioInDirectory(const std::string& scenario_path,
                                    const std::vector<std::string>& overrides,
                                    const std::string& out_dir, bool show_progress) {
  Scenario scenario = loadScenario(scenario_path, overrides);
  scenario.outputs.dir = out_dir;
  scenario.outputs.progress = scenario.outputs.progress && show_progress;
  // What fails before the run starts is the input's fault; what fails during it is not.
  std::optional<ScenarioRunner> runner;
  try {
    createOutDir(out_dir);
    runner.emplace(scenario);
  } catch (const config::LoadError&) {
    throw;
  } catch (const std::exception& error) {
    throw config::LoadError(scenario_path, "", error.what());
  }
  if (scenario.outputs.scene) {
    std::ofstream(out_dir + "/scene.xml") << runner->sceneMjcf();
  }
  std::optional<RunLog> log;
  if (scenario.outputs.log) {
    log.emplace(out_dir + "/log.csv", runner->module().model, runner->logColumns());
  }
  DirectoryRun run{runner->run(log ? &*log : nullptr, progressPrinter(scenario)),
                   scenario.outputs.log};
  log.reset();  // the whole log is on disk before the summary says the run is over
  writeSummaryJson(run.summary, out_dir + "/summary.json");
  return run;
}

namespace {

int runCommand(RunArguments arguments) {
  if (arguments.out_dir.empty()) {
    arguments.out_dir = defaultOutDir(arguments.scenario);
  }
  RunSummary summary;
  try {
    summary =
        runScenarioInDirectory(arguments.scenario, arguments.overrides, arguments.out_dir, true)
            .summary;
  } catch (const config::LoadError& error) {
    std::cerr << error.what() << "\n";
    return kExitBadInput;
  }
  printOutcome(summary, arguments.out_dir);
  return summary.success ? 0 : kExitFailed;
}

struct CampaignArguments {
  std::string campaign;
  std::string out_dir;
  std::string shard = "0/1";
  int jobs = 0;
  bool merge = false;
  const CLI::Option* jobs_option = nullptr;  // --jobs given: else one run per available core
};

CLI::App* addCampaignCommand(CLI::App& cli, CampaignArguments& arguments) {
  CLI::App* campaign = cli.add_subcommand(
      "campaign", "run a scenario many times (a grid, random placements) in parallel processes");
  campaign->add_option("campaign", arguments.campaign, "campaign YAML (docs/scenario.md)")
      ->required();
  campaign->add_option("--out", arguments.out_dir,
                       "output directory (default: out/campaign_<campaign name>)");
  CLI::Option* shard = campaign->add_option(
      "--shard", arguments.shard, "run only the runs k with k % N == i (default 0/1: all)");
  CLI::Option* jobs =
      campaign->add_option("--jobs", arguments.jobs, "runs at once (default: one per core)");
  arguments.jobs_option = jobs;
  campaign
      ->add_flag("--merge", arguments.merge,
                 "merge DIR/table-*-of-N.csv into DIR/table.csv and DIR/summary.json")
      ->excludes(shard)
      ->excludes(jobs);
  return campaign;
}

int campaignCommand(CampaignArguments arguments, const SelfInvocation& self) {
  Campaign campaign;
  CampaignOptions options;
  try {
    options.shard = parseShard(arguments.shard);
    const bool jobs_given = arguments.jobs_option->count() > 0;
    if (jobs_given && (arguments.jobs < 1 || arguments.jobs > 4096)) {
      throw std::invalid_argument("--jobs: must be within [1, 4096] (got " +
                                  std::to_string(arguments.jobs) + ")");
    }
    campaign = loadCampaign(arguments.campaign);
  } catch (const config::LoadError& error) {
    std::cerr << error.what() << "\n";
    return kExitBadInput;
  } catch (const std::invalid_argument& error) {
    std::cerr << "servowalk campaign: " << error.what() << "\n";
    return kExitBadInput;
  }
  if (arguments.out_dir.empty()) {
    arguments.out_dir = (std::filesystem::path("out") /
                         ("campaign_" + std::filesystem::path(arguments.campaign).stem().string()))
                            .string();
  }
  try {
    if (arguments.merge) {
      const CampaignTotals totals = mergeCampaign(campaign, arguments.out_dir);
      std::printf("campaign: merged %d shards: %d of %d runs succeeded (%.1f %%) -> %s/table.csv\n",
                  totals.shards, totals.successes, totals.runs,
                  100.0 * totals.successes / std::max(1, totals.runs), arguments.out_dir.c_str());
      return 0;
    }
    options.out_dir = arguments.out_dir;
    options.self = self;
    options.jobs = arguments.jobs_option->count() > 0 ? arguments.jobs : availableCores();
    return runCampaignShard(campaign, options, std::cout);
  } catch (const config::LoadError& error) {
    std::cerr << error.what() << "\n";
    return kExitBadInput;
  }
}

int viewCommand(const std::string& out_dir) {
  if (replayScript().empty()) {
    std::cerr << "servowalk view: this binary was built without the replay viewer "
                 "(SERVOWALK_BUILD_VIEWER=OFF)\n";
    return kExitBadInput;
  }
  try {
    const ReplayPage page = writeReplayPage(out_dir);
    std::printf("servowalk view: %zu ticks, %zu footsteps, %zu head camera frames -> %s\n",
                page.ticks, page.footsteps, page.camera_frames, page.path.c_str());
    return 0;
  } catch (const config::LoadError& error) {
    std::cerr << error.what() << "\n";
    return kExitBadInput;
  }
}

// Parses the command line and runs the chosen command; returns the exit code.
int parseAndRun(int argc, const char* const* argv, const SelfInvocation& self) {
  CLI::App cli{"servowalk: humanoid whole-body control, simulated in MuJoCo"};
  cli.require_subcommand(1);
  RunArguments arguments;
  CLI::App* run = cli.add_subcommand("run", "run a scenario; write DIR/summary.json, DIR/log.csv");
  run->add_option("scenario", arguments.scenario, "scenario YAML (docs/scenario.md)")->required();
  run->add_option("--out", arguments.out_dir, "output directory (default: out/<scenario name>)");
  run->add_option("--set", arguments.overrides, "override a scenario key: dotted.key=value")
      ->allow_extra_args(false);
  CampaignArguments campaign_arguments;
  CLI::App* campaign = addCampaignCommand(cli, campaign_arguments);
  std::string view_dir;
  CLI::App* view = cli.add_subcommand(
      "view", "write DIR/replay.html, a page that replays the run of DIR in a browser");
  view->add_option("dir", view_dir, "a run's output directory")->required();
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    if (error.get_exit_code() == 0) {
      return cli.exit(error);
    }
    std::cerr << "servowalk: " << error.what() << " (see servowalk run --help)\n";
    return kExitBadInput;
  }
  if (campaign->parsed()) {
    return campaignCommand(campaign_arguments, self);
  }
  if (view->parsed()) {
    return viewCommand(view_dir);
  }
  return runCommand(arguments);
}

}  // namespace

int runCommandLine(int argc, const char* const* argv, const SelfInvocation& self) {
  try {
    return parseAndRun(argc, argv, self);
  } catch (const std::exception& error) {
    std::cerr << "servowalk: " << error.what() << "\n";
    return kExitFailed;
  } catch (...) {
    std::cerr << "servowalk: unknown error\n";
    return kExitFailed;
  }
}

}  // namespace servowalk::app
