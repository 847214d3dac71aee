#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace servowalk::app {

// One key of a campaign's random set: each component drawn uniformly in [min, max]. A scalar
// key has `scalar` set and vectors of size 1.
struct RandomKey {
  std::string key;  // dotted scenario key ("target.position")
  bool scalar = false;
  Eigen::VectorXd min;
  Eigen::VectorXd max;
};

// A campaign (docs/scenario.md, "Campaigns"): one scenario run many times with different
// overrides. The runs are numbered 0 .. size() - 1: the grid's cartesian product first, in
// lexicographic order of the keys as the file lists them (the first key varies slowest), then
// the random runs, then the listed ones. Everything about run k is a pure function of the file
// and k, so shards on different machines agree on it without talking to each other.
struct Campaign {
  std::string file;      // the campaign YAML
  std::string scenario;  // the scenario YAML, resolved against `file`
  // "dotted.key=value" given to every run, before the run's own overrides.
  std::vector<std::string> common;
  // Per grid key, the YAML texts of its values, in file order.
  std::vector<std::pair<std::string, std::vector<std::string>>> grid;
  int random_count = 0;
  std::uint64_t random_seed = 0;
  std::vector<RandomKey> random_keys;

  // Runs listed one by one (`runs`), each its own "dotted.key=value" overrides.
  std::vector<std::vector<std::string>> listed;

  int gridSize() const;  // product of the value counts; 0 without a grid
  int size() const { return gridSize() + random_count + static_cast<int>(listed.size()); }
};

// Shard i of N takes the runs whose index k has k % N == i.
struct Shard {
  int index = 0;
  int count = 1;
};

// Loads and checks a campaign file; throws config::LoadError naming the file and the key
// (unknown or missing key, empty list, min > max, sizes that differ, count out of range).
[[nodiscard]] Campaign loadCampaign(const std::string& path);
// The same from text; `file` names it in errors and is what `scenario` resolves against.
[[nodiscard]] Campaign parseCampaign(const std::string& text, const std::string& file);

// Run k's own overrides ("key=value", grid keys then random keys, in file order), without the
// common ones. Throws std::out_of_range for k outside [0, size()).
[[nodiscard]] std::vector<std::string> runOverrides(const Campaign& campaign, int k);
// Everything a run is given: the common overrides, then the run's own.
[[nodiscard]] std::vector<std::string> allOverrides(const Campaign& campaign, int k);

// Parses "i/N" (0 <= i < N, N >= 1); throws std::invalid_argument naming --shard.
[[nodiscard]] Shard parseShard(const std::string& text);
// The run indices of a shard, ascending.
[[nodiscard]] std::vector<int> shardIndices(int runs, const Shard& shard);

}  // namespace servowalk::app
