#include "servowalk/app/campaign.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>

#include "servowalk/config/load_error.hpp"
#include "servowalk/config/text_file.hpp"
#include "servowalk/config/yaml_reader.hpp"

namespace servowalk::app {

namespace {

constexpr int kMaxRandomCount = 100000;
constexpr std::int64_t kMaxGridRuns = 1000000;
// Bounds of a random key's min and max: wide enough for any scenario value, small enough that
// max - min stays finite.
constexpr double kRandomBound = 1e12;
// The random stream of run k is seeded with seed * kSeedStride + k (docs/scenario.md).
constexpr std::uint64_t kSeedStride = 1000003;

std::string resolveAgainst(const std::string& file, const std::string& relative) {
  const std::filesystem::path path(relative);
  if (path.is_absolute()) {
    return relative;
  }
  return (std::filesystem::path(file).parent_path() / path).lexically_normal().string();
}

// A YAML node as the text --set parses back to the same value: a scalar's own text, a
// sequence or map in flow style.
std::string yamlText(const YAML::Node& node) {
  if (node.IsScalar()) {
    return node.Scalar();
  }
  YAML::Emitter out;
  out.SetSeqFormat(YAML::Flow);
  out.SetMapFormat(YAML::Flow);
  out << node;
  return out.c_str();
}

bool validKey(const std::string& key) {
  return !key.empty() && key.find('=') == std::string::npos &&
         key.find_first_of(" \t") == std::string::npos;
}

// `set`, or one of `runs`: a list of "dotted.key=value" strings. The reader checks the list; the
// raw node (the same list) gives each element's text (the reader reads no strings out of a
// sequence). Raw nodes are indexed only once the reader has checked their shape: yaml-cpp throws
// on a scalar's subscript.
std::vector<std::string> readOverrides(const config::YamlReader& set, const YAML::Node& raw) {
  const std::vector<config::YamlReader> elements = set.elements();
  std::vector<std::string> out;
  for (std::size_t i = 0; i < elements.size(); ++i) {
    if (!raw[i].IsScalar()) {
      elements[i].fail("", "must be a string dotted.key=value");
    }
    const std::string text = raw[i].Scalar();
    const std::size_t equals = text.find('=');
    if (equals == std::string::npos || !validKey(text.substr(0, equals))) {
      elements[i].fail("", "must be dotted.key=value (got '" + text + "')");
    }
    out.push_back(text);
  }
  return out;
}

std::vector<std::pair<std::string, std::vector<std::string>>> readGrid(
    const config::YamlReader& grid, const YAML::Node& root) {
  const std::vector<std::string> keys = grid.keys();
  const YAML::Node raw = root["grid"];
  if (keys.empty()) {
    grid.fail("", "needs at least one key");
  }
  std::vector<std::pair<std::string, std::vector<std::string>>> out;
  std::int64_t runs = 1;
  for (const std::string& key : keys) {
    if (!validKey(key)) {
      grid.fail(key, "is not a dotted scenario key");
    }
    const std::size_t count = grid.child(key).elements().size();
    if (count == 0) {
      grid.fail(key, "must list at least one value");
    }
    std::vector<std::string> values;
    for (std::size_t i = 0; i < count; ++i) {
      values.push_back(yamlText(raw[key][i]));
    }
    out.emplace_back(key, std::move(values));
    runs *= static_cast<std::int64_t>(count);
    if (runs > kMaxGridRuns) {
      grid.fail("", "more than " + std::to_string(kMaxGridRuns) + " runs");
    }
  }
  return out;
}

RandomKey readRandomKey(const config::YamlReader& spec, const YAML::Node& raw,
                        const std::string& key) {
  if (!raw.IsMap()) {
    spec.fail("", "must be a map {min, max}");
  }
  RandomKey out;
  out.key = key;
  const YAML::Node raw_min = raw["min"];
  if (raw_min.IsDefined() && raw_min.IsSequence()) {
    const int size = static_cast<int>(raw_min.size());
    if (size == 0) {
      spec.fail("min", "must not be empty");
    }
    out.min = spec.vector("min", size, -kRandomBound, kRandomBound);
    out.max = spec.vector("max", size, -kRandomBound, kRandomBound);
  } else {
    out.scalar = true;
    out.min = Eigen::VectorXd::Constant(1, spec.number("min", -kRandomBound, kRandomBound));
    out.max = Eigen::VectorXd::Constant(1, spec.number("max", -kRandomBound, kRandomBound));
  }
  for (Eigen::Index i = 0; i < out.min.size(); ++i) {
    if (out.min[i] > out.max[i]) {
      std::ostringstream what;
      what << "must not exceed max";
      if (!out.scalar) {
        what << " (component " << i << ")";
      }
      what << " (got " << out.min[i] << " > " << out.max[i] << ")";
      spec.fail("min", what.str());
    }
  }
  return out;
}

// Formats a drawn value short (6 significant digits) unless rounding would take it out of
// [min, max], so that a run never gets a value outside the range the file states.
std::string formatDrawn(double value, double min, double max) {
  char text[40];
  std::snprintf(text, sizeof(text), "%.6g", value);
  const double back = std::strtod(text, nullptr);
  if (back < min || back > max) {
    std::snprintf(text, sizeof(text), "%.17g", value);
  }
  return text;
}

// Uniform in [0, 1) from the top 53 bits: the engine's output is fixed by the standard, a
// std::uniform_real_distribution's is not, and shards may run on different standard libraries.
double unitDraw(std::mt19937_64& engine) {
  return static_cast<double>(engine() >> 11) * 0x1.0p-53;
}

}  // namespace

int Campaign::gridSize() const {
  if (grid.empty()) {
    return 0;
  }
  int product = 1;
  for (const auto& entry : grid) {
    product *= static_cast<int>(entry.second.size());
  }
  return product;
}

Campaign loadCampaign(const std::string& path) {
  return parseCampaign(config::readTextFile(path), path);
}

Campaign parseCampaign(const std::string& text, const std::string& file) {
  const config::YamlReader reader = config::YamlReader::parse(text, file);
  // The same document as yaml-cpp nodes, for the strings inside lists; the reader above has
  // already rejected text that does not parse.
  const YAML::Node raw = YAML::Load(text);
  Campaign campaign;
  campaign.file = file;
  campaign.scenario = resolveAgainst(file, reader.string("scenario"));
  if (reader.has("set")) {
    campaign.common = readOverrides(reader.child("set"), raw["set"]);
  }
  if (reader.has("runs")) {
    const std::vector<config::YamlReader> runs = reader.child("runs").elements();
    if (runs.size() > static_cast<std::size_t>(kMaxRandomCount)) {
      reader.fail("runs", "more than " + std::to_string(kMaxRandomCount) + " runs");
    }
    for (std::size_t i = 0; i < runs.size(); ++i) {
      campaign.listed.push_back(readOverrides(runs[i], raw["runs"][i]));
    }
  }
  if (reader.has("grid")) {
    campaign.grid = readGrid(reader.child("grid"), raw);
  }
  if (reader.has("random")) {
    const config::YamlReader random = reader.child("random");
    campaign.random_count = random.integer("count", 0, kMaxRandomCount);
    campaign.random_seed =
        static_cast<std::uint64_t>(random.integer("seed", 0, std::numeric_limits<int>::max()));
    const config::YamlReader keys = random.child("keys");
    const std::vector<std::string> names = keys.keys();
    if (names.empty()) {
      keys.fail("", "needs at least one key");
    }
    for (const std::string& name : names) {
      if (!validKey(name)) {
        keys.fail(name, "is not a dotted scenario key");
      }
      campaign.random_keys.push_back(
          readRandomKey(keys.child(name), raw["random"]["keys"][name], name));
    }
  }
  if (campaign.grid.empty() && campaign.random_keys.empty() && campaign.listed.empty()) {
    reader.fail("grid", "missing: a campaign needs a grid, a random set or listed runs");
  }
  if (campaign.size() == 0) {
    reader.fail(reader.has("runs") ? "runs" : "random.count", "the campaign has no runs");
  }
  reader.rejectUnknownKeys();
  return campaign;
}

std::vector<std::string> runOverrides(const Campaign& campaign, int k) {
  if (k < 0 || k >= campaign.size()) {
    throw std::out_of_range("campaign run " + std::to_string(k) + " of " +
                            std::to_string(campaign.size()));
  }
  std::vector<std::string> out;
  const int grid_size = campaign.gridSize();
  if (k < grid_size) {
    std::vector<std::size_t> digits(campaign.grid.size());
    int rest = k;
    for (std::size_t i = campaign.grid.size(); i-- > 0;) {
      const int count = static_cast<int>(campaign.grid[i].second.size());
      digits[i] = static_cast<std::size_t>(rest % count);
      rest /= count;
    }
    for (std::size_t i = 0; i < campaign.grid.size(); ++i) {
      out.push_back(campaign.grid[i].first + "=" + campaign.grid[i].second[digits[i]]);
    }
    return out;
  }
  if (k >= grid_size + campaign.random_count) {
    return campaign.listed[static_cast<std::size_t>(k - grid_size - campaign.random_count)];
  }
  std::mt19937_64 engine(campaign.random_seed * kSeedStride + static_cast<std::uint64_t>(k));
  for (const RandomKey& key : campaign.random_keys) {
    std::string value = key.scalar ? "" : "[";
    for (Eigen::Index i = 0; i < key.min.size(); ++i) {
      const double drawn = key.min[i] + unitDraw(engine) * (key.max[i] - key.min[i]);
      value += (i == 0 ? "" : ", ") + formatDrawn(drawn, key.min[i], key.max[i]);
    }
    out.push_back(key.key + "=" + value + (key.scalar ? "" : "]"));
  }
  return out;
}

std::vector<std::string> allOverrides(const Campaign& campaign, int k) {
  std::vector<std::string> out = campaign.common;
  for (std::string& override : runOverrides(campaign, k)) {
    out.push_back(std::move(override));
  }
  return out;
}

Shard parseShard(const std::string& text) {
  const auto fail = [&]() -> Shard {
    throw std::invalid_argument("--shard: must be i/N with N >= 1 and 0 <= i < N (got '" + text +
                                "')");
  };
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) {
    return fail();
  }
  const auto parse = [&](std::size_t begin, std::size_t end, int& value) {
    if (begin == end) {
      return false;
    }
    for (std::size_t i = begin; i < end; ++i) {
      if (text[i] < '0' || text[i] > '9') {
        return false;
      }
    }
    const auto result = std::from_chars(text.data() + begin, text.data() + end, value);
    return result.ec == std::errc() && result.ptr == text.data() + end;
  };
  Shard shard;
  if (!parse(0, slash, shard.index) || !parse(slash + 1, text.size(), shard.count) ||
      shard.count < 1 || shard.index >= shard.count) {
    return fail();
  }
  return shard;
}

std::vector<int> shardIndices(int runs, const Shard& shard) {
  std::vector<int> out;
  for (int k = shard.index; k < runs; k += shard.count) {
    out.push_back(k);
  }
  return out;
}

}  // namespace servowalk::app
