#include "servowalk/app/campaign_runner.hpp"

#include <fcntl.h>
#include <sched.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <thread>

#include "servowalk/app/json_file.hpp"
#include "servowalk/app/scenario.hpp"
#include "servowalk/config/load_error.hpp"
#include "servowalk/config/text_file.hpp"

namespace servowalk::app {

const char* const kCampaignTableHeader =
    "index,overrides,exit_code,success,fell,hand_position_error_m,hand_orientation_error_rad,"
    "gaze_error_px,steps,time_to_reach_s,path_length_m,sim_time_s,wall_time_s,realtime_factor";

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr int kExitFailed = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitCrashed = -1;  // the run ended by a signal (or could not be started)
constexpr std::size_t kTableColumns = 14;
constexpr std::size_t kOverridesColumn = 1;
constexpr std::size_t kExitCodeColumn = 2;

std::string joined(const std::vector<std::string>& items, const std::string& separator) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    out += (i == 0 ? "" : separator) + items[i];
  }
  return out;
}

// "[1, 5, 7]", for the progress lines and error messages.
std::string listedIndices(const std::vector<int>& indices) {
  std::string out = "[";
  for (std::size_t i = 0; i < indices.size(); ++i) {
    out += (i == 0 ? "" : ", ") + std::to_string(indices[i]);
  }
  return out + "]";
}

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.9g", value);
  return text;
}

nlohmann::ordered_json rate(int successes, int runs) {
  return runs == 0 ? nlohmann::ordered_json(nullptr)
                   : finiteOrNull(static_cast<double>(successes) / runs);
}

std::string tableName(const Shard& shard) {
  return "table-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count) + ".csv";
}

// Writes through a temporary file and a rename, so that a merge never reads half a file.
void writeAtomically(const fs::path& path, const std::string& text) {
  const fs::path temporary = path.string() + ".tmp";
  {
    std::ofstream out(temporary);
    out << text;
    if (!out) {
      throw config::LoadError(path.string(), "", "cannot write");
    }
  }
  std::error_code error;
  fs::rename(temporary, path, error);
  if (error) {
    throw config::LoadError(path.string(), "", "cannot write: " + error.message());
  }
}

void createDirectory(const fs::path& dir) {
  std::error_code error;
  fs::create_directories(dir, error);
  if (error) {
    throw config::LoadError(dir.string(), "", "cannot create the directory: " + error.message());
  }
}

// The run's overrides as the table shows them (the common ones are the campaign file's).
std::string overridesField(const Campaign& campaign, int k) {
  return joined(runOverrides(campaign, k), ";");
}

struct RunOutcome {
  int index = 0;
  int exit_code = kExitCrashed;
  double wall_time_s = 0.0;
};

// One table row: the run's exit code and its summary's figures (empty where null or absent,
// all empty when the run wrote no readable summary).
std::string tableRow(const Campaign& campaign, const RunOutcome& run, const fs::path& run_dir,
                     std::ostream& progress) {
  std::vector<std::string> cells = {std::to_string(run.index),
                                    csvQuoted(overridesField(campaign, run.index)),
                                    std::to_string(run.exit_code)};
  const auto addNumber = [&](const std::optional<double>& value) {
    cells.push_back(value ? number(*value) : "");
  };
  const auto addBoolean = [&](const std::optional<bool>& value) {
    cells.push_back(value ? (*value ? "true" : "false") : "");
  };
  const fs::path summary_path = run_dir / "summary.json";
  if (fs::exists(summary_path)) {
    try {
      const JsonDocument summary = JsonDocument::loadFile(summary_path.string());
      addBoolean(summary.boolean("success"));
      addBoolean(summary.boolean("fell"));
      addNumber(summary.number("hand_position_error_m"));
      addNumber(summary.number("hand_orientation_error_rad"));
      addNumber(summary.number("gaze_error_px"));
      addNumber(summary.number("mission.steps"));
      addNumber(summary.number("mission.time_to_reach_s"));
      addNumber(summary.number("mission.path_length_m"));
      addNumber(summary.number("sim_time_s"));
      addNumber(summary.number("wall_time_s"));
      addNumber(summary.number("realtime_factor"));
    } catch (const JsonError& error) {
      progress << "campaign: index " << run.index << ": " << error.what() << "\n";
      cells.resize(kExitCodeColumn + 1);
    }
  }
  cells.resize(kTableColumns);
  return joined(cells, ",") + "\n";
}

