// Campaigns: the run plan (grid order, random draws as a pure function of seed and index, shards),
// bad campaign files and options, the summary writer (keys, non-finite values as null, doubles read
// back bit for bit, strict JSON to Python and jq) and the campaign's reader of it, the runner on a
// stand-in binary (exit codes, crashes, null fields, summaries that are not strict JSON), and one
// small campaign through the built `servowalk` in two shards and a merge.
#include "servowalk/app/campaign.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "scratch_directory.hpp"
#include "servowalk/app/campaign_runner.hpp"
#include "servowalk/app/json_file.hpp"
#include "servowalk/app/scenario.hpp"
#include "servowalk/app/summary.hpp"
#include "servowalk/config/load_error.hpp"
#include "strict_json.hpp"

namespace {

namespace app = servowalk::app;
namespace fs = std::filesystem;

const std::string kSourceDir = SERVOWALK_SOURCE_DIR;
const std::string kStand = kSourceDir + "/scenarios/stand.yaml";
const char* const kFile = "dir/camp.yaml";

app::Campaign parse(const std::string& text) {
  return app::parseCampaign(text, kFile);
}

using servowalk::testing::readTextFile;
using servowalk::testing::strictJsonProblems;
using servowalk::testing::writeTextFile;

// "key=value" -> value.
std::string valueOf(const std::string& override) {
  return override.substr(override.find('=') + 1);
}

// The numbers of a "[a, b, c]" or "a" override value.
std::vector<double> numbers(const std::string& value) {
  std::string text = value;
  for (char& c : text) {
    c = (c == '[' || c == ']' || c == ',') ? ' ' : c;
  }
  std::stringstream stream(text);
  std::vector<double> out;
  for (double x = 0.0; stream >> x;) {
    out.push_back(x);
  }
  return out;
}

// A temporary folder per test.
class TempDir : public servowalk::testing::ScratchDirectory {
 public:
  TempDir()
      : ScratchDirectory("servowalk_campaign_test",
                         ::testing::UnitTest::GetInstance()->current_test_info()->name()) {}
};

// ---- the plan ----

TEST(CampaignPlan, GridRunsAreTheCartesianProductInFileOrderFirstKeySlowest) {
  const app::Campaign campaign = parse(
      "scenario: s.yaml\n"
      "set: [\"duration=2\"]\n"
      "grid:\n"
      "  b.y: [\"1\", \"2\", \"3\"]\n"
      "  a.x: [\"[1.5, -0.5, 0.95]\", [2, 0.5]]\n");
  EXPECT_EQ(campaign.scenario, "dir/s.yaml");  // relative to the campaign file
  ASSERT_EQ(campaign.size(), 6);
  const std::vector<std::vector<std::string>> expected = {
      {"b.y=1", "a.x=[1.5, -0.5, 0.95]"}, {"b.y=1", "a.x=[2, 0.5]"},
      {"b.y=2", "a.x=[1.5, -0.5, 0.95]"}, {"b.y=2", "a.x=[2, 0.5]"},
      {"b.y=3", "a.x=[1.5, -0.5, 0.95]"}, {"b.y=3", "a.x=[2, 0.5]"}};
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(app::runOverrides(campaign, k), expected[k]) << "run " << k;
    const std::vector<std::string> all = app::allOverrides(campaign, k);
    ASSERT_EQ(all.size(), 3U);
    EXPECT_EQ(all[0], "duration=2");  // the common ones first, so that the run's own win
  }
  EXPECT_THROW(static_cast<void>(app::runOverrides(campaign, 6)), std::out_of_range);
  EXPECT_THROW(static_cast<void>(app::runOverrides(campaign, -1)), std::out_of_range);
}

const char* const kRandomCampaign =
    "scenario: /abs/s.yaml\n"
    "grid:\n"
    "  g: [\"1\", \"2\"]\n"
    "random:\n"
    "  count: COUNT\n"
    "  seed: SEED\n"
    "  keys:\n"
    "    target.position: {min: [1.2, -1.0, 0.9], max: [2.2, 1.0, 1.0]}\n"
    "    target.yaw: {min: 3.0, max: 3.3}\n"
    "    fixed: {min: 0.25, max: 0.25}\n";

app::Campaign randomCampaign(int count, int seed) {
  std::string text = kRandomCampaign;
  text.replace(text.find("COUNT"), 5, std::to_string(count));
  text.replace(text.find("SEED"), 4, std::to_string(seed));
  return parse(text);
}

TEST(CampaignPlan, RandomRunsFollowTheGridAndStayWithinTheirBounds) {
  const app::Campaign campaign = randomCampaign(40, 7);
  EXPECT_EQ(campaign.scenario, "/abs/s.yaml");
  ASSERT_EQ(campaign.size(), 42);
  std::set<std::string> distinct;
  for (int k = 2; k < campaign.size(); ++k) {
    const std::vector<std::string> overrides = app::runOverrides(campaign, k);
    ASSERT_EQ(overrides.size(), 3U);  // the grid's keys are not part of the random runs
    ASSERT_EQ(overrides[0].rfind("target.position=[", 0), 0U) << overrides[0];
    ASSERT_EQ(overrides[1].rfind("target.yaw=", 0), 0U) << overrides[1];
    EXPECT_EQ(overrides[2], "fixed=0.25");
    const std::vector<double> p = numbers(valueOf(overrides[0]));
    ASSERT_EQ(p.size(), 3U) << overrides[0];
    EXPECT_GE(p[0], 1.2);
    EXPECT_LE(p[0], 2.2);
    EXPECT_GE(p[1], -1.0);
    EXPECT_LE(p[1], 1.0);
    EXPECT_GE(p[2], 0.9);
    EXPECT_LE(p[2], 1.0);
    const double yaw = std::stod(valueOf(overrides[1]));
    EXPECT_GE(yaw, 3.0);
    EXPECT_LE(yaw, 3.3);
    distinct.insert(overrides[0]);
  }
  EXPECT_EQ(distinct.size(), 40U);
}

TEST(CampaignPlan, ListedRunsFollowTheRandomOnesInFileOrder) {
  const app::Campaign campaign = parse(
      "scenario: s.yaml\n"
      "set: [\"duration=3\"]\n"
      "grid: {a.b: [\"1\", \"2\"]}\n"
      "random: {count: 2, seed: 1, keys: {t.y: {min: 1, max: 2}}}\n"
      "runs:\n"
      "  - [\"target.position=[1.0, 0.0, 0.9]\", \"duration=20\"]\n"
      "  - []\n");
  ASSERT_EQ(campaign.size(), 6);
  EXPECT_EQ(app::runOverrides(campaign, 0), std::vector<std::string>{"a.b=1"});
  EXPECT_EQ(app::runOverrides(campaign, 2)[0].rfind("t.y=", 0), 0U);
  EXPECT_EQ(app::runOverrides(campaign, 4),
            (std::vector<std::string>{"target.position=[1.0, 0.0, 0.9]", "duration=20"}));
  EXPECT_TRUE(app::runOverrides(campaign, 5).empty());
  // The common overrides come first, so a run's own win.
  EXPECT_EQ(
      app::allOverrides(campaign, 4),
      (std::vector<std::string>{"duration=3", "target.position=[1.0, 0.0, 0.9]", "duration=20"}));
  const app::Campaign listed_only = parse("scenario: s.yaml\nruns: [[\"a=1\"], [\"a=2\"]]\n");
  ASSERT_EQ(listed_only.size(), 2);
  EXPECT_EQ(app::runOverrides(listed_only, 1), std::vector<std::string>{"a=2"});
}

