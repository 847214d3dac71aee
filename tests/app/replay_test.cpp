// The replay page's inputs: log.csv read back, the footsteps found in it, base64.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "scratch_directory.hpp"
#include "servowalk/app/log_table.hpp"
#include "servowalk/app/replay_footsteps.hpp"
#include "servowalk/app/replay_scene.hpp"
#include "servowalk/config/load_error.hpp"

namespace servowalk::app {
namespace {

using testing::ScratchDirectory;
using testing::writeTextFile;

TEST(LogTable, ReadsColumnsInOrderWithEmptyFieldsAsNaN) {
  const ScratchDirectory dir("replay_test", "read");
  writeTextFile(dir.path() / "log.csv", "time,a,b\n0,1.5,\n0.005,-2e-3,7\n");
  const LogTable log = readLogTable(dir.path() / "log.csv");
  EXPECT_EQ(log.names, (std::vector<std::string>{"time", "a", "b"}));
  EXPECT_EQ(log.rows(), 2U);
  EXPECT_EQ(log.column("a"), (std::vector<double>{1.5, -2e-3}));
  EXPECT_TRUE(std::isnan(log.column("b")[0]));
  EXPECT_EQ(log.column("b")[1], 7.0);
}

// The message of the LoadError `read` throws.
template <typename F>
std::string loadErrorOf(F read) {
  try {
    read();
  } catch (const config::LoadError& error) {
    return error.what();
  }
  return "no error";
}

TEST(LogTable, BadFilesAreOneLineNamingTheFileAndTheLine) {
  const ScratchDirectory dir("replay_test", "bad");
  const auto path = dir.path() / "log.csv";
  const auto message = [&](const std::string& text) {
    writeTextFile(path, text);
    return loadErrorOf([&] { (void)readLogTable(path); });
  };
  EXPECT_EQ(message("time,a\n0,1\n0.005\n"),
            path.string() + ": line 3: 1 fields, the header has 2");
  EXPECT_EQ(message("time,a\n0,x1\n"),
            path.string() + ": line 2: 'x1' in column a is not a number");
  EXPECT_EQ(message("time,a,a\n"), path.string() + ": line 1: column a twice");
  EXPECT_NE(loadErrorOf([&] { (void)readLogTable(dir.path() / "absent.csv"); }).find("absent.csv"),
            std::string::npos);
  writeTextFile(path, "time\n0\n");
  EXPECT_EQ(loadErrorOf([&] { (void)readLogTable(path).column("left_fz"); }),
            path.string() + ": left_fz: no such column");
}

// A log of two stances of the left foot and one of the right, at 0.1 s per tick.
LogTable walkLog() {
  LogTable log;
  log.columns["time"] = {0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
  log.columns["qp_left_fz"] = {300, 200, 0, 0, 0.5, 250, 300};
  log.columns["qp_right_fz"] = {0, 100, 300, 300, 300, 0, 0};
  log.columns["left_foot_ref_x"] = {0, 0, 0.1, 0.2, 0.3, 0.3, 0.3};
  log.columns["left_foot_ref_y"] = {0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1};
  log.columns["left_foot_ref_yaw"] = {0, 0, 0, 0, 0.2, 0.2, 0.2};
  log.columns["right_foot_ref_x"] = {0, 0, 0.15, 0.15, 0.15, 0.15, 0.15};
  log.columns["right_foot_ref_y"] = {-0.1, -0.1, -0.1, -0.1, -0.1, -0.1, -0.1};
  log.columns["right_foot_ref_yaw"] = {0, 0, -0.1, -0.1, -0.1, -0.1, -0.1};
  for (const auto& [name, values] : log.columns) {
    log.names.push_back(name);
  }
  return log;
}

TEST(Footsteps, ARunOfPlannedContactIsAFootstepAtItsMiddleTick) {
  std::array<std::vector<Eigen::Vector3d>, 2> soles;
  for (int tick = 0; tick < 7; ++tick) {
    soles[0].emplace_back(tick, 1.0, 0.0);
    soles[1].emplace_back(-tick, -1.0, 0.0);
  }
  const std::vector<Footstep> steps = findFootsteps(walkLog(), soles);
  ASSERT_EQ(steps.size(), 3U);
  // In the order they start: left (ticks 0-1), right (1-4), left (5-6); 0.5 N is no contact.
  EXPECT_EQ(steps[0].side, 0);
  EXPECT_EQ(steps[1].side, 1);
  EXPECT_EQ(steps[2].side, 0);
  EXPECT_DOUBLE_EQ(steps[1].start_s, 0.1);
  EXPECT_DOUBLE_EQ(steps[1].end_s, 0.4);
  EXPECT_DOUBLE_EQ(steps[2].start_s, 0.5);
  EXPECT_DOUBLE_EQ(steps[2].end_s, 0.6);
  EXPECT_EQ(steps[1].planned, Eigen::Vector3d(0.15, -0.1, -0.1));
  EXPECT_EQ(steps[1].actual, Eigen::Vector3d(-2, -1, 0));  // tick (1 + 4) / 2
  EXPECT_EQ(steps[2].planned, Eigen::Vector3d(0.3, 0.1, 0.2));
  EXPECT_EQ(steps[2].actual, Eigen::Vector3d(5, 1, 0));
}

TEST(Footsteps, ALogWithoutTheFootReferencesYawIsAnError) {
  LogTable log = walkLog();
  log.path = "out/log.csv";
  log.columns.erase("right_foot_ref_yaw");
  const std::array<std::vector<Eigen::Vector3d>, 2> soles{
      std::vector<Eigen::Vector3d>(7, Eigen::Vector3d::Zero()),
      std::vector<Eigen::Vector3d>(7, Eigen::Vector3d::Zero())};
  EXPECT_EQ(loadErrorOf([&] { (void)findFootsteps(log, soles); }),
            "out/log.csv: right_foot_ref_yaw: no such column");
}

TEST(Base64, Rfc4648TestVectors) {
  const auto encode = [](const std::string& text) {
    return base64(reinterpret_cast<const unsigned char*>(text.data()), text.size());
  };
  EXPECT_EQ(encode(""), "");
  EXPECT_EQ(encode("f"), "Zg==");
  EXPECT_EQ(encode("fo"), "Zm8=");
  EXPECT_EQ(encode("foo"), "Zm9v");
  EXPECT_EQ(encode("foob"), "Zm9vYg==");
  EXPECT_EQ(encode("fooba"), "Zm9vYmE=");
  EXPECT_EQ(encode("foobar"), "Zm9vYmFy");
  const unsigned char high[] = {0xff, 0xfe, 0x00};
  EXPECT_EQ(base64(high, 3), "//4A");
}

}  // namespace
}  // namespace servowalk::app