pid_t spawnRun(const Campaign& campaign, const CampaignOptions& options, int k,
               const fs::path& run_dir) {
  std::vector<std::string> arguments = options.self.arguments;
  arguments.insert(arguments.end(), {"run", campaign.scenario, "--out", run_dir.string()});
  for (const std::string& override : allOverrides(campaign, k)) {
    arguments.push_back("--set");
    arguments.push_back(override);
  }
  arguments.push_back("--set");
  arguments.push_back("outputs.progress=false");
  std::vector<char*> argv;
  argv.reserve(arguments.size() + 1);
  for (std::string& argument : arguments) {
    argv.push_back(argument.data());
  }
  argv.push_back(nullptr);
  const std::string out_path = (run_dir / "stdout.txt").string();
  const std::string err_path = (run_dir / "stderr.txt").string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int error =
      posix_spawn(&pid, options.self.executable.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) {
    throw std::system_error(error, std::generic_category(),
                            "cannot start " + options.self.executable);
  }
  return pid;
}

// A bad override found before anything runs: one line naming the campaign, the run and (through
// the scenario's own error) the scenario file and key.
void checkEveryRunLoads(const Campaign& campaign, const std::vector<int>& indices) {
  std::error_code error;
  if (!fs::is_regular_file(campaign.scenario, error)) {
    throw config::LoadError(campaign.file, "scenario", "cannot open " + campaign.scenario);
  }
  for (const int k : indices) {
    std::vector<std::string> overrides = allOverrides(campaign, k);
    overrides.push_back("outputs.progress=false");
    try {
      static_cast<void>(loadScenario(campaign.scenario, overrides));
    } catch (const std::exception& error) {
      throw config::LoadError(campaign.file, "run " + std::to_string(k), error.what());
    }
  }
}

void printFinished(std::ostream& progress, std::size_t done, std::size_t total,
                   const RunOutcome& run, int signal) {
  char line[160];
  std::snprintf(line, sizeof(line), "campaign: %zu/%zu done, index %d exit %d", done, total,
                run.index, run.exit_code);
  progress << line;
  if (signal > 0) {
    progress << " (signal " << signal << ": " << strsignal(signal) << ")";
  }
  std::snprintf(line, sizeof(line), " (%.1f s)\n", run.wall_time_s);
  progress << line << std::flush;
}

std::vector<RunOutcome> runAll(const Campaign& campaign, const CampaignOptions& options,
                               const std::vector<int>& indices, const fs::path& runs_dir,
                               std::ostream& progress) {
  struct Running {
    int index;
    Clock::time_point start;
  };
  std::map<pid_t, Running> running;
  std::vector<RunOutcome> outcomes;
  std::size_t next = 0;
  const std::size_t jobs = static_cast<std::size_t>(std::max(1, options.jobs));
  while (next < indices.size() || !running.empty()) {
    while (running.size() < jobs && next < indices.size()) {
      const int k = indices[next++];
      const fs::path run_dir = runs_dir / std::to_string(k);
      std::error_code ignored;
      fs::remove_all(run_dir, ignored);  // no summary of an earlier campaign is read back
      createDirectory(run_dir);
      const Clock::time_point start = Clock::now();
      try {
        running.emplace(spawnRun(campaign, options, k, run_dir), Running{k, start});
      } catch (const std::system_error& error) {
        progress << "campaign: index " << k << ": " << error.what() << "\n";
        outcomes.push_back({k, kExitCrashed, 0.0});
        printFinished(progress, outcomes.size(), indices.size(), outcomes.back(), 0);
      }
    }
    if (running.empty()) {
      continue;
    }
    int status = 0;
    // Every child of this process is one of its runs.
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) {
        continue;
      }
      throw std::system_error(errno, std::generic_category(), "waitpid");
    }
    const auto it = running.find(pid);
    if (it == running.end()) {
      continue;
    }
    RunOutcome outcome;
    outcome.index = it->second.index;
    outcome.wall_time_s = std::chrono::duration<double>(Clock::now() - it->second.start).count();
    int signal = 0;
    if (WIFEXITED(status)) {
      outcome.exit_code = WEXITSTATUS(status);
    } else if (WIFSIGNALED(status)) {
      signal = WTERMSIG(status);
    }
    running.erase(it);
    outcomes.push_back(outcome);
    printFinished(progress, outcomes.size(), indices.size(), outcome, signal);
  }
  std::sort(outcomes.begin(), outcomes.end(),
            [](const RunOutcome& a, const RunOutcome& b) { return a.index < b.index; });
  return outcomes;
}