// Every shard must compute the same overrides for run k without coordination: the draws depend
// on (seed, k) only, not on how many runs there are or which were computed before.
TEST(CampaignPlan, RandomDrawsArePureFunctionsOfSeedAndIndex) {
  const app::Campaign a = randomCampaign(40, 7);
  const app::Campaign b = randomCampaign(10, 7);
  for (int k = 11; k >= 2; --k) {  // backwards: no hidden state carried from run to run
    EXPECT_EQ(app::runOverrides(a, k), app::runOverrides(b, k)) << "run " << k;
    EXPECT_EQ(app::runOverrides(a, k), app::runOverrides(a, k)) << "run " << k;
  }
  const app::Campaign other_seed = randomCampaign(40, 8);
  int same = 0;
  for (int k = 2; k < 42; ++k) {
    same += app::runOverrides(a, k) == app::runOverrides(other_seed, k) ? 1 : 0;
  }
  EXPECT_EQ(same, 0);
}

// The documented recipe (docs/scenario.md), so that another implementation can reproduce a
// campaign: std::mt19937_64 seeded with seed * 1000003 + k, u = (x >> 11) 2^-53 per component,
// keys in file order, value = min + u (max - min), printed to 6 significant digits.
TEST(CampaignPlan, RandomDrawsFollowTheDocumentedRecipe) {
  const app::Campaign campaign = randomCampaign(5, 3);
  for (int k = 2; k < 7; ++k) {
    std::mt19937_64 engine(3ULL * 1000003ULL + static_cast<std::uint64_t>(k));
    const auto draw = [&](double min, double max) {
      return min + static_cast<double>(engine() >> 11) * 0x1.0p-53 * (max - min);
    };
    const double x = draw(1.2, 2.2);
    const double y = draw(-1.0, 1.0);
    const double z = draw(0.9, 1.0);
    const double yaw = draw(3.0, 3.3);
    const std::vector<std::string> overrides = app::runOverrides(campaign, k);
    const std::vector<double> p = numbers(valueOf(overrides[0]));
    ASSERT_EQ(p.size(), 3U);
    // 6 significant digits: a relative rounding of 5e-6 at most.
    EXPECT_NEAR(p[0], x, 1e-5 * std::abs(x)) << overrides[0];
    EXPECT_NEAR(p[1], y, 1e-5 * std::max(1.0, std::abs(y))) << overrides[0];
    EXPECT_NEAR(p[2], z, 1e-5 * std::abs(z)) << overrides[0];
    EXPECT_NEAR(std::stod(valueOf(overrides[1])), yaw, 1e-5 * yaw) << overrides[1];
  }
}

TEST(CampaignPlan, ShardsPartitionTheRunsExactlyOnce) {
  for (const int runs : {1, 7, 52, 1000}) {
    for (const int count : {1, 2, 3, 5, 8, 60, 1001}) {
      std::vector<int> seen(static_cast<std::size_t>(runs), 0);
      for (int i = 0; i < count; ++i) {
        for (const int k : app::shardIndices(runs, {i, count})) {
          ASSERT_GE(k, 0);
          ASSERT_LT(k, runs);
          EXPECT_EQ(k % count, i);
          ++seen[static_cast<std::size_t>(k)];
        }
      }
      for (int k = 0; k < runs; ++k) {
        ASSERT_EQ(seen[static_cast<std::size_t>(k)], 1)
            << "run " << k << " of " << runs << " in " << count << " shards";
      }
    }
  }
}

TEST(CampaignPlan, ShardOptionParsesIOfN) {
  EXPECT_EQ(app::parseShard("0/1").index, 0);
  EXPECT_EQ(app::parseShard("0/1").count, 1);
  EXPECT_EQ(app::parseShard("2/3").index, 2);
  EXPECT_EQ(app::parseShard("2/3").count, 3);
  EXPECT_EQ(app::parseShard("9/10").index, 9);
  for (const std::string bad : {"", "1", "1/", "/2", "2/2", "3/2", "-1/2", "1/0", "0/0", "a/b",
                                "1/2/3", " 1/2", "1/2 ", "+1/2", "1/99999999999"}) {
    try {
      static_cast<void>(app::parseShard(bad));
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find("--shard"), std::string::npos) << error.what();
    }
  }
}

// ---- bad campaign files ----

struct BadCampaign {
  const char* name;
  const char* text;
  const char* key;  // what the one-line error must name
};

class BadCampaignTest : public ::testing::TestWithParam<BadCampaign> {};

