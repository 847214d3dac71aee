// The command line end to end: the built `servowalk` binary run on shipped scenarios and on bad
// inputs made from the shipped biped12 by one targeted edit each.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "mesh_fixtures.hpp"
#include "scratch_directory.hpp"
#include "servowalk/app/log_table.hpp"
#include "strict_json.hpp"

namespace {

namespace fs = std::filesystem;

const std::string kSourceDir = SERVOWALK_SOURCE_DIR;

using servowalk::testing::readTextFile;
using servowalk::testing::strictJsonProblems;
using servowalk::testing::writeTextFile;

// A number field of summary.json; NaN when absent.
double jsonNumber(const std::string& json, const std::string& key) {
  std::smatch match;
  const std::regex pattern("\"" + key + "\": ([-0-9.eE+]+)");
  return std::regex_search(json, match, pattern) ? std::stod(match[1]) : std::nan("");
}

bool jsonTrue(const std::string& json, const std::string& key) {
  return json.find("\"" + key + "\": true") != std::string::npos;
}

struct Outcome {
  int exit_code = -1;
  std::string stdout_text;
  std::string stderr_text;
};

class CliTest : public ::testing::Test {
 protected:
  CliTest()
      : scratch_("servowalk_cli_test",
                 ::testing::UnitTest::GetInstance()->current_test_info()->name()),
        dir_(scratch_.path()) {}

  Outcome run(const std::string& arguments) const {
    const std::string command = std::string("'") + SERVOWALK_BINARY + "' run " + arguments +
                                " --out '" + (dir_ / "out").string() + "' > '" +
                                (dir_ / "stdout").string() + "' 2> '" + (dir_ / "stderr").string() +
                                "'";
    const int status = std::system(command.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, readTextFile(dir_ / "stdout"),
            readTextFile(dir_ / "stderr")};
  }

  // A scenario in the test's folder standing `module` (a path) for `duration` seconds.
  fs::path writeScenario(const std::string& module, const std::string& extra = "") const {
    const fs::path path = dir_ / "scenario.yaml";
    writeTextFile(path, "robot: " + module +
                            "\nmode: position\nduration: 1.0\nphysics: {timestep: 0.001, "
                            "integrator: Euler}\ncontrol: {period: 0.005}\ninitial: {posture: "
                            "half_sitting}\noutputs: {progress: false}\n" +
                            extra);
    return path;
  }

  // biped12 copied into the test's folder with `edit` applied to its URDF and module texts.
  fs::path writeBiped(const std::function<void(std::string& urdf, std::string& module)>& edit) {
    std::string urdf = readTextFile(kSourceDir + "/robots/biped12/biped12.urdf");
    std::string module = readTextFile(kSourceDir + "/robots/biped12/module.yaml");
    edit(urdf, module);
    writeTextFile(dir_ / "biped12.urdf", urdf);
    writeTextFile(dir_ / "module.yaml", module);
    return writeScenario("module.yaml");
  }

  // Bad input: exit code 2 and exactly one line on stderr, starting with the file at fault and
  // mentioning `key`.
  void expectBadInput(const Outcome& outcome, const fs::path& file, const std::string& key) const {
    EXPECT_EQ(outcome.exit_code, 2) << outcome.stderr_text;
    const std::string& line = outcome.stderr_text;
    ASSERT_FALSE(line.empty());
    EXPECT_EQ(line.find('\n'), line.size() - 1) << "not one line: " << line;
    EXPECT_NE(line.find(file.filename().string()), std::string::npos) << line;
    EXPECT_EQ(line.rfind(file.string(), 0), 0U) << "does not start with " << file << ": " << line;
    EXPECT_NE(line.find(key), std::string::npos) << "does not name " << key << ": " << line;
  }