struct TableRow {
  int index = 0;
  std::vector<std::string> cells;
};

// The rows of one shard table, checked against the campaign.
std::vector<TableRow> readTable(const Campaign& campaign, const fs::path& path,
                                const Shard& shard) {
  std::vector<std::vector<std::string>> records;
  try {
    records = parseCsv(config::readTextFile(path.string()));
  } catch (const std::invalid_argument& error) {
    throw config::LoadError(path.string(), "", error.what());
  }
  std::vector<std::string> header;
  std::stringstream header_text(kCampaignTableHeader);
  for (std::string name; std::getline(header_text, name, ',');) {
    header.push_back(name);
  }
  if (records.empty() || records.front() != header) {
    throw config::LoadError(path.string(), "line 1", "not a campaign table's header");
  }
  std::vector<TableRow> rows;
  for (std::size_t r = 1; r < records.size(); ++r) {
    const std::string line = "row " + std::to_string(r);
    std::vector<std::string>& cells = records[r];
    if (cells.size() != kTableColumns) {
      throw config::LoadError(
          path.string(), line,
          "has " + std::to_string(cells.size()) + " fields, not " + std::to_string(kTableColumns));
    }
    int k = -1;
    try {
      std::size_t used = 0;
      k = std::stoi(cells[0], &used);
      if (used != cells[0].size()) {
        k = -1;
      }
    } catch (const std::exception&) {
      k = -1;
    }
    if (k < 0 || k >= campaign.size()) {
      throw config::LoadError(path.string(), line,
                              "index '" + cells[0] + "' is not a run of the campaign (0 to " +
                                  std::to_string(campaign.size() - 1) + ")");
    }
    if (k % shard.count != shard.index) {
      throw config::LoadError(path.string(), line,
                              "index " + std::to_string(k) + " does not belong to shard " +
                                  std::to_string(shard.index) + "/" + std::to_string(shard.count));
    }
    if (cells[kOverridesColumn] != overridesField(campaign, k)) {
      throw config::LoadError(path.string(), line,
                              "index " + std::to_string(k) + ": overrides '" +
                                  cells[kOverridesColumn] + "' are not the campaign's '" +
                                  overridesField(campaign, k) + "' (a table of another campaign?)");
    }
    rows.push_back({k, std::move(cells)});
  }
  return rows;
}

}  // namespace

int availableCores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) == 0) {
    const int count = CPU_COUNT(&set);
    if (count > 0) {
      return count;
    }
  }
  return std::max(1U, std::thread::hardware_concurrency());
}

std::string csvQuoted(const std::string& field) {
  std::string out = "\"";
  for (const char c : field) {
    out += c;
    if (c == '"') {
      out += '"';
    }
  }
  return out + "\"";
}