TEST_P(BadCampaignTest, IsOneLoadErrorNamingFileAndKey) {
  const BadCampaign& bad = GetParam();
  try {
    static_cast<void>(parse(bad.text));
    ADD_FAILURE() << "accepted:\n" << bad.text;
  } catch (const servowalk::config::LoadError& error) {
    const std::string message = error.what();
    EXPECT_EQ(message.rfind(std::string(kFile) + ": ", 0), 0U) << message;
    EXPECT_NE(message.find(bad.key), std::string::npos)
        << "does not name " << bad.key << ": " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

const BadCampaign kBadCampaigns[] = {
    {"UnknownKey", "scenario: s.yaml\ngrid: {a: [\"1\"]}\ngird: {a: [\"1\"]}\n", "gird"},
    {"UnknownRandomKeyField",
     "scenario: s.yaml\nrandom: {count: 2, seed: 1, keys: {t.y: {min: 1, max: 2, mean: 1}}}\n",
     "random.keys.t.y.mean"},
    {"MissingScenario", "grid: {a: [\"1\"]}\n", "scenario"},
    {"NoRuns", "scenario: s.yaml\nset: [\"a=1\"]\n", "grid"},
    {"EmptyGridList", "scenario: s.yaml\ngrid:\n  a.b: []\n", "grid.a.b"},
    {"GridValuesNotAList", "scenario: s.yaml\ngrid:\n  a.b: 3\n", "grid.a.b"},
    {"GridWithoutKeys", "scenario: s.yaml\ngrid: {}\n", "grid"},
    {"GridKeyWithEquals", "scenario: s.yaml\ngrid: {\"a=b\": [\"1\"]}\n", "a=b"},
    {"SetEntryWithoutEquals", "scenario: s.yaml\nset: [\"duration\"]\ngrid: {a: [\"1\"]}\n",
     "set[0]"},
    {"SetNotAList", "scenario: s.yaml\nset: \"duration=1\"\ngrid: {a: [\"1\"]}\n", "set"},
    {"RandomMinAboveMax",
     "scenario: s.yaml\nrandom: {count: 2, seed: 1, keys: {t.y: {min: 2, max: 1}}}\n",
     "random.keys.t.y.min"},
    {"RandomVectorMinAboveMax",
     "scenario: s.yaml\nrandom: {count: 2, seed: 1, keys: {t.p: {min: [0, 2], max: [1, 1]}}}\n",
     "random.keys.t.p.min"},
    {"RandomSizeMismatch",
     "scenario: s.yaml\nrandom: {count: 2, seed: 1, keys: {t.p: {min: [1, 2, 3], max: [2, 3]}}}\n",
     "random.keys.t.p.max"},
    {"RandomScalarAgainstVector",
     "scenario: s.yaml\nrandom: {count: 2, seed: 1, keys: {t.p: {min: 1, max: [2, 3]}}}\n",
     "random.keys.t.p.max"},
    {"RandomMissingMax", "scenario: s.yaml\nrandom: {count: 2, seed: 1, keys: {t.p: {min: 1}}}\n",
     "random.keys.t.p.max"},
    {"RandomCountTooLarge",
     "scenario: s.yaml\nrandom: {count: 100001, seed: 1, keys: {t.y: {min: 1, max: 2}}}\n",
     "random.count"},
    {"RandomCountNegative",
     "scenario: s.yaml\nrandom: {count: -1, seed: 1, keys: {t.y: {min: 1, max: 2}}}\n",
     "random.count"},
    {"RandomCountNotAnInteger",
     "scenario: s.yaml\nrandom: {count: 2.5, seed: 1, keys: {t.y: {min: 1, max: 2}}}\n",
     "random.count"},
    {"RandomWithoutRuns",
     "scenario: s.yaml\nrandom: {count: 0, seed: 1, keys: {t.y: {min: 1, max: 2}}}\n",
     "random.count"},
    {"RandomMissingSeed", "scenario: s.yaml\nrandom: {count: 2, keys: {t.y: {min: 1, max: 2}}}\n",
     "random.seed"},
    {"RandomWithoutKeys", "scenario: s.yaml\nrandom: {count: 2, seed: 1, keys: {}}\n",
     "random.keys"},
    {"RandomKeyNotAMap", "scenario: s.yaml\nrandom: {count: 2, seed: 1, keys: {t.y: [1, 2]}}\n",
     "random.keys.t.y"},
    {"RunNotAList", "scenario: s.yaml\nruns: [\"a=1\"]\n", "runs[0]"},
    {"RunEntryWithoutEquals", "scenario: s.yaml\nruns: [[\"a=1\", \"duration\"]]\n", "runs[0][1]"},
    {"RunsNotAList", "scenario: s.yaml\nruns: {a: 1}\n", "runs"},
    {"RunsEmpty", "scenario: s.yaml\nruns: []\n", "runs"},
    {"YamlSyntax", "scenario: s.yaml\ngrid: {a: [\"1\"\n", "line"},
};

INSTANTIATE_TEST_SUITE_P(Cases, BadCampaignTest, ::testing::ValuesIn(kBadCampaigns),
                         [](const ::testing::TestParamInfo<BadCampaign>& info) {
                           return std::string(info.param.name);
                         });

TEST(CampaignPlan, MissingCampaignFileIsALoadErrorNamingIt) {
  try {
    static_cast<void>(app::loadCampaign("/nonexistent/campaign.yaml"));
    ADD_FAILURE() << "loaded a missing file";
  } catch (const servowalk::config::LoadError& error) {
    EXPECT_EQ(std::string(error.what()).rfind("/nonexistent/campaign.yaml: ", 0), 0U)
        << error.what();
  }
}

// ---- summaries: the writer, and the campaign's reader of them ----

// Every shipped campaign plans, and each of its runs' scenarios loads with its overrides.
TEST(ShippedCampaigns, EveryRunsScenarioLoads) {
  for (const char* name :
       {"campaign_mission.yaml", "campaign_robustness.yaml", "campaign_robustness_images.yaml"}) {
    const app::Campaign campaign = app::loadCampaign(kSourceDir + "/scenarios/" + name);
    for (int k = 0; k < campaign.size(); ++k) {
      EXPECT_NO_THROW((void)app::loadScenario(campaign.scenario, app::allOverrides(campaign, k)))
          << name << " run " << k;
    }
  }
}

// The robustness campaign covers what it says: 100+ random placements 0.6–3.5 m away on every
// side (behind included), 0.75–1.1 m high, moving at up to 0.1 m/s, and still ones.
TEST(ShippedCampaigns, TheRobustnessCampaignPlacesTargetsAllAround) {
  const app::Campaign campaign =
      app::loadCampaign(kSourceDir + "/scenarios/campaign_robustness.yaml");
  EXPECT_GE(campaign.random_count, 100);
  int behind = 0;
  int still = 0;
  std::set<int> octants;
  for (int k = 0; k < campaign.size(); ++k) {
    const app::Scenario scenario =
        app::loadScenario(campaign.scenario, app::allOverrides(campaign, k));
    ASSERT_TRUE(scenario.visual);
    const app::Target& target = scenario.visual->target;
    const Eigen::Vector3d& p = target.X_world_target.p;
    const double range = p.head<2>().norm();
    const double bearing = std::atan2(p.y(), p.x());
    EXPECT_GE(range, 0.6 - 1e-9) << "run " << k;
    EXPECT_LE(range, 3.5 + 1e-9) << "run " << k;
    EXPECT_GE(p.z(), 0.75 - 1e-9) << "run " << k;
    EXPECT_LE(p.z(), 1.1 + 1e-9) << "run " << k;
    EXPECT_LE(target.velocity_world.norm(), 0.1) << "run " << k;
    behind += std::abs(bearing) > M_PI / 2.0 ? 1 : 0;
    still += target.velocity_world.norm() == 0.0 ? 1 : 0;
    octants.insert(static_cast<int>(std::floor((bearing + M_PI) / (M_PI / 4.0))) % 8);
  }
  EXPECT_GE(behind, 25);
  EXPECT_GE(still, 10);
  EXPECT_EQ(octants.size(), 8U);
}

TEST(JsonDocument, ReadsFieldsByKeyPath) {
  const app::JsonDocument json = app::JsonDocument::parse(
      " {\"success\": true, \"fell\": false, \"x\": -1.5e-3, \"big\": 2E+3, \"zero\": 0,\n"
      "  \"mission\": null, \"visual\": {\"a\": {\"b\": 2, \"c\": []}},\n"
      "  \"s\": \"q\\\"b\\\\\\u00e9\\ud83d\\ude00\\n\", \"list\": [1, [2, {}], \"x\", null]} \n",
      "run/summary.json");
  EXPECT_EQ(json.boolean("success"), true);
  EXPECT_EQ(json.boolean("fell"), false);
  EXPECT_EQ(json.number("x"), -1.5e-3);
  EXPECT_EQ(json.number("big"), 2000.0);
  EXPECT_EQ(json.number("zero"), 0.0);
  EXPECT_EQ(json.number("visual.a.b"), 2.0);
  EXPECT_EQ(json.string("s"), "q\"b\\\xc3\xa9\xf0\x9f\x98\x80\n");
  EXPECT_TRUE(json.has("mission"));
  EXPECT_FALSE(json.number("mission").has_value());
  EXPECT_FALSE(json.has("mission.steps"));  // through a null: absent, not an error
  EXPECT_FALSE(json.number("mission.steps").has_value());
  EXPECT_FALSE(json.has("absent"));
  EXPECT_FALSE(json.number("visual.a.absent").has_value());
  EXPECT_THROW(static_cast<void>(json.number("success")), app::JsonError);  // wrong type
  EXPECT_THROW(static_cast<void>(json.boolean("x")), app::JsonError);
  EXPECT_THROW(static_cast<void>(json.number("x.y")), app::JsonError);  // through a number
  EXPECT_THROW(static_cast<void>(json.number("list.a")), app::JsonError);
  try {
    static_cast<void>(json.number("visual.a.c"));
    ADD_FAILURE() << "read an array as a number";
  } catch (const app::JsonError& error) {
    EXPECT_EQ(std::string(error.what()).rfind("run/summary.json: visual.a.c: ", 0), 0U)
        << error.what();
  }
}

// The reader's contract with the writer, not a parser's corner cases (nlohmann's own tests cover
// those): strict JSON only, so no comments and no non-finite literals, and one line naming the
// file and the line when the text is refused.
TEST(JsonDocument, RefusesTextThatIsNotStrictJson) {
  const std::vector<std::string> bad = {
      "",
      "{",
      "{\"a\": 1,}",
      "{'a': 1}",
      "// comment\n{}",
      "{\"a\": 1 /* comment */}",
      "{\"a\": nan}",
      "{\"a\": -nan}",
      "{\"a\": inf}",
      "{\"a\": -inf}",
      "{\"a\": NaN}",
      "{\"a\": Infinity}",
      "{\"a\": 1e999}",
      "{\"a\": 1}{}",
  };
  for (const std::string& text : bad) {
    EXPECT_THROW(static_cast<void>(app::JsonDocument::parse(text, "x.json")), app::JsonError)
        << text;
  }
  try {
    static_cast<void>(app::JsonDocument::parse("{\n  \"a\": 1,\n  \"b\": nan\n}", "d/x.json"));
    ADD_FAILURE();
  } catch (const app::JsonError& error) {
    const std::string message = error.what();
    EXPECT_EQ(message.rfind("d/x.json: ", 0), 0U) << message;
    EXPECT_NE(message.find("line 3"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
  try {
    static_cast<void>(app::JsonDocument::loadFile("/nonexistent/summary.json"));
    ADD_FAILURE();
  } catch (const app::JsonError& error) {
    EXPECT_EQ(std::string(error.what()).rfind("/nonexistent/summary.json: ", 0), 0U)
        << error.what();
  }
}

// The oracle is the project's own writer: what writeSummaryJson prints, the reader reads back.
TEST(SummaryJson, ReadsBackWhatTheSummaryWriterWrites) {
  TempDir dir;
  app::RunSummary summary;
  summary.scenario = "scenarios/with \"quotes\".yaml";
  summary.success = true;
  summary.failures = {"a \"quoted\" failure", "another"};
  summary.sim_time_s = 2.5;
  summary.wall_time_s = 0.25;
  summary.realtime_factor = 10.0;
  summary.min_zmp_margin_m = 1.25e-7;
  summary.tasks = {{"posture", 0.5, std::nullopt}, {"right_hand", 0.01, 0.02}};
  summary.walk = app::WalkResult{};
  summary.walk->steps = 16;
  summary.visual = app::VisualResult{};
  summary.visual->hand_position_error_m = 1e-4;
  summary.visual->hand_orientation_error_rad = 3.5e-5;
  summary.visual->time_to_reach_s = 14.25;
  summary.mission = app::MissionResult{1.86, 12.0};
  const std::string path = (dir.path() / "summary.json").string();
  app::writeSummaryJson(summary, path);
  EXPECT_EQ(strictJsonProblems(path), "");
  const app::JsonDocument json = app::JsonDocument::loadFile(path);
  EXPECT_EQ(json.boolean("success"), true);
  EXPECT_EQ(json.boolean("fell"), false);
  EXPECT_EQ(json.string("scenario"), summary.scenario);
  EXPECT_EQ(json.number("sim_time_s"), 2.5);
  EXPECT_EQ(json.number("wall_time_s"), 0.25);
  EXPECT_EQ(json.number("realtime_factor"), 10.0);
  EXPECT_EQ(json.number("min_zmp_margin_m"), 1.25e-7);
  EXPECT_EQ(json.number("hand_position_error_m"), 1e-4);
  EXPECT_EQ(json.number("hand_orientation_error_rad"), 3.5e-5);
  EXPECT_FALSE(json.number("gaze_error_px").has_value());  // null
  EXPECT_TRUE(json.has("gaze_error_px"));
  EXPECT_EQ(json.number("mission.steps"), 16.0);
  EXPECT_EQ(json.number("mission.time_to_reach_s"), 14.25);
  EXPECT_EQ(json.number("mission.path_length_m"), 1.86);
  EXPECT_EQ(json.number("tasks.right_hand.orientation_rad"), 0.02);
  EXPECT_FALSE(json.has("tasks.posture.orientation_rad"));

  app::RunSummary standing;  // no visual tasks, no mission
  app::writeSummaryJson(standing, path);
  const app::JsonDocument plain = app::JsonDocument::loadFile(path);
  EXPECT_FALSE(plain.number("hand_position_error_m").has_value());
  EXPECT_FALSE(plain.number("mission.steps").has_value());
  EXPECT_EQ(plain.boolean("success"), false);
}

// A summary with every optional part present: a reach target, a walk with one segment, visual
// tasks with image statistics, a mission, an estimation.
app::RunSummary fullSummary() {
  app::RunSummary summary;
  summary.scenario = "s.yaml";
  summary.robot = "hrp4like";
  summary.mode = "position";
  summary.failures = {"a failure"};
  summary.min_zmp_margin_m = 0.03;
  summary.com_rms_error_m = 0.002;
  summary.tasks = {
      {"posture", 0.5, std::nullopt}, {"com", 0.001, std::nullopt}, {"right_hand", 0.01, 0.02}};
  summary.reach = {{2.0, 0.001, 0.002}};
  summary.walk = app::WalkResult{};
  summary.walk->segments.push_back({});
  summary.walk->foot_slip_m = {0.001, 0.002};
  summary.visual = app::VisualResult{};
  summary.visual->backend = "image";
  summary.visual->image = servowalk::perception::ImagePerceptionStats{};
  summary.mission = app::MissionResult{};
  summary.estimation = app::EstimationResult{};
  summary.model_error = app::ModelErrorResult{};
  return summary;
}

// The summary's keys at every level, in their order: scripts and tests read them by name
// (docs/scenario.md, Outputs).
TEST(SummaryJson, KeepsEveryKeyInItsOrder) {
  TempDir dir;
  const std::string path = (dir.path() / "summary.json").string();
  app::writeSummaryJson(fullSummary(), path);
  const auto json = nlohmann::ordered_json::parse(readTextFile(path));
  const auto keys = [](const nlohmann::ordered_json& object) {
    std::vector<std::string> out;
    for (const auto& item : object.items()) {
      out.push_back(item.key());
    }
    return out;
  };
  using Keys = std::vector<std::string>;
  EXPECT_EQ(keys(json), (Keys{"scenario",
                              "robot",
                              "mode",
                              "success",
                              "fell",
                              "diverged",
                              "failures",
                              "sim_time_s",
                              "wall_time_s",
                              "realtime_factor",
                              "control_ticks",
                              "tick_us",
                              "com_drift_m",
                              "min_zmp_margin_m",
                              "max_torque_ratio",
                              "max_joint_limit_violation_rad",
                              "qp_failures",
                              "com_rms_error_m",
                              "max_contact_force_step_n",
                              "contact_ramp_step_n",
                              "reach",
                              "walk",
                              "hand_position_error_m",
                              "hand_orientation_error_rad",
                              "gaze_error_px",
                              "visual",
                              "mission",
                              "estimation",
                              "model_error",
                              "tasks"}));
  EXPECT_EQ(keys(json.at("model_error")), (Keys{"mass_scale", "mass_noise", "seed", "com_offset_m",
                                                "model_mass_kg", "simulated_mass_kg"}));
  EXPECT_EQ(keys(json.at("estimation")),
            (Keys{"max_position_error_m", "rms_position_error_m", "max_orientation_error_rad",
                  "max_velocity_error_m_s"}));
  EXPECT_EQ(keys(json.at("tick_us")), (Keys{"median", "p99", "max"}));
  EXPECT_EQ(keys(json.at("reach").at(0)),
            (Keys{"time_s", "position_error_m", "orientation_error_rad"}));
  EXPECT_EQ(keys(json.at("walk")),
            (Keys{"steps", "mpc_failures", "reanchorings", "stabilizer_failures", "segments",
                  "max_foot_slip_m", "foot_slip_m", "final_com_offset_m"}));
  EXPECT_EQ(keys(json.at("walk").at("segments").at(0)),
            (Keys{"reference", "window_s", "measured", "mean_velocity", "error"}));
  EXPECT_EQ(keys(json.at("visual")),
            (Keys{"backend", "camera_width", "camera_height", "settling_time_s",
                  "max_hand_position_error_m", "max_hand_orientation_error_rad",
                  "max_gaze_error_px", "time_to_reach_s", "seen", "target_visible_at_start",
                  "visible_fraction", "target_lost_s", "lost_events", "captures", "image"}));
  EXPECT_EQ(
      keys(json.at("visual").at("image")),
      (Keys{"frames", "detections", "truth_visible", "compared", "mean_position_error_m",
            "max_position_error_m", "mean_orientation_error_rad", "max_orientation_error_rad",
            "mean_pixel_error_px", "max_pixel_error_px", "mean_frame_time_s", "max_frame_time_s"}));
  EXPECT_EQ(keys(json.at("mission")),
            (Keys{"steps", "time_to_reach_s", "path_length_m", "walking_time_s", "search_turn_rad",
                  "search_scan_rad"}));
  EXPECT_EQ(keys(json.at("tasks")), (Keys{"posture", "com", "right_hand"}));
  EXPECT_EQ(keys(json.at("tasks").at("posture")), (Keys{"error_rad"}));
  EXPECT_EQ(keys(json.at("tasks").at("com")), (Keys{"position_m"}));
  EXPECT_EQ(keys(json.at("tasks").at("right_hand")), (Keys{"position_m", "orientation_rad"}));
  EXPECT_EQ(json.at("failures"), nlohmann::ordered_json::array({"a failure"}));
  EXPECT_TRUE(json.at("walk").at("segments").at(0).at("reference").is_array());
  EXPECT_EQ(json.at("walk").at("segments").at(0).at("window_s").size(), 2U);
  EXPECT_TRUE(json.at("walk").at("steps").is_number_integer());
  EXPECT_TRUE(
      json.at("visual").at("image").at("mean_position_error_m").is_null());  // nothing compared
}

// NaN, +inf and -inf in every kind of place a double goes: each is written as null, the
// finite values beside them stay numbers, and the file is strict JSON to Python and jq.
TEST(SummaryJson, NonFiniteFiguresAreWrittenAsNull) {
  const double nan = std::nan("");
  const double inf = INFINITY;
  app::RunSummary summary = fullSummary();
  summary.sim_time_s = nan;
  summary.wall_time_s = inf;
  summary.realtime_factor = -inf;
  summary.tick_us.max = inf;
  summary.com_drift_m = -nan;
  summary.min_zmp_margin_m = -inf;
  summary.max_torque_ratio = nan;
  summary.com_rms_error_m = inf;
  summary.tasks[0].error = nan;
  summary.tasks[2].orientation_error = -inf;
  summary.reach[0].position_error_m = nan;
  summary.walk->segments[0].mean_velocity = {0.1, nan, 0.0};
  summary.walk->foot_slip_m = {0.01, nan, inf};
  summary.walk->final_com_offset_m = -inf;
  summary.visual->hand_position_error_m = nan;
  summary.visual->gaze_error_px = inf;
  summary.visual->settling_time_s = nan;
  summary.visual->max_hand_position_error_m = -inf;
  summary.visual->max_gaze_error_px = nan;
  summary.visual->visible_fraction = nan;
  summary.visual->image->compared = 2;
  summary.visual->image->sum_position_error_m = nan;
  summary.visual->image->max_pixel_error_px = inf;
  summary.mission->path_length_m = nan;
  TempDir dir;
  const std::string path = (dir.path() / "summary.json").string();
  app::writeSummaryJson(summary, path);
  EXPECT_EQ(strictJsonProblems(path), "") << readTextFile(path);

  const auto json = nlohmann::json::parse(readTextFile(path));
  for (const char* pointer : {"/sim_time_s",
                              "/wall_time_s",
                              "/realtime_factor",
                              "/tick_us/max",
                              "/com_drift_m",
                              "/min_zmp_margin_m",
                              "/max_torque_ratio",
                              "/com_rms_error_m",
                              "/tasks/posture/error_rad",
                              "/tasks/right_hand/orientation_rad",
                              "/reach/0/position_error_m",
                              "/walk/segments/0/mean_velocity/1",
                              "/walk/segments/0/error/1",
                              "/walk/foot_slip_m/1",
                              "/walk/foot_slip_m/2",
                              "/walk/final_com_offset_m",
                              "/hand_position_error_m",
                              "/gaze_error_px",
                              "/visual/max_hand_position_error_m",
                              "/visual/max_gaze_error_px",
                              "/visual/settling_time_s",
                              "/visual/visible_fraction",
                              "/visual/image/mean_position_error_m",
                              "/visual/image/max_pixel_error_px",
                              "/mission/path_length_m"}) {
    const nlohmann::json::json_pointer at(pointer);
    ASSERT_TRUE(json.contains(at)) << pointer;
    EXPECT_TRUE(json.at(at).is_null()) << pointer << " is " << json.at(at);
  }
  EXPECT_EQ(json.at("/walk/foot_slip_m/0"_json_pointer), 0.01);
  EXPECT_EQ(json.at("/walk/segments/0/mean_velocity/0"_json_pointer), 0.1);
  EXPECT_EQ(json.at("/tasks/right_hand/position_m"_json_pointer), 0.01);
  EXPECT_EQ(json.at("/tick_us/p99"_json_pointer), 0.0);

  // The campaign's reader sees those nulls as absent figures.
  const app::JsonDocument read = app::JsonDocument::loadFile(path);
  EXPECT_TRUE(read.has("sim_time_s"));
  EXPECT_FALSE(read.number("sim_time_s").has_value());
  EXPECT_FALSE(read.number("hand_position_error_m").has_value());
  EXPECT_FALSE(read.number("mission.path_length_m").has_value());
}

// The bits of a double, to compare two without == (which equates 0 and -0).
std::uint64_t bitsOf(double value) {
  return std::bit_cast<std::uint64_t>(value);
}

// Doubles that a 9- or 15-digit printf would not keep (thirds, neighbours of 1, the smallest
// subnormal, the largest double, 2^53 + 2) and seeded random bit patterns over every exponent:
// the campaign's reader and Python both read back the very double the writer was given.
TEST(SummaryJson, DoublesReadBackBitForBit) {
  std::vector<double> values = {0.1,
                                1.0 / 3.0,
                                -2.0 / 3.0 * 1e-300,
                                std::nextafter(1.0, 2.0),
                                std::nextafter(1.0, 0.0),
                                0.30000000000000004,
                                5e-324,
                                std::numeric_limits<double>::min(),
                                std::numeric_limits<double>::max(),
                                -std::numeric_limits<double>::max(),
                                9007199254740994.0,
                                123456789.12345679,
                                1e21,
                                1e-7,
                                -0.0,
                                0.0};
  constexpr std::uint64_t kSeed = 20240611;
  std::mt19937_64 engine(kSeed);
  while (values.size() < 216) {
    const double value = std::bit_cast<double>(engine());
    if (std::isfinite(value)) {
      values.push_back(value);
    }
  }
  TempDir dir;
  const std::string path = (dir.path() / "summary.json").string();
  app::RunSummary summary = fullSummary();
  summary.walk->foot_slip_m = values;
  for (const double value : values) {
    summary.sim_time_s = value;
    summary.visual->hand_position_error_m = value;
    summary.mission->path_length_m = value;
    app::writeSummaryJson(summary, path);
    const app::JsonDocument json = app::JsonDocument::loadFile(path);
    for (const char* key : {"sim_time_s", "hand_position_error_m", "mission.path_length_m"}) {
      const std::optional<double> read = json.number(key);
      ASSERT_TRUE(read.has_value()) << key;
      EXPECT_EQ(bitsOf(*read), bitsOf(value)) << key << ": wrote " << std::hexfloat << value
                                              << ", read " << *read << " (seed " << kSeed << ")";
    }
  }
  // Python prints each double of the list with repr (the shortest text that is that double);
  // strtod, correctly rounded, turns it back into the double Python holds.
  const std::string command =
      "/usr/bin/python3 -c 'import json, sys; "
      "[print(repr(x)) for x in json.load(open(sys.argv[1]))[\"walk\"][\"foot_slip_m\"]]' '" +
      path + "' > '" + (dir.path() / "python.txt").string() + "'";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  std::stringstream lines(readTextFile(dir.path() / "python.txt"));
  std::size_t i = 0;
  for (std::string line; std::getline(lines, line); ++i) {
    ASSERT_LT(i, values.size());
    EXPECT_EQ(bitsOf(std::strtod(line.c_str(), nullptr)), bitsOf(values[i]))
        << "value " << i << ": wrote " << std::hexfloat << values[i] << ", Python read " << line
        << " (seed " << kSeed << ")";
  }
  EXPECT_EQ(i, values.size());
}

TEST(CampaignTable, CsvRoundTripsQuotedFields) {
  const std::string field = "a=\"x, y\";b=[1, 2]";
  EXPECT_EQ(app::csvQuoted(field), "\"a=\"\"x, y\"\";b=[1, 2]\"");
  const auto records = app::parseCsv("i,o,e\r\n0," + app::csvQuoted(field) + ",\n1,\"l1\nl2\",3");
  ASSERT_EQ(records.size(), 3U);
  EXPECT_EQ(records[0], (std::vector<std::string>{"i", "o", "e"}));
  EXPECT_EQ(records[1], (std::vector<std::string>{"0", field, ""}));
  EXPECT_EQ(records[2], (std::vector<std::string>{"1", "l1\nl2", "3"}));
  EXPECT_THROW(static_cast<void>(app::parseCsv("a,\"b\n")), std::invalid_argument);
  EXPECT_THROW(static_cast<void>(app::parseCsv("a,\"b\"c\n")), std::invalid_argument);
}

// ---- the runner on a stand-in binary: exit codes 0 and 1, a crash, null fields ----

// A shell script standing in for `servowalk run`: it writes a summary.json as the real one
// would and exits by the run's duration override: 1 s succeeds, 2 s fails, 3 s dies by SIGKILL
// before writing anything; 4 s and 5 s succeed but write a summary that is not strict JSON (a
// `nan` literal) or has a field of the wrong type.
const char* const kFakeRun = R"(#!/bin/sh
out=""
duration=""
progress=""
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out="$2"; shift 2 ;;
    --set)
      case "$2" in
        duration=*) duration="${2#duration=}" ;;
        outputs.progress=false) progress=off ;;
      esac
      shift 2 ;;
    *) shift ;;
  esac
done
echo "fake run $duration progress $progress"
echo "fake stderr" >&2
[ "$duration" = 3 ] && kill -KILL $$
if [ "$duration" = 4 ]; then
  printf '{"success": true,\n "sim_time_s": nan}\n' > "$out/summary.json"
  exit 0
fi
if [ "$duration" = 5 ]; then
  printf '{"success": "yes", "sim_time_s": 5}\n' > "$out/summary.json"
  exit 0
fi
success=true
[ "$duration" = 2 ] && success=false
cat > "$out/summary.json" <<EOF
{"success": $success, "fell": false, "hand_position_error_m": null,
 "hand_orientation_error_rad": 0.25, "gaze_error_px": 1.5,
 "sim_time_s": $duration, "wall_time_s": 0.5, "realtime_factor": 2,
 "mission": {"steps": 3, "time_to_reach_s": null, "path_length_m": 1.75}}
EOF
[ "$success" = true ] || exit 1
exit 0
)";

