#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "servowalk/app/campaign.hpp"

namespace servowalk::app {

// How a campaign starts the servowalk command line for its runs.
struct SelfInvocation {
  // The program the runs execute: "/proc/self/exe" from the command line itself (the image this
  // process runs, even if the file was rebuilt since), the built binary in tests, python3 from
  // the Python module.
  std::string executable = "/proc/self/exe";
  // argv before `run`, argv[0] first (`python3 -m servowalk` from the Python module).
  std::vector<std::string> arguments = {"servowalk"};
};

// How one shard of a campaign runs (docs/scenario.md, "Campaigns").
struct CampaignOptions {
  std::string out_dir;  // DIR: runs in DIR/runs/<k>/, tables and summaries in DIR
  Shard shard;
  int jobs = 1;  // runs at once, each a child process
  SelfInvocation self;
};

// The header of a campaign table (one row per run).
extern const char* const kCampaignTableHeader;

// Runs the shard's runs, at most `jobs` at once, as `self run SCENARIO --out
// DIR/runs/<k> --set ...` (stdout and stderr to DIR/runs/<k>/stdout.txt, stderr.txt), printing
// one line per finished run to `progress`; then writes DIR/table-<i>-of-<N>.csv and
// DIR/summary-<i>-of-<N>.json. Before starting any run it loads the scenario with every run's
// overrides, so that a bad override is a config::LoadError (naming the campaign file, the run
// and the scenario key) rather than a failed run. Returns the exit code: 0 every run
// succeeded, 1 some run failed or crashed, 2 some run exited 2 (bad input).
int runCampaignShard(const Campaign& campaign, const CampaignOptions& options,
                     std::ostream& progress);

// What a merge found.
struct CampaignTotals {
  int runs = 0;
  int successes = 0;
  int shards = 0;
  std::vector<int> failures;  // indices of the runs that did not exit 0, ascending
};

// Reads every DIR/table-<i>-of-<N>.csv, checks that they are all N shards of this campaign
// (one shard count, no shard missing, every run exactly once, each in its own shard, with the
// overrides the campaign gives it), writes DIR/table.csv (rows by index) and DIR/summary.json.
// Throws config::LoadError naming the table or DIR when they do not add up.
CampaignTotals mergeCampaign(const Campaign& campaign, const std::string& out_dir);

// The number of CPUs this process may run on (its affinity mask, which a cluster scheduler
// sets; std::thread::hardware_concurrency counts the whole machine), at least 1.
int availableCores();

// RFC 4180: the field in double quotes, inner quotes doubled.
std::string csvQuoted(const std::string& field);
// RFC 4180 records of `text` (LF or CRLF line ends, quoted fields may hold commas, quotes and
// line breaks). Throws std::invalid_argument naming the line of a malformed quoted field.
std::vector<std::vector<std::string>> parseCsv(const std::string& text);

}  // namespace servowalk::app