std::vector<std::vector<std::string>> parseCsv(const std::string& text) {
  std::vector<std::vector<std::string>> records;
  std::vector<std::string> record;
  std::string field;
  int line = 1;
  std::size_t i = 0;
  const auto fail = [&](const std::string& what) {
    throw std::invalid_argument("line " + std::to_string(line) + ": " + what);
  };
  while (i < text.size()) {
    if (text[i] == '"') {
      ++i;
      while (true) {
        if (i >= text.size()) {
          fail("unterminated quoted field");
        }
        if (text[i] == '"') {
          if (i + 1 < text.size() && text[i + 1] == '"') {
            field += '"';
            i += 2;
            continue;
          }
          ++i;
          break;
        }
        line += text[i] == '\n' ? 1 : 0;
        field += text[i++];
      }
      if (i < text.size() && text[i] != ',' && text[i] != '\n' && text[i] != '\r') {
        fail("text after a quoted field's closing quote");
      }
      continue;
    }
    const char c = text[i];
    if (c == ',') {
      record.push_back(std::move(field));
      field.clear();
      ++i;
    } else if (c == '\n' || c == '\r') {
      if (c == '\r') {
        if (i + 1 >= text.size() || text[i + 1] != '\n') {
          fail("carriage return without a line feed");
        }
        ++i;
      }
      ++i;
      record.push_back(std::move(field));
      field.clear();
      records.push_back(std::move(record));
      record.clear();
      ++line;
    } else {
      field += c;
      ++i;
    }
  }
  if (!field.empty() || !record.empty()) {
    record.push_back(std::move(field));
    records.push_back(std::move(record));
  }
  return records;
}

int runCampaignShard(const Campaign& campaign, const CampaignOptions& options,
                     std::ostream& progress) {
  const std::vector<int> indices = shardIndices(campaign.size(), options.shard);
  checkEveryRunLoads(campaign, indices);
  const fs::path out_dir(options.out_dir);
  createDirectory(out_dir / "runs");
  const std::string shard_text =
      std::to_string(options.shard.index) + "/" + std::to_string(options.shard.count);
  progress << "campaign: " << campaign.file << " shard " << shard_text << ": " << indices.size()
           << " of " << campaign.size() << " runs of " << campaign.scenario << ", "
           << std::min<std::size_t>(indices.size(), std::max(1, options.jobs)) << " at once -> "
           << options.out_dir << "\n"
           << std::flush;
  const Clock::time_point start = Clock::now();
  const std::vector<RunOutcome> outcomes =
      runAll(campaign, options, indices, out_dir / "runs", progress);
  const double wall_time_s = std::chrono::duration<double>(Clock::now() - start).count();

  std::string table = std::string(kCampaignTableHeader) + "\n";
  int successes = 0;
  bool bad_input = false;
  std::vector<int> failures;
  for (const RunOutcome& run : outcomes) {
    table += tableRow(campaign, run, out_dir / "runs" / std::to_string(run.index), progress);
    if (run.exit_code == 0) {
      ++successes;
    } else {
      failures.push_back(run.index);
      bad_input = bad_input || run.exit_code == kExitBadInput;
    }
  }
  const fs::path table_path = out_dir / tableName(options.shard);
  writeAtomically(table_path, table);
  const int runs = static_cast<int>(outcomes.size());
  const nlohmann::ordered_json summary = {{"campaign", campaign.file},
                                          {"scenario", campaign.scenario},
                                          {"shard", options.shard.index},
                                          {"shards", options.shard.count},
                                          {"runs", runs},
                                          {"successes", successes},
                                          {"success_rate", rate(successes, runs)},
                                          {"failures", failures},
                                          {"jobs", options.jobs},
                                          {"wall_time_s", finiteOrNull(wall_time_s)}};
  const std::string summary_name = "summary-" + std::to_string(options.shard.index) + "-of-" +
                                   std::to_string(options.shard.count) + ".json";
  writeAtomically(out_dir / summary_name, jsonText(summary));

  char line[200];
  std::snprintf(
      line, sizeof(line), "campaign: shard %s: %d of %d runs succeeded (%.1f %%) in %.1f s",
      shard_text.c_str(), successes, runs, runs == 0 ? 0.0 : 100.0 * successes / runs, wall_time_s);
  progress << line << " -> " << table_path.string() << "\n";
  if (!failures.empty()) {
    progress << "campaign: failed: " << listedIndices(failures) << " (see " << options.out_dir
             << "/runs/<index>/)\n";
  }
  progress << std::flush;
  return bad_input ? kExitBadInput : failures.empty() ? 0 : kExitFailed;
}