TEST(CampaignRunner, RecordsExitCodesCrashesAndSummaryFields) {
  TempDir dir;
  const fs::path fake = dir.path() / "fake_servowalk";
  writeTextFile(fake, kFakeRun);
  ASSERT_EQ(chmod(fake.c_str(), 0755), 0);
  const app::Campaign campaign =
      parse("scenario: " + kStand + "\ngrid:\n  duration: [\"1\", \"2\", \"3\", \"1\"]\n");
  app::CampaignOptions options;
  options.out_dir = (dir.path() / "out").string();
  options.shard = {0, 1};
  options.jobs = 3;
  options.self.executable = fake.string();
  std::ostringstream progress;
  EXPECT_EQ(app::runCampaignShard(campaign, options, progress), 1) << progress.str();
  const std::string lines = progress.str();
  EXPECT_NE(lines.find("campaign: 4/4 done, index "), std::string::npos) << lines;
  EXPECT_NE(lines.find("index 2 exit -1 (signal 9"), std::string::npos) << lines;
  EXPECT_EQ(readTextFile(dir.path() / "out/runs/0/stdout.txt"), "fake run 1 progress off\n");
  EXPECT_EQ(readTextFile(dir.path() / "out/runs/0/stderr.txt"), "fake stderr\n");

  const auto rows = app::parseCsv(readTextFile(dir.path() / "out/table-0-of-1.csv"));
  ASSERT_EQ(rows.size(), 5U);
  const std::vector<std::string> success = {
      "0", "duration=1", "0", "true", "false", "", "0.25", "1.5", "3", "", "1.75", "1", "0.5", "2"};
  EXPECT_EQ(rows[1], success);
  EXPECT_EQ(rows[2][2], "1");
  EXPECT_EQ(rows[2][3], "false");
  const std::vector<std::string> crashed = {"2", "duration=3", "-1", "", "", "", "",
                                            "",  "",           "",   "", "", "", ""};
  EXPECT_EQ(rows[3], crashed);
  EXPECT_EQ(rows[4][0], "3");
  EXPECT_EQ(rows[4][2], "0");

  const fs::path summary_path = dir.path() / "out/summary-0-of-1.json";
  EXPECT_EQ(strictJsonProblems(summary_path), "");
  const app::JsonDocument summary = app::JsonDocument::loadFile(summary_path.string());
  EXPECT_EQ(summary.string("campaign"), kFile);
  EXPECT_EQ(summary.string("scenario"), kStand);
  EXPECT_EQ(summary.number("runs"), 4.0);
  EXPECT_EQ(summary.number("successes"), 2.0);
  EXPECT_EQ(summary.number("success_rate"), 0.5);
  EXPECT_EQ(summary.number("shard"), 0.0);
  EXPECT_EQ(summary.number("shards"), 1.0);
  EXPECT_EQ(summary.number("jobs"), 3.0);
  EXPECT_GT(summary.number("wall_time_s").value_or(0.0), 0.0);
  EXPECT_EQ(nlohmann::json::parse(readTextFile(summary_path))["failures"],
            nlohmann::json::array({1, 2}));
}