  servowalk::testing::ScratchDirectory scratch_;
  fs::path dir_;
};

TEST_F(CliTest, StandingInHalfSittingFor2SecondsSucceeds) {
  const Outcome outcome = run("'" + kSourceDir + "/scenarios/stand.yaml' --set duration=2");
  ASSERT_EQ(outcome.exit_code, 0) << outcome.stdout_text << outcome.stderr_text;
  const std::string summary = readTextFile(dir_ / "out/summary.json");
  EXPECT_TRUE(jsonTrue(summary, "success")) << summary;
  EXPECT_FALSE(jsonTrue(summary, "fell"));
  EXPECT_NEAR(jsonNumber(summary, "sim_time_s"), 2.0, 1e-9);
  EXPECT_LT(jsonNumber(summary, "com_drift_m"), 0.005);
  EXPECT_GT(jsonNumber(summary, "min_zmp_margin_m"), 0.0);
  EXPECT_LT(jsonNumber(summary, "max_torque_ratio"), 1.0);
  EXPECT_LE(jsonNumber(summary, "max_joint_limit_violation_rad"), 0.0);
}

// The standing demonstrations, each the shipped scenario at its full length, in both modes.
class ShippedScenarioTest : public CliTest, public ::testing::WithParamInterface<std::string> {
 protected:
  // Runs scenarios/<name>.yaml in the parameter's mode; returns summary.json.
  std::string runShipped(const std::string& name) {
    const Outcome outcome =
        run("'" + kSourceDir + "/scenarios/" + name + ".yaml' --set mode=" + GetParam());
    EXPECT_EQ(outcome.exit_code, 0) << outcome.stdout_text << outcome.stderr_text;
    const std::string summary = readTextFile(dir_ / "out/summary.json");
    EXPECT_TRUE(jsonTrue(summary, "success")) << summary;
    EXPECT_FALSE(jsonTrue(summary, "fell")) << summary;
    EXPECT_EQ(jsonNumber(summary, "qp_failures"), 0.0) << summary;
    EXPECT_LE(jsonNumber(summary, "max_joint_limit_violation_rad"), 0.0) << summary;
    EXPECT_LT(jsonNumber(summary, "max_torque_ratio"), 1.0) << summary;
    return summary;
  }
};

TEST_P(ShippedScenarioTest, StandsTenSecondsWithTheComWithinFiveMillimetres) {
  const std::string summary = runShipped("stand");
  EXPECT_NEAR(jsonNumber(summary, "sim_time_s"), 10.0, 1e-9);
  EXPECT_LT(jsonNumber(summary, "com_drift_m"), 0.005);
  EXPECT_GT(jsonNumber(summary, "min_zmp_margin_m"), 0.0);
}

TEST_P(ShippedScenarioTest, SwaysWithinFiveMillimetresRmsAndTheZmpInsideTheFeet) {
  const std::string summary = runShipped("sway");
  EXPECT_LT(jsonNumber(summary, "com_rms_error_m"), 0.005);
  EXPECT_GT(jsonNumber(summary, "min_zmp_margin_m"), 0.0);
}

TEST_P(ShippedScenarioTest, RightHandReachesFivePointsWithinFiveMillimetresAndTwoDegrees) {
  const std::string summary = runShipped("reach_points");
  const auto reach = nlohmann::json::parse(summary).at("reach");
  ASSERT_EQ(reach.size(), 5U) << summary;
  for (std::size_t i = 0; i < reach.size(); ++i) {
    EXPECT_LT(reach[i].at("position_error_m").get<double>(), 0.005) << "target " << i + 1;
    EXPECT_LT(reach[i].at("orientation_error_rad").get<double>(), 2.0 * M_PI / 180.0)
        << "target " << i + 1;
  }
}

// The foot really leaves the floor (its measured force is zero for a while) and no foot's
// measured normal force changes faster than the contact ramp allows, plus the tolerance of
// docs/scenario.md (10 N per tick: touchdown impact and servo ripple).
TEST_P(ShippedScenarioTest, LiftsTheRightFootWithoutForceJumps) {
  const std::string summary = runShipped("foot_lift");
  EXPECT_LE(jsonNumber(summary, "max_contact_force_step_n"),
            jsonNumber(summary, "contact_ramp_step_n") + 10.0);
  int airborne_ticks = 0;
  const std::vector<double> right_fz =
      servowalk::app::readLogTable(dir_ / "out/log.csv").columns["right_fz"];
  for (const double fz : right_fz) {
    airborne_ticks += fz < 1.0 ? 1 : 0;
  }
  EXPECT_GT(airborne_ticks, 400);  // > 2 s in the air at 200 Hz (the lift holds 1 s at 5 cm)
}

INSTANTIATE_TEST_SUITE_P(Modes, ShippedScenarioTest, ::testing::Values("position", "torque"),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

// The number list fields of summary.json named `key` ("key": [a, b, c]), the first one or all
// of them concatenated; empty when absent.
std::vector<double> jsonNumbers(const std::string& json, const std::string& key, bool all = false) {
  const std::regex pattern("\"" + key + "\": \\[([^\\]]*)\\]");
  std::vector<double> out;
  for (auto it = std::sregex_iterator(json.begin(), json.end(), pattern);
       it != std::sregex_iterator(); ++it) {
    std::stringstream list((*it)[1]);
    for (std::string item; std::getline(list, item, ',');) {
      out.push_back(std::stod(item));
    }
    if (!all) {
      break;
    }
  }
  return out;
}

// The shipped walks, run through the CLI.
class WalkCliTest : public CliTest {
 protected:
  // Runs scenarios/<name> with `sets` (more " --set key=value") and returns summary.json after
  // checking what every shipped walk must show ("throughout"): it ran to an outcome and to its
  // end without a fall, a QP or an MPC failure, its feet slipped less than 1 cm per stance, and
  // it stopped with its CoM within 1 cm of the centre of its soles.
  std::string runWalk(const std::string& name, double sim_time, const std::string& sets = "") {
    const Outcome outcome =
        run("'" + kSourceDir + "/scenarios/" + name + "' --set outputs.progress=false" + sets);
    EXPECT_TRUE(outcome.exit_code == 0 || outcome.exit_code == 1) << outcome.stderr_text;
    std::string summary = readTextFile(dir_ / "out/summary.json");
    EXPECT_FALSE(jsonTrue(summary, "fell")) << summary;
    EXPECT_NEAR(jsonNumber(summary, "sim_time_s"), sim_time, 1e-9);
    EXPECT_EQ(jsonNumber(summary, "qp_failures"), 0.0) << summary;
    EXPECT_EQ(jsonNumber(summary, "mpc_failures"), 0.0) << summary;
    EXPECT_LT(jsonNumber(summary, "max_foot_slip_m"), 0.01) << summary;
    EXPECT_LT(jsonNumber(summary, "final_com_offset_m"), 0.01) << summary;
    return summary;
  }
};

// scenarios/walk_forward.yaml in position mode (15 s simulated). Asserted: no fall, no QP or MPC
// failure, the ZMP inside the support polygon, the mean forward velocity over the last 6 s of the
// segment within 10 % of 0.2 m/s, feet slipping less than 1 cm per stance, and the robot standing
// at the end with its CoM within 1 cm of the centre of its soles. The run's own `success` also
// needs the force-jump criterion, which walking in position mode does not meet (an open problem:
// docs/scenario.md, Walking): it is reported, not asserted.
TEST_F(WalkCliTest, WalksForwardAtTheReferenceVelocityAndStopsCentred) {
  const std::string summary = runWalk("walk_forward.yaml", 15.0);
  EXPECT_GT(jsonNumber(summary, "min_zmp_margin_m"), 0.0) << summary;
  EXPECT_GE(jsonNumber(summary, "steps"), 12.0) << summary;
  const std::vector<double> velocity = jsonNumbers(summary, "mean_velocity");
  ASSERT_EQ(velocity.size(), 3U) << summary;
  EXPECT_NEAR(velocity[0], 0.2, 0.02) << summary;
  EXPECT_LE(jsonNumber(summary, "max_joint_limit_violation_rad"), 0.0) << summary;
  EXPECT_LT(jsonNumber(summary, "max_torque_ratio"), 1.0) << summary;
}

// scenarios/walk_turn.yaml, turning in place at 0.3 rad/s for 6 s, then stopping. Asserted: no
// fall, no QP or MPC failure, the ZMP inside the soles, the heading rate within 10 %, no walking
// off, slip below 1 cm, the CoM centred at the end.
TEST_F(WalkCliTest, TurnsInPlaceAtTheReferenceRate) {
  const std::string summary = runWalk("walk_turn.yaml", 11.0);
  const std::vector<double> velocity = jsonNumbers(summary, "mean_velocity");
  ASSERT_EQ(velocity.size(), 3U) << summary;
  EXPECT_NEAR(velocity[2], 0.3, 0.03) << summary;
  EXPECT_LT(std::hypot(velocity[0], velocity[1]), 0.01) << summary;
  EXPECT_GT(jsonNumber(summary, "min_zmp_margin_m"), 0.0) << summary;
}

// Walking while turning (0.15 m/s, 0.2 rad/s), backward at 0.1 m/s and sideways at 0.1 m/s,
// 6 s each on walk_forward.yaml's settings, then stopping. Asserted: the mean velocity over the
// last 3 s within 10 % of the reference on each of its non-zero axes (sideways needs the
// lateral step term, tasks.walk.lateral_step_weight), the ZMP inside the soles, and what every
// walk must show.
TEST_F(WalkCliTest, WalksWhileTurningBackwardAndSidewaysAtTheReference) {
  for (const std::string velocity : {"0.15, 0, 0.2", "-0.1, 0, 0", "0, 0.1, 0"}) {
    const std::string summary =
        runWalk("walk_forward.yaml", 11.0,
                " --set duration=11 --set \"tasks.walk.segments=[{velocity: [" + velocity +
                    "], duration: 6, measure: 3}]\"");
    const std::vector<double> reference = jsonNumbers(summary, "reference");
    const std::vector<double> mean = jsonNumbers(summary, "mean_velocity");
    ASSERT_EQ(reference.size(), 3U) << summary;
    ASSERT_EQ(mean.size(), 3U) << summary;
    for (std::size_t axis = 0; axis < 3; ++axis) {
      if (reference[axis] != 0.0) {
        EXPECT_NEAR(mean[axis] / reference[axis], 1.0, 0.1) << velocity << ", axis " << axis;
      }
    }
    EXPECT_GT(jsonNumber(summary, "min_zmp_margin_m"), 0.0) << velocity << "\n" << summary;
  }
}

// scenarios/walk_mixed.yaml, a reference that changes every 2 s through forward, turning, forward
// while turning, backward and sideways walking. Asserted: no fall, no QP or MPC failure, the ZMP
// inside the soles, slip below 1 cm, the CoM centred at the end, and every segment moving in its
// reference's direction.
TEST_F(WalkCliTest, WalksThroughAReferenceThatChangesEveryTwoSeconds) {
  const std::string summary = runWalk("walk_mixed.yaml", 17.0);
  EXPECT_GT(jsonNumber(summary, "min_zmp_margin_m"), 0.0) << summary;
  const std::vector<double> references = jsonNumbers(summary, "reference", true);
  const std::vector<double> velocities = jsonNumbers(summary, "mean_velocity", true);
  ASSERT_EQ(references.size(), 18U) << summary;
  ASSERT_EQ(velocities.size(), 18U) << summary;
  for (std::size_t i = 0; i < references.size(); ++i) {
    if (references[i] != 0.0) {
      EXPECT_GT(velocities[i] / references[i], 0.5) << "segment " << i / 3 << "\n" << summary;
    }
  }
}

// scenarios/walk_push.yaml, a 30 N lateral push of 0.1 s while walking at 0.2 m/s. Asserted:
// no fall, no QP or MPC failure, the ZMP inside the soles throughout (the push too, which needs
// the scenario's ZMP centring, tasks.walk.zmp_weight), the walk goes on at the reference
// velocity after the push (within 10 %), slip below 1 cm, the CoM centred at the end.
TEST_F(WalkCliTest, RecoversFromALateralPushAndKeepsWalking) {
  const std::string summary = runWalk("walk_push.yaml", 15.0);
  EXPECT_GT(jsonNumber(summary, "min_zmp_margin_m"), 0.0) << summary;
  const std::vector<double> velocity = jsonNumbers(summary, "mean_velocity");
  ASSERT_EQ(velocity.size(), 3U) << summary;
  EXPECT_NEAR(velocity[0], 0.2, 0.02) << summary;
}

// Torque mode: walk_forward and walk_turn with the QP's torques driving the joints, and the
// drives' low-gain impedance around the integrated state at every physics step. The pattern
// generator is fed back from the state the QP solves at, the measured one in torque mode (the
// integrated state is not what the QP solves at there, and feeding it back would make the CoM
// reference jump at every MPC sample). Both, and walk_mixed and walk_push, meet every criterion
// of their own, the force-jump one too (exit code 0).
TEST_F(WalkCliTest, EveryWalkMeetsEveryCriterionInTorqueMode) {
  std::string summary = runWalk("walk_forward.yaml", 15.0, " --set mode=torque");
  EXPECT_TRUE(jsonTrue(summary, "success")) << summary;
  EXPECT_NEAR(jsonNumbers(summary, "mean_velocity").at(0), 0.2, 0.02) << summary;
  summary = runWalk("walk_turn.yaml", 11.0, " --set mode=torque");
  EXPECT_TRUE(jsonTrue(summary, "success")) << summary;
  EXPECT_NEAR(jsonNumbers(summary, "mean_velocity").at(2), 0.3, 0.03) << summary;
  summary = runWalk("walk_mixed.yaml", 17.0, " --set mode=torque");
  EXPECT_TRUE(jsonTrue(summary, "success")) << summary;
  summary = runWalk("walk_push.yaml", 15.0, " --set mode=torque");
  EXPECT_TRUE(jsonTrue(summary, "success")) << summary;
}

// scenarios/walk_sideways.yaml: 0.1 m/s to the left in torque mode, every criterion met (exit 0),
// the lateral velocity within 10 % of the reference and no forward drift beyond 1 cm/s.
TEST_F(WalkCliTest, WalksSidewaysAtItsReference) {
  const std::string summary = runWalk("walk_sideways.yaml", 15.0);
  EXPECT_TRUE(jsonTrue(summary, "success")) << summary;
  const std::vector<double> velocity = jsonNumbers(summary, "mean_velocity");
  ASSERT_EQ(velocity.size(), 3U) << summary;
  EXPECT_NEAR(velocity[1], 0.1, 0.01) << summary;
  EXPECT_NEAR(velocity[0], 0.0, 0.01) << summary;
}

// A 60 N push to the right at 3.7 s, early in the single support on the left foot, tips the
// robot over that sole's inner edge (the servos ride out 50 N there). Open loop the plan never
// sees it and the robot falls; with re-anchoring (tasks.walk.reanchor_dcm_error, on by
// default) the model takes the measured base once the DCMs part by 2.5 cm, the plan steps to
// catch the robot, and the walk goes on.
TEST_F(WalkCliTest, ReanchorsTheModelAfterAPushItCouldNotRideOut) {
  const std::string push =
      " --set tasks.walk.push.start=3.7 --set \"tasks.walk.push.force=[0,-60,0]\"";
  ASSERT_EQ(run("'" + kSourceDir + "/scenarios/walk_push.yaml' --set outputs.progress=false" +
                push + " --set tasks.walk.reanchor_dcm_error=0")
                .exit_code,
            1);
  EXPECT_TRUE(jsonTrue(readTextFile(dir_ / "out/summary.json"), "fell"));
  const std::string summary = runWalk("walk_push.yaml", 15.0, push);
  EXPECT_GE(jsonNumber(summary, "reanchorings"), 1.0) << summary;
}

// robots/jvrc1like, a full-size humanoid whose URDF is loaded as it is (meshes in four formats
// through package://, mimic fingers, a massless root, placeholder limits) given only its module:
// the shipped scenarios run on it with `--set robot=` and no other edit.
class Jvrc1LikeCliTest : public WalkCliTest {
 protected:
  static std::string robot() {
    return " --set robot=" + kSourceDir + "/robots/jvrc1like/module.yaml";
  }
};

TEST_F(Jvrc1LikeCliTest, StandsInBothModes) {
  for (const char* mode : {"position", "torque"}) {
    const Outcome outcome = run("'" + kSourceDir + "/scenarios/stand.yaml' --set mode=" + mode +
                                " --set outputs.progress=false" + robot());
    ASSERT_EQ(outcome.exit_code, 0) << mode << outcome.stdout_text << outcome.stderr_text;
    const std::string summary = readTextFile(dir_ / "out/summary.json");
    EXPECT_LT(jsonNumber(summary, "com_drift_m"), 0.005) << summary;
  }
}

// Torque mode meets every criterion; position mode every one but the force-jump one, as on
// hrp4like (docs/scenario.md, Walking).
TEST_F(Jvrc1LikeCliTest, WalksForward) {
  std::string summary = runWalk("walk_forward.yaml", 15.0, " --set mode=torque" + robot());
  EXPECT_TRUE(jsonTrue(summary, "success")) << summary;
  EXPECT_NEAR(jsonNumbers(summary, "mean_velocity").at(0), 0.2, 0.02) << summary;
  summary = runWalk("walk_forward.yaml", 15.0, robot());
  EXPECT_GT(jsonNumber(summary, "min_zmp_margin_m"), 0.0) << summary;
  EXPECT_NEAR(jsonNumbers(summary, "mean_velocity").at(0), 0.2, 0.02) << summary;
}

TEST_F(Jvrc1LikeCliTest, MissionWithGroundTruthPerceptionSucceedsInBothModes) {
  for (const char* mode : {"position", "torque"}) {
    const Outcome outcome = run("'" + kSourceDir + "/scenarios/mission.yaml' --set mode=" + mode +
                                " --set perception.backend=ground_truth"
                                " --set outputs.progress=false --set outputs.video=false"
                                " --set outputs.screenshots=false" +
                                robot());
    ASSERT_EQ(outcome.exit_code, 0) << mode << outcome.stdout_text << outcome.stderr_text;
    const std::string summary = readTextFile(dir_ / "out/summary.json");
    EXPECT_LT(jsonNumber(summary, "hand_position_error_m"), 0.02) << summary;
    EXPECT_GE(jsonNumber(summary, "steps"), 4.0) << summary;
  }
}

TEST_F(CliTest, ShowcaseScenarioSucceeds) {
  const Outcome outcome = run("'" + kSourceDir + "/scenarios/showcase.yaml'");
  ASSERT_EQ(outcome.exit_code, 0) << outcome.stdout_text << outcome.stderr_text;
}

// The main job, scenarios/mission.yaml with its default image perception: the robot turns
// toward the target 2 m away, walks, stops and places its hand, within the mission's bounds
// (2 cm, 5°, 10 px), against ground truth.
TEST_F(CliTest, MissionWalksToTheTargetItSeesAndPlacesItsHand) {
  const Outcome outcome =
      run("'" + kSourceDir + "/scenarios/mission.yaml' --set outputs.progress=false");
  ASSERT_EQ(outcome.exit_code, 0) << outcome.stdout_text << outcome.stderr_text;
  const std::string summary = readTextFile(dir_ / "out/summary.json");
  EXPECT_NE(summary.find("\"backend\": \"image\""), std::string::npos) << summary;
  // Nothing of libapriltag's reaches the user's terminal.
  for (const std::string* text : {&outcome.stdout_text, &outcome.stderr_text}) {
    EXPECT_EQ(text->find("apriltag"), std::string::npos) << *text;
  }
  EXPECT_TRUE(jsonTrue(summary, "target_visible_at_start")) << summary;
  EXPECT_LT(jsonNumber(summary, "hand_position_error_m"), 0.02) << summary;
  EXPECT_LT(jsonNumber(summary, "hand_orientation_error_rad"), 0.0873) << summary;
  EXPECT_LT(jsonNumber(summary, "gaze_error_px"), 10.0) << summary;
  EXPECT_GE(jsonNumber(summary, "steps"), 4.0) << summary;
  EXPECT_GT(jsonNumber(summary, "path_length_m"), 1.2) << summary;
  // The approach converges: reached within 13 s, the yaw-rate reference changing sign at
  // most twice (no limit cycle near the goal).
  EXPECT_LE(jsonNumber(summary, "time_to_reach_s"), 13.0) << summary;
  const std::vector<double> yaw_rate =
      servowalk::app::readLogTable(dir_ / "out/log.csv").columns["walk_yaw_rate_ref"];
  ASSERT_FALSE(yaw_rate.empty());
  int sign_changes = 0;
  double sign = 0.0;
  for (const double w : yaw_rate) {
    if (std::abs(w) > 0.01) {
      sign_changes += sign * w < 0.0 ? 1 : 0;
      sign = std::copysign(1.0, w);
    }
  }
  EXPECT_LE(sign_changes, 2);
  EXPECT_GE(jsonNumber(summary, "min_zmp_margin_m"), 0.0) << summary;
  EXPECT_EQ(jsonNumber(summary, "qp_failures"), 0.0) << summary;
}

TEST_F(CliTest, SummaryHasTheControllerFigures) {
  const Outcome outcome = run("'" + kSourceDir + "/scenarios/stand.yaml' --set duration=0.5");
  ASSERT_EQ(outcome.exit_code, 0) << outcome.stderr_text;
  const std::string summary = readTextFile(dir_ / "out/summary.json");
  for (const char* key : {"qp_failures", "max_joint_limit_violation_rad", "max_torque_ratio",
                          "min_zmp_margin_m", "realtime_factor", "wall_time_s"}) {
    EXPECT_FALSE(std::isnan(jsonNumber(summary, key))) << key << " in " << summary;
  }
  EXPECT_GT(jsonNumber(summary, "p99"), 0.0) << summary;
  const auto json = nlohmann::json::parse(summary);
  EXPECT_TRUE(json.at("tasks").is_object()) << summary;
  EXPECT_TRUE(json.at("/tasks/com/position_m"_json_pointer).is_number()) << summary;
}

TEST_F(CliTest, BadTaskInputIsBadInput) {
  const fs::path sway = kSourceDir + "/scenarios/sway.yaml";
  expectBadInput(run("'" + sway.string() + "' --set tasks.com_sway.amplitude=2"), sway,
                 "tasks.com_sway.amplitude");
  expectBadInput(run("'" + sway.string() + "' --set tasks.com_sway.frequncy=1"), sway,
                 "tasks.com_sway.frequncy");
  expectBadInput(run("'" + sway.string() + "' --set mode=velocity"), sway, "mode");
  expectBadInput(run("'" + sway.string() + "' --set controller.com.stiffness=-1"), sway,
                 "controller.com.stiffness");
}

TEST_F(CliTest, LogHasAHeaderAndOneRowPerControlTick) {
  const Outcome outcome = run("'" + kSourceDir + "/scenarios/stand.yaml' --set duration=0.5");
  ASSERT_EQ(outcome.exit_code, 0) << outcome.stderr_text;
  std::ifstream log(dir_ / "out/log.csv");
  std::string header;
  std::getline(log, header);
  EXPECT_EQ(header.rfind("time,q_base_x", 0), 0U);
  for (const char* column : {",tau_R_KNEE_P,", ",left_fz,", ",err_com,", ",qp_right_fz,"}) {
    EXPECT_NE(header.find(column), std::string::npos) << column;
  }
  const auto columns = std::count(header.begin(), header.end(), ',');
  int rows = 0;
  for (std::string row; std::getline(log, row); ++rows) {
    ASSERT_EQ(std::count(row.begin(), row.end(), ','), columns) << "row " << rows;
  }
  EXPECT_EQ(rows, 100);  // 0.5 s at 200 Hz
}

TEST_F(CliTest, TheSecondRobotStandsToo) {
  const Outcome outcome =
      run("'" + writeScenario(kSourceDir + "/robots/biped12/module.yaml").string() +
          "' --set duration=2");
  ASSERT_EQ(outcome.exit_code, 0) << outcome.stdout_text << outcome.stderr_text;
  EXPECT_TRUE(jsonTrue(readTextFile(dir_ / "out/summary.json"), "success"));
}

TEST_F(CliTest, ARobotWithMeshesStandsItsMeshesConvertedBesideTheScene) {
  fs::create_directories(dir_ / "description/meshes");
  servowalk::testing::writeBoxCollada(dir_ / "description/meshes/trunk.dae",
                                      Eigen::Vector3d(160, 260, 300), Eigen::Vector3d::Zero(),
                                      0.001);
  const fs::path scenario = writeBiped([](std::string& urdf, std::string& module) {
    const std::string box = "<box size=\"0.16 0.26 0.3\"/>";
    ASSERT_NE(urdf.find(box), std::string::npos);
    urdf.replace(urdf.find(box), box.size(),
                 "<mesh filename=\"package://biped_description/meshes/trunk.dae\"/>");
    module += "\npackage_paths: {biped_description: description}\n";
  });
  const Outcome outcome = run("'" + scenario.string() + "'");
  ASSERT_EQ(outcome.exit_code, 0) << outcome.stdout_text << outcome.stderr_text;
  const std::vector<fs::path> meshes{fs::directory_iterator(dir_ / "out/meshes"), {}};
  ASSERT_EQ(meshes.size(), 1U);
  EXPECT_EQ(meshes[0].extension(), ".stl");
  EXPECT_NE(readTextFile(dir_ / "out/scene.xml").find(meshes[0].string()), std::string::npos);
}

TEST_F(CliTest, AMissingMeshIsBadInput) {
  const fs::path scenario = writeBiped([](std::string& urdf, std::string& /*module*/) {
    const std::string box = "<box size=\"0.16 0.26 0.3\"/>";
    ASSERT_NE(urdf.find(box), std::string::npos);
    urdf.replace(urdf.find(box), box.size(), "<mesh filename=\"package://nowhere/trunk.dae\"/>");
  });
  const Outcome outcome = run("'" + scenario.string() + "'");
  expectBadInput(outcome, dir_ / "biped12.urdf", "/visual/0");
  EXPECT_NE(outcome.stderr_text.find("package 'nowhere'"), std::string::npos)
      << outcome.stderr_text;
}

TEST_F(CliTest, FailedCriterionExitsWithOne) {
  const Outcome outcome = run(
      "'" + kSourceDir + "/scenarios/stand.yaml' --set duration=1 --set criteria.max_com_drift=0");
  EXPECT_EQ(outcome.exit_code, 1) << outcome.stderr_text;
  EXPECT_FALSE(jsonTrue(readTextFile(dir_ / "out/summary.json"), "success"));
}

TEST_F(CliTest, MalformedYamlIsBadInput) {
  const fs::path scenario = dir_ / "scenario.yaml";
  writeTextFile(scenario, "robot: [unclosed\nduration: 1\n");
  expectBadInput(run("'" + scenario.string() + "'"), scenario, "line");
}

TEST_F(CliTest, UnknownScenarioKeyIsBadInput) {
  const fs::path scenario =
      writeScenario(kSourceDir + "/robots/biped12/module.yaml", "duraton: 2\n");
  expectBadInput(run("'" + scenario.string() + "'"), scenario, "duraton");
}

TEST_F(CliTest, UnknownOverriddenKeyIsBadInput) {
  const fs::path scenario = writeScenario(kSourceDir + "/robots/biped12/module.yaml");
  expectBadInput(run("'" + scenario.string() + "' --set physics.timestp=0.002"), scenario,
                 "physics.timestp");
}

TEST_F(CliTest, ValueOutOfRangeIsBadInput) {
  const fs::path scenario = writeScenario(kSourceDir + "/robots/biped12/module.yaml");
  expectBadInput(run("'" + scenario.string() + "' --set duration=-1"), scenario, "duration");
}

TEST_F(CliTest, ControlPeriodNotAMultipleOfTheTimestepIsBadInput) {
  const fs::path scenario = writeScenario(kSourceDir + "/robots/biped12/module.yaml");
  expectBadInput(run("'" + scenario.string() +
                     "' --set control.period=0.0025 --set "
                     "physics.timestep=0.002"),
                 scenario, "control.period");
}

TEST_F(CliTest, MissingScenarioFileIsBadInput) {
  const fs::path scenario = dir_ / "no_such_scenario.yaml";
  expectBadInput(run("'" + scenario.string() + "'"), scenario, "cannot open");
}

TEST_F(CliTest, MissingRobotModuleIsBadInput) {
  const fs::path scenario = writeScenario("no_such_module.yaml");
  expectBadInput(run("'" + scenario.string() + "'"), dir_ / "no_such_module.yaml", "open");
}

// Replaces capture group 1 of the first match of `pattern` in `text` by `replacement`; fails the
// test when nothing matches.
void edit(std::string& text, const std::string& pattern, const std::string& replacement) {
  std::smatch match;
  ASSERT_TRUE(std::regex_search(text, match, std::regex(pattern)))
      << "test edit not applicable: " << pattern;
  text.replace(match.position(1), match.length(1), replacement);
}

TEST_F(CliTest, ModuleJointAbsentFromTheUrdfIsBadInput) {
  const fs::path scenario = writeBiped(
      [](std::string&, std::string& module) { edit(module, "\n  (l_knee): \\{", "l_knee_typo"); });
  expectBadInput(run("'" + scenario.string() + "'"), dir_ / "module.yaml", "l_knee_typo");
}

TEST_F(CliTest, UrdfThatDoesNotParseIsBadInput) {
  const fs::path scenario = writeBiped(
      [](std::string& urdf, std::string&) { edit(urdf, "<link name=\"l_shank\"(>)", ""); });
  expectBadInput(run("'" + scenario.string() + "'"), dir_ / "biped12.urdf", "biped12.urdf");
}

TEST_F(CliTest, LinkWithoutInertiaIsBadInput) {
  const fs::path scenario = writeBiped([](std::string& urdf, std::string&) {
    edit(urdf, "<link name=\"l_ankle_link\">(\\s*<inertial>[^]*?</inertial>)", "");
  });
  expectBadInput(run("'" + scenario.string() + "'"), dir_ / "biped12.urdf", "l_ankle_link");
}

TEST_F(CliTest, ZeroMassIsBadInput) {
  const fs::path scenario = writeBiped([](std::string& urdf, std::string&) {
    edit(urdf, "<link name=\"l_shank\">\\s*<inertial>\\s*<origin[^>]*>\\s*<mass value=\"([^\"]*)",
         "0");
  });
  expectBadInput(run("'" + scenario.string() + "'"), dir_ / "biped12.urdf", "l_shank");
}

TEST_F(CliTest, RobotWithLimpServosFallsAndExitsWithOne) {
  const fs::path scenario = writeBiped([](std::string&, std::string& module) {
    module = std::regex_replace(module, std::regex("kp: [0-9.]+"), "kp: 1");
  });
  // Without the QP's torque fed forward, servos of kp 1 N m/rad hold nothing.
  const Outcome outcome =
      run("'" + scenario.string() + "' --set duration=3 --set controller.feedforward_torque=false");
  EXPECT_EQ(outcome.exit_code, 1) << outcome.stdout_text << outcome.stderr_text;
  const std::string summary = readTextFile(dir_ / "out/summary.json");
  EXPECT_TRUE(jsonTrue(summary, "fell")) << summary;
  EXPECT_LT(jsonNumber(summary, "sim_time_s"), 3.0);  // the run stops at the fall
}

// A run cut short by a fall (a 10 kN sideways push, the largest a scenario accepts, on a robot
// standing with a walk that never steps) still writes a summary that strict JSON readers take:
// Python's json module refusing NaN and Infinity, and jq.
TEST_F(CliTest, AFallenRunsSummaryIsStrictJson) {
  const std::string sets =
      " --set duration=2 --set outputs.log=false --set outputs.progress=false"
      " --set 'tasks.walk.segments=[{velocity: [0, 0, 0], duration: 1}]'"
      " --set 'tasks.walk.push={force: [0, 10000, 0], start: 0.6, duration: 0.5}'";
  const Outcome outcome = run("'" + kSourceDir + "/scenarios/stand.yaml'" + sets);
  EXPECT_EQ(outcome.exit_code, 1) << outcome.stdout_text << outcome.stderr_text;
  const fs::path path = dir_ / "out/summary.json";
  const std::string summary = readTextFile(path);
  EXPECT_EQ(strictJsonProblems(path), "") << summary;
  const auto json = nlohmann::json::parse(summary);
  EXPECT_EQ(json.at("fell"), true) << summary;
  EXPECT_LT(json.at("sim_time_s").get<double>(), 2.0) << summary;  // stopped at the fall
  EXPECT_TRUE(json.at("walk").at("segments").at(0).at("measured") == false) << summary;
}

TEST_F(CliTest, GainsExplicitPdCannotHoldAreBadInput) {
  const fs::path scenario = writeBiped([](std::string&, std::string& module) {
    edit(module, "\\n  l_knee: \\{kp: [0-9.]+, kd: ([0-9.]+)", "100000");
  });
  expectBadInput(run("'" + scenario.string() + "'"), dir_ / "module.yaml", "joints.l_knee");
}

TEST_F(CliTest, UnknownCommandLineOptionIsBadInput) {
  const Outcome outcome = run("'" + kSourceDir + "/scenarios/stand.yaml' --sett duration=1");
  EXPECT_EQ(outcome.exit_code, 2);
  EXPECT_EQ(outcome.stderr_text.find('\n'), outcome.stderr_text.size() - 1) << outcome.stderr_text;
}

}  // namespace