CampaignTotals mergeCampaign(const Campaign& campaign, const std::string& out_dir) {
  const fs::path dir(out_dir);
  const std::regex pattern(R"(table-(\d+)-of-(\d+)\.csv)");
  std::map<int, std::set<int>> tables;  // shard count -> shard indices found
  std::error_code error;
  for (fs::directory_iterator it(dir, error), end; !error && it != end; it.increment(error)) {
    const std::string name = it->path().filename().string();
    std::smatch match;
    if (std::regex_match(name, match, pattern)) {
      const int index = std::stoi(match[1]);
      const int count = std::stoi(match[2]);
      if (count < 1 || index >= count) {
        throw config::LoadError(it->path().string(), "", "not a shard i/N with 0 <= i < N");
      }
      tables[count].insert(index);
    }
  }
  if (error) {
    throw config::LoadError(out_dir, "", "cannot read the directory: " + error.message());
  }
  if (tables.empty()) {
    throw config::LoadError(out_dir, "", "no shard tables (table-<i>-of-<N>.csv) to merge");
  }
  if (tables.size() > 1) {
    std::string counts;
    for (const auto& entry : tables) {
      counts += (counts.empty() ? "" : ", ") + std::to_string(entry.first);
    }
    throw config::LoadError(out_dir, "",
                            "shard tables of different shard counts (" + counts +
                                "): remove those of the other campaign");
  }
  const int count = tables.begin()->first;
  const std::set<int>& found = tables.begin()->second;
  std::vector<std::vector<std::string>> by_index(static_cast<std::size_t>(campaign.size()));
  std::vector<bool> seen(static_cast<std::size_t>(campaign.size()), false);
  for (int i = 0; i < count; ++i) {
    const Shard shard{i, count};
    const fs::path path = dir / tableName(shard);
    if (found.count(i) == 0) {
      throw config::LoadError(
          path.string(), "",
          "missing: shard " + std::to_string(i) + "/" + std::to_string(count) + " has not run");
    }
    for (TableRow& row : readTable(campaign, path, shard)) {
      const auto k = static_cast<std::size_t>(row.index);
      if (seen[k]) {
        throw config::LoadError(path.string(), "",
                                "index " + std::to_string(row.index) + " appears twice");
      }
      seen[k] = true;
      by_index[k] = std::move(row.cells);
    }
  }
  std::vector<int> missing;
  for (int k = 0; k < campaign.size(); ++k) {
    if (!seen[static_cast<std::size_t>(k)]) {
      missing.push_back(k);
    }
  }
  if (!missing.empty()) {
    std::vector<int> shown(missing.begin(),
                           missing.begin() + std::min<std::size_t>(10, missing.size()));
    throw config::LoadError(out_dir, "",
                            std::to_string(missing.size()) +
                                " runs missing from the tables: " + listedIndices(shown) +
                                (missing.size() > shown.size() ? " ..." : ""));
  }

  CampaignTotals totals;
  totals.shards = count;
  totals.runs = campaign.size();
  std::map<std::string, int> exit_codes;
  std::string table = std::string(kCampaignTableHeader) + "\n";
  for (int k = 0; k < campaign.size(); ++k) {
    std::vector<std::string>& cells = by_index[static_cast<std::size_t>(k)];
    if (cells[kExitCodeColumn] == "0") {
      ++totals.successes;
    } else {
      totals.failures.push_back(k);
    }
    ++exit_codes[cells[kExitCodeColumn]];
    cells[kOverridesColumn] = csvQuoted(cells[kOverridesColumn]);
    table += joined(cells, ",") + "\n";
  }
  writeAtomically(dir / "table.csv", table);
  nlohmann::ordered_json codes = nlohmann::ordered_json::object();
  for (const auto& [code, runs] : exit_codes) {
    codes[code] = runs;
  }
  const nlohmann::ordered_json summary = {{"campaign", campaign.file},
                                          {"scenario", campaign.scenario},
                                          {"shards", count},
                                          {"runs", totals.runs},
                                          {"successes", totals.successes},
                                          {"success_rate", rate(totals.successes, totals.runs)},
                                          {"failures", totals.failures},
                                          {"exit_codes", std::move(codes)}};
  writeAtomically(dir / "summary.json", jsonText(summary));
  return totals;
}

}  // namespace servowalk::app