// A run's summary that the strict reader refuses leaves the run's figures empty in its row and
// is one progress line naming the file; the run's exit code still counts.
TEST(CampaignRunner, ASummaryThatIsNotStrictJsonLeavesItsFieldsEmpty) {
  TempDir dir;
  const fs::path fake = dir.path() / "fake_servowalk";
  writeTextFile(fake, kFakeRun);
  ASSERT_EQ(chmod(fake.c_str(), 0755), 0);
  const app::Campaign campaign =
      parse("scenario: " + kStand + "\ngrid:\n  duration: [\"4\", \"5\", \"1\"]\n");
  app::CampaignOptions options;
  options.out_dir = (dir.path() / "out").string();
  options.jobs = 1;
  options.self.executable = fake.string();
  std::ostringstream progress;
  EXPECT_EQ(app::runCampaignShard(campaign, options, progress), 0) << progress.str();
  const auto rows = app::parseCsv(readTextFile(dir.path() / "out/table-0-of-1.csv"));
  ASSERT_EQ(rows.size(), 4U);
  const std::vector<std::string> unread = {"", "", "", "", "", "", "", "", "", "", ""};
  for (int k : {0, 1}) {
    const auto& row = rows[static_cast<std::size_t>(k) + 1];
    ASSERT_EQ(row.size(), 14U);
    EXPECT_EQ(row[2], "0") << "run " << k;
    EXPECT_EQ(std::vector<std::string>(row.begin() + 3, row.end()), unread) << "run " << k;
  }
  EXPECT_EQ(rows[3][3], "true");  // a strict summary beside them is read as before

  const std::string lines = progress.str();
  const std::string first = (dir.path() / "out/runs/0/summary.json").string();
  const std::size_t at = lines.find("campaign: index 0: " + first + ": ");
  ASSERT_NE(at, std::string::npos) << lines;
  const std::string line = lines.substr(at, lines.find('\n', at) - at);
  EXPECT_NE(line.find("line 2"), std::string::npos) << line;
  EXPECT_NE(lines.find("campaign: index 1: " + (dir.path() / "out/runs/1/summary.json").string() +
                       ": success: is string"),
            std::string::npos)
      << lines;
}

TEST(CampaignRunner, ABadOverrideStopsTheCampaignBeforeAnyRun) {
  TempDir dir;
  const app::Campaign campaign =
      parse("scenario: " + kStand + "\ngrid:\n  duration: [\"1\", \"-4\"]\n");
  app::CampaignOptions options;
  options.out_dir = (dir.path() / "out").string();
  options.self.executable = "/nonexistent/servowalk";
  std::ostringstream progress;
  try {
    static_cast<void>(app::runCampaignShard(campaign, options, progress));
    ADD_FAILURE() << "ran a campaign with a bad override";
  } catch (const servowalk::config::LoadError& error) {
    const std::string message = error.what();
    EXPECT_EQ(message.rfind(std::string(kFile) + ": run 1: ", 0), 0U) << message;
    EXPECT_NE(message.find("duration"), std::string::npos) << message;
  }
  EXPECT_FALSE(fs::exists(dir.path() / "out"));
}

// ---- one campaign through the binary ----

struct Outcome {
  int exit_code = -1;
  std::string stdout_text;
  std::string stderr_text;
};

Outcome runBinary(const fs::path& dir, const std::string& arguments) {
  const std::string command = std::string("'") + SERVOWALK_BINARY + "' campaign " + arguments +
                              " > '" + (dir / "stdout").string() + "' 2> '" +
                              (dir / "stderr").string() + "'";
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, readTextFile(dir / "stdout"),
          readTextFile(dir / "stderr")};
}

void expectOneLine(const Outcome& outcome, const std::string& start, const std::string& names) {
  EXPECT_EQ(outcome.exit_code, 2) << outcome.stdout_text << outcome.stderr_text;
  const std::string& line = outcome.stderr_text;
  ASSERT_FALSE(line.empty());
  EXPECT_EQ(line.find('\n'), line.size() - 1) << "not one line: " << line;
  EXPECT_EQ(line.rfind(start, 0), 0U) << "does not start with " << start << ": " << line;
  EXPECT_NE(line.find(names), std::string::npos) << "does not name " << names << ": " << line;
}

// Four half-second stands, two of which fail a criterion no stand meets (ZMP 1 m inside the
// soles), run as two shards of two processes each, then merged.
TEST(CampaignCli, TwoShardsMergeIntoOneTableAndSuccessRate) {
  TempDir dir;
  const fs::path campaign = dir.path() / "stand_campaign.yaml";
  writeTextFile(campaign,
                "scenario: " + kStand +
                    "\nset: [\"duration=0.5\", \"outputs.log=false\", "
                    "\"outputs.scene=false\"]\ngrid:\n  controller.posture.weight: [\"0.1\", "
                    "\"10\"]\n  criteria.min_zmp_margin: [\"0.0\", \"1.0\"]\n");
  const std::string out = (dir.path() / "out").string();
  const std::string base = "'" + campaign.string() + "' --out '" + out + "'";

  const Outcome first = runBinary(dir.path(), base + " --shard 0/2 --jobs 2");
  EXPECT_EQ(first.exit_code, 0) << first.stdout_text << first.stderr_text;
  EXPECT_NE(first.stdout_text.find("campaign: 2/2 done, index "), std::string::npos)
      << first.stdout_text;

  // A merge before every shard has run names the missing table.
  expectOneLine(runBinary(dir.path(), base + " --merge"), out + "/table-1-of-2.csv", "missing");

  const Outcome second = runBinary(dir.path(), base + " --shard 1/2 --jobs 2");
  EXPECT_EQ(second.exit_code, 1) << second.stdout_text << second.stderr_text;

  const Outcome merged = runBinary(dir.path(), base + " --merge");
  ASSERT_EQ(merged.exit_code, 0) << merged.stdout_text << merged.stderr_text;
  const auto rows = app::parseCsv(readTextFile(dir.path() / "out/table.csv"));
  ASSERT_EQ(rows.size(), 5U);
  const std::string table = readTextFile(dir.path() / "out/table.csv");
  EXPECT_EQ(table.substr(0, table.find('\n')), app::kCampaignTableHeader);
  const std::vector<std::string> overrides = {
      "controller.posture.weight=0.1;criteria.min_zmp_margin=0.0",
      "controller.posture.weight=0.1;criteria.min_zmp_margin=1.0",
      "controller.posture.weight=10;criteria.min_zmp_margin=0.0",
      "controller.posture.weight=10;criteria.min_zmp_margin=1.0"};
  for (int k = 0; k < 4; ++k) {
    const auto& row = rows[static_cast<std::size_t>(k) + 1];
    ASSERT_EQ(row.size(), 14U);
    EXPECT_EQ(row[0], std::to_string(k));
    EXPECT_EQ(row[1], overrides[static_cast<std::size_t>(k)]);
    EXPECT_EQ(row[2], k % 2 == 0 ? "0" : "1") << "run " << k;
    EXPECT_EQ(row[3], k % 2 == 0 ? "true" : "false") << "run " << k;
    EXPECT_EQ(row[4], "false");
    EXPECT_EQ(row[5], "");  // no visual task, no mission: empty fields
    EXPECT_EQ(row[8], "");
    EXPECT_NEAR(std::stod(row[11]), 0.5, 1e-9);
    EXPECT_GT(std::stod(row[12]), 0.0);
    EXPECT_TRUE(fs::exists(dir.path() / "out/runs" / std::to_string(k) / "summary.json"));
    EXPECT_FALSE(fs::exists(dir.path() / "out/runs" / std::to_string(k) / "log.csv"));
  }
  for (const char* name : {"summary.json", "summary-0-of-2.json", "summary-1-of-2.json",
                           "runs/0/summary.json", "runs/1/summary.json"}) {
    EXPECT_EQ(strictJsonProblems(dir.path() / "out" / name), "") << name;
  }
  const app::JsonDocument summary =
      app::JsonDocument::loadFile((dir.path() / "out/summary.json").string());
  EXPECT_EQ(summary.string("campaign"), campaign.string());
  EXPECT_EQ(summary.number("runs"), 4.0);
  EXPECT_EQ(summary.number("successes"), 2.0);
  EXPECT_EQ(summary.number("success_rate"), 0.5);
  EXPECT_EQ(summary.number("shards"), 2.0);
  EXPECT_EQ(summary.number("exit_codes.0"), 2.0);
  EXPECT_EQ(summary.number("exit_codes.1"), 2.0);
  EXPECT_EQ(nlohmann::json::parse(readTextFile(dir.path() / "out/summary.json"))["failures"],
            nlohmann::json::array({1, 3}));

  // Tables that do not add up: of another shard count, or of another campaign.
  writeTextFile(dir.path() / "out/table-0-of-3.csv", std::string(app::kCampaignTableHeader) + "\n");
  expectOneLine(runBinary(dir.path(), base + " --merge"), out, "shard counts (2, 3)");
  fs::remove(dir.path() / "out/table-0-of-3.csv");
  const fs::path second_table = dir.path() / "out/table-1-of-2.csv";
  std::string text = readTextFile(second_table);
  text.replace(text.find("weight=10"), 9, "weight=11");
  writeTextFile(second_table, text);
  expectOneLine(runBinary(dir.path(), base + " --merge"), second_table.string(), "overrides");
}

// Two runs of the shipped robustness campaign, a still target just in front and a random one,
// succeed end to end.
TEST(CampaignCli, TheRobustnessCampaignsRunsSucceed) {
  TempDir dir;
  const Outcome outcome =
      runBinary(dir.path(), "'" + kSourceDir + "/scenarios/campaign_robustness.yaml' --out '" +
                                (dir.path() / "out").string() + "' --shard 0/56 --jobs 2");
  EXPECT_EQ(outcome.exit_code, 0) << outcome.stdout_text << outcome.stderr_text;
  EXPECT_NE(outcome.stdout_text.find("2 of 2 runs succeeded"), std::string::npos)
      << outcome.stdout_text;
}

TEST(CampaignCli, BadInputIsOneLineAndExitTwo) {
  TempDir dir;
  const fs::path campaign = dir.path() / "bad.yaml";
  writeTextFile(campaign, "scenario: " + kStand + "\ngrid:\n  duration: [\"0.5\"]\nrandon: 1\n");
  expectOneLine(runBinary(dir.path(), "'" + campaign.string() + "'"), campaign.string(), "randon");

  writeTextFile(campaign, "scenario: " + kStand + "\ngrid:\n  controller.postur.weight: [\"1\"]\n");
  const std::string out = (dir.path() / "out").string();
  expectOneLine(runBinary(dir.path(), "'" + campaign.string() + "' --out '" + out + "'"),
                campaign.string() + ": run 0: ", "controller.postur");
  EXPECT_FALSE(fs::exists(out));

  writeTextFile(campaign, "scenario: " + kStand + "\ngrid:\n  duration: [\"0.5\"]\n");
  expectOneLine(runBinary(dir.path(), "'" + campaign.string() + "' --shard 2/2"),
                "servowalk campaign: --shard", "2/2");
  expectOneLine(runBinary(dir.path(), "'" + campaign.string() + "' --jobs 0"),
                "servowalk campaign: --jobs", "0");
  expectOneLine(runBinary(dir.path(), "'" + (dir.path() / "missing.yaml").string() + "'"),
                (dir.path() / "missing.yaml").string(), "cannot open");
  writeTextFile(campaign, "scenario: absent.yaml\ngrid:\n  duration: [\"0.5\"]\n");
  expectOneLine(runBinary(dir.path(), "'" + campaign.string() + "'"),
                campaign.string() + ": scenario: ", "absent.yaml");
}

}  // namespace
