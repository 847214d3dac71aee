// Visual servoing end to end: the shipped reach_and_gaze scenarios run through ScenarioRunner with
// both perception backends. Every error is measured against the simulator's ground truth (the
// target's scripted pose, MuJoCo's camera pose, the palm on the simulated state).
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "scratch_directory.hpp"
#include "servowalk/app/log_table.hpp"
#include "servowalk/app/run_recorder.hpp"
#include "servowalk/app/scenario.hpp"
#include "servowalk/app/scenario_runner.hpp"
#include "servowalk/config/load_error.hpp"
#include "servowalk/model/forward_kinematics.hpp"
#include "servowalk/model/frames.hpp"
#include "servowalk/model/standing_pose.hpp"
#include "servowalk/sim/simulation.hpp"

namespace servowalk::app {
namespace {

namespace fs = std::filesystem;

const std::string kScenarios = std::string(SERVOWALK_SOURCE_DIR) + "/scenarios/";
constexpr double kDegree = std::numbers::pi / 180.0;

using Columns = std::map<std::string, std::vector<double>>;

class VisualScenarioTest : public ::testing::Test {
 protected:
  VisualScenarioTest()
      : scratch_("servowalk_visual",
                 ::testing::UnitTest::GetInstance()->current_test_info()->name()),
        dir_(scratch_.path()) {}

  // Runs a shipped scenario with overrides, logging to dir_/log.csv.
  RunSummary run(const std::string& name, std::vector<std::string> overrides) {
    overrides.emplace_back("outputs.progress=false");
    Scenario scenario = loadScenario(kScenarios + name, overrides);
    scenario.outputs.dir = dir_.string();
    ScenarioRunner runner(scenario);
    RunLog log((dir_ / "log.csv").string(), runner.module().model, runner.logColumns());
    return runner.run(&log, {});
  }

  Columns log() const { return servowalk::app::readLogTable(dir_ / "log.csv").columns; }

  servowalk::testing::ScratchDirectory scratch_;
  fs::path dir_;
};

std::string failures(const RunSummary& summary) {
  std::string out;
  for (const std::string& failure : summary.failures) {
    out += failure + "; ";
  }
  return out;
}

// Ground truth, under the scenario's own criteria.
TEST_F(VisualScenarioTest, GroundTruthReachesAndGazesWithinFiveSeconds) {
  const RunSummary summary = run("reach_and_gaze.yaml", {});
  ASSERT_TRUE(summary.success) << failures(summary);
  ASSERT_TRUE(summary.visual);
  const VisualResult& visual = *summary.visual;
  EXPECT_FALSE(summary.fell);
  ASSERT_TRUE(visual.settling_time_s);
  EXPECT_LE(*visual.settling_time_s, 5.0);
  EXPECT_LT(*visual.hand_position_error_m, 0.01);
  EXPECT_LT(*visual.hand_orientation_error_rad, 3.0 * kDegree);
  EXPECT_LT(*visual.gaze_error_px, 3.0);
  EXPECT_DOUBLE_EQ(visual.visible_fraction, 1.0);
  EXPECT_EQ(visual.captures, 240);  // 30 Hz for 8 s
  // The log's true errors agree with the summary's final ones, and the hand started far off.
  const Columns columns = log();
  EXPECT_NEAR(columns.at("hand_error_pos").back(), *visual.hand_position_error_m, 1e-9);
  EXPECT_GT(columns.at("hand_error_pos").front(), 0.3);
  EXPECT_GT(columns.at("gaze_error_px").front(), 100.0);
}

// The image backend, under wider bounds for its estimation errors (2 cm, 5°, 5 px).
TEST_F(VisualScenarioTest, ImageBackendReachesAndGazesWithinFiveSeconds) {
  const RunSummary summary =
      run("reach_and_gaze.yaml",
          {"perception.backend=image", "criteria.max_hand_position_error=0.02",
           "criteria.max_hand_orientation_error=0.0873", "criteria.max_gaze_error_px=5"});
  ASSERT_TRUE(summary.success) << failures(summary);
  const VisualResult& visual = *summary.visual;
  EXPECT_EQ(visual.backend, "image");
  ASSERT_TRUE(visual.settling_time_s);
  EXPECT_LE(*visual.settling_time_s, 5.0);
  EXPECT_LT(*visual.hand_position_error_m, 0.02);
  EXPECT_LT(*visual.hand_orientation_error_rad, 5.0 * kDegree);
  EXPECT_LT(*visual.gaze_error_px, 5.0);
  ASSERT_TRUE(visual.image);
  EXPECT_EQ(visual.image->frames, 240);
  EXPECT_EQ(visual.image->detections, visual.image->frames);
  EXPECT_TRUE(fs::exists(dir_ / "perception.csv"));
}

// The target slides 10 cm at 2 cm/s; the tracking errors stay bounded and the final
// estimate is where the target really is.
TEST_F(VisualScenarioTest, MovingTargetIsTrackedWithABoundedError) {
  const RunSummary summary = run("reach_and_gaze_moving.yaml", {});
  ASSERT_TRUE(summary.success) << failures(summary);
  const VisualResult& visual = *summary.visual;
  ASSERT_TRUE(visual.max_hand_position_error_m && visual.max_gaze_error_px);
  EXPECT_LT(*visual.max_hand_position_error_m, 0.01);
  EXPECT_LT(*visual.max_gaze_error_px, 12.0);
  const Columns columns = log();
  EXPECT_NEAR(columns.at("target_true_y").back() - columns.at("target_true_y").front(), 0.10, 1e-9);
  for (const char* axis : {"x", "y", "z"}) {
    EXPECT_NEAR(columns.at(std::string("target_est_") + axis).back(),
                columns.at(std::string("target_true_") + axis).back(), 2e-3)
        << axis;
  }
}

// Hidden from 1.0 s to 2.5 s, while the palm is on its way. Perception reports it invisible, the
// tracker lost after 0.5 s; nothing is NaN, the palm moves on without a jump and the run still
// succeeds.
TEST_F(VisualScenarioTest, LostTargetHoldsSmoothlyAndServoingResumes) {
  const RunSummary summary = run("reach_and_gaze_lost.yaml", {});
  ASSERT_TRUE(summary.success) << failures(summary);
  const VisualResult& visual = *summary.visual;
  EXPECT_EQ(visual.lost_events, 1);
  EXPECT_NEAR(visual.lost_time_s, 1.0, 0.05);
  const Columns columns = log();
  const std::vector<double>& time = columns.at("time");
  double max_step = 0.0;
  for (std::size_t i = 1; i < time.size(); ++i) {
    const double step =
        std::hypot(columns.at("right_hand_x")[i] - columns.at("right_hand_x")[i - 1],
                   columns.at("right_hand_y")[i] - columns.at("right_hand_y")[i - 1],
                   columns.at("right_hand_z")[i] - columns.at("right_hand_z")[i - 1]);
    max_step = std::max(max_step, step);
    if (time[i] > 1.1 && time[i] < 2.5) {
      EXPECT_EQ(columns.at("target_visible")[i], 0.0) << time[i];
    }
  }
  // The palm's top speed on the way (0.5 m/s) moves it 2.5 mm a tick.
  EXPECT_LT(max_step, 0.0025);
  for (const auto& [name, values] : columns) {
    if (name.rfind("q_", 0) == 0 || name.rfind("v_", 0) == 0 || name.rfind("tau_", 0) == 0) {
      for (const double value : values) {
        ASSERT_TRUE(std::isfinite(value)) << name;
      }
    }
  }
}

// A target the camera never sees: the visual tasks stay off, the robot stands still, and the
// run reports it and fails (exit 1 from the command line).
TEST_F(VisualScenarioTest, TargetNeverSeenLeavesTheRobotStandingAndFails) {
  const RunSummary summary =
      run("reach_and_gaze.yaml", {"target.position=[-1.0, 0.0, 1.0]", "duration=2"});
  EXPECT_FALSE(summary.success);
  EXPECT_FALSE(summary.fell);
  EXPECT_FALSE(summary.visual->seen);
  EXPECT_FALSE(summary.visual->gaze_error_px);
  ASSERT_FALSE(summary.failures.empty());
  EXPECT_NE(failures(summary).find("never saw the target"), std::string::npos);
  const Columns columns = log();
  EXPECT_NEAR(columns.at("right_hand_x").back(), columns.at("right_hand_x").front(), 1e-3);
  EXPECT_NEAR(columns.at("right_hand_z").back(), columns.at("right_hand_z").front(), 1e-3);
}

// The short end-to-end run: the mission with ground-truth perception and the target 1.1 m away, 15°
// to the left: a few steps, then the hand; the mission's bounds. The target's velocity is not
// fed forward, so that the reference sent is the bounded law alone.
TEST_F(VisualScenarioTest, ShortMissionWalksAFewStepsThenPlacesTheHand) {
  const RunSummary summary =
      run("mission.yaml", {"perception.backend=ground_truth", "target.position=[1.05, 0.28, 0.95]",
                           "duration=16", "tasks.coupling.target_velocity_feedforward=0"});
  ASSERT_TRUE(summary.success) << failures(summary);
  ASSERT_TRUE(summary.visual && summary.mission && summary.walk);
  EXPECT_TRUE(summary.visual->visible_at_start);
  EXPECT_LT(*summary.visual->hand_position_error_m, 0.02);
  EXPECT_LT(*summary.visual->hand_orientation_error_rad, 5.0 * kDegree);
  EXPECT_LT(*summary.visual->gaze_error_px, 10.0);
  EXPECT_GE(summary.walk->steps, 2);
  EXPECT_GT(summary.mission->path_length_m, 0.4);
  EXPECT_EQ(summary.qp_failures, 0);
  EXPECT_GE(summary.min_zmp_margin_m.value_or(-1.0), 0.0);
  // The coupling's reference stayed within its bounds: k_v t_x_limit and k_theta theta_limit.
  const Columns columns = log();
  for (std::size_t i = 0; i < columns.at("time").size(); ++i) {
    ASSERT_LE(std::abs(columns.at("coupling_vx")[i]), 0.5 * 0.4 + 1e-12);
    ASSERT_LE(std::abs(columns.at("coupling_yaw_rate")[i]), 1.5 * 0.6 + 1e-12);
  }
}

// Image perception of a target the mission walks up to from 2.8 m while it moves: AprilTag's
// decimated quad search stops finding the 10 cm tag at about 1.6 m (its white border a few
// decimated pixels wide) and the target is lost for good; the full-image retry keeps it seen.
// The walk is the one this was found on, without the face alignment's sideways steps (they
// take another path, on which the decimated search happens to keep the tag).
TEST_F(VisualScenarioTest, TheFullImageRetryKeepsSeeingATagTheDecimatedSearchLoses) {
  const auto lost_after_seen = [&](bool retry) {
    const RunSummary summary =
        run("mission.yaml",
            {"perception.backend=image", "duration=15", "outputs.video=false",
             "outputs.screenshots=false",
             "target={polar: [2.76684, -1.36025, 0.765813], tag_size: 0.10, border: 0.025, "
             "motion: {velocity: [-0.0430059, -0.0312603, 0], start: 2, duration: 10}}",
             "tasks.coupling.face_alignment.gain=0",
             std::string("perception.image.retry_full_resolution=") + (retry ? "true" : "false")});
    EXPECT_TRUE(summary.visual && summary.visual->seen);
    return summary.visual ? summary.visual->lost_time_s : -1.0;
  };
  EXPECT_GT(lost_after_seen(false), 1.0);
  EXPECT_EQ(lost_after_seen(true), 0.0);
}

// A target moving during the walk (0.1 m/s for 10 s from 2 s, away from the robot and
// sideways, or toward its right): the robot follows it and the mission meets its criteria once
// it stands still again.
class MovingTargetTest : public VisualScenarioTest,
                         public ::testing::WithParamInterface<const char*> {};

TEST_P(MovingTargetTest, TheMissionReachesATargetMovingAtATenthOfAMetrePerSecond) {
  const RunSummary summary = run("mission.yaml", {"perception.backend=ground_truth", "duration=30",
                                                  std::string("target.motion={velocity: ") +
                                                      GetParam() + ", start: 2, duration: 10}"});
  EXPECT_TRUE(summary.success) << failures(summary);
  EXPECT_FALSE(summary.fell);
}

INSTANTIATE_TEST_SUITE_P(Velocities, MovingTargetTest,
                         ::testing::Values("[0.07, 0.07, 0]", "[0, -0.1, 0]"),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                           return info.index == 0 ? std::string("AwayAndLeft")
                                                  : std::string("ToTheRight");
                         });

// The mission with a target the camera cannot see at the start and searching off: it stands
// still, never walks, and the summary says so.
TEST_F(VisualScenarioTest, MissionWithTheTargetOutOfSightAndNoSearchStandsStill) {
  const RunSummary summary =
      run("mission.yaml", {"perception.backend=ground_truth", "target.position=[-2.0, 0.0, 0.95]",
                           "tasks.coupling.search_yaw_rate=0", "duration=4"});
  EXPECT_FALSE(summary.success);
  EXPECT_FALSE(summary.fell);
  EXPECT_FALSE(summary.visual->visible_at_start);
  EXPECT_FALSE(summary.visual->seen);
  EXPECT_EQ(summary.walk->steps, 0);
  EXPECT_LT(summary.mission->path_length_m, 0.01);
}

// outputs.video and outputs.screenshots: ffprobe (from Debian's ffmpeg, independent of our
// writer) finds H.264 at the asked size with a frame every 1/25 s from 0 to 1 s inclusive
// (26); both screenshots are PNGs.
TEST_F(VisualScenarioTest, RecordsAVideoAndScreenshots) {
  const RunSummary summary =
      run("reach_and_gaze.yaml", {"duration=1", "outputs.video=true", "outputs.screenshots=true",
                                  "outputs.video_size=[320, 240]"});
  for (const std::string& failure : summary.failures) {
    ASSERT_EQ(failure.find("video"), std::string::npos) << failure;
  }
  const std::string probe =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=codec_name,width,height,nb_read_frames -of csv=p=0 '" +
      (dir_ / "video.mp4").string() + "' > '" + (dir_ / "probe.txt").string() + "'";
  ASSERT_EQ(std::system(probe.c_str()), 0);
  std::ifstream in(dir_ / "probe.txt");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "h264,320,240,26");
  for (const char* name : {"screenshot_external.png", "screenshot_head.png"}) {
    std::ifstream png(dir_ / name, std::ios::binary);
    char magic[8] = {};
    png.read(magic, 8);
    EXPECT_EQ(std::string(magic + 1, 3), "PNG") << name;
  }
}

// The mission's search: a target 1.8 m away, 120° to the left, behind the head's reach. The
// head scans its range first (the whole sweep, 5 × 1.1 + 0.4 rad), then the robot turns in
// place (0.3 rad/s, left) until it sees it, and the coupling walks it there and the hand is
// placed.
TEST_F(VisualScenarioTest, MissionSearchesForATargetOutOfViewThenReachesIt) {
  const RunSummary summary =
      run("mission.yaml",
          {"perception.backend=ground_truth", "target.position=[-0.9, 1.56, 0.95]", "duration=30"});
  ASSERT_TRUE(summary.visual && summary.mission);
  EXPECT_TRUE(summary.success) << ::testing::PrintToString(summary.failures);
  EXPECT_FALSE(summary.visual->visible_at_start);
  EXPECT_TRUE(summary.visual->seen);
  EXPECT_GE(summary.mission->search_scan_rad, 5.0 * 1.1 + 0.4);
  EXPECT_GT(summary.mission->search_turn_rad, 0.2);
  EXPECT_LT(summary.mission->search_turn_rad, 1.5);
  ASSERT_TRUE(summary.visual->hand_position_error_m && summary.visual->gaze_error_px);
  EXPECT_LT(*summary.visual->hand_position_error_m, 0.02);
  EXPECT_LT(*summary.visual->gaze_error_px, 10.0);
  EXPECT_EQ(summary.qp_failures, 0);
}

// Bad visual-servoing input names its file and key.
void expectLoadError(const std::vector<std::string>& overrides, const std::string& key) {
  try {
    (void)loadScenario(kScenarios + "reach_and_gaze.yaml", overrides);
    ADD_FAILURE() << "no error for " << key;
  } catch (const config::LoadError& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("reach_and_gaze.yaml"), std::string::npos) << what;
    EXPECT_NE(what.find(key), std::string::npos) << what;
  }
}

// The external camera frames the robot at its start and the target on its post: the robot's soles
// and head camera and the target's tag and post base all project inside the picture, with a
// margin, for near, default and far targets to either side.
TEST_F(VisualScenarioTest, ExternalCameraFramesTheRobotAndTheTarget) {
  for (const char* target : {"[1.8, -0.8, 0.95]", "[3.0, 1.0, 0.9]", "[0.8, 0.2, 1.0]"}) {
    SCOPED_TRACE(target);
    Scenario scenario =
        loadScenario(kScenarios + "mission.yaml",
                     {std::string("target.position=") + target, "perception.backend=ground_truth"});
    scenario.outputs.dir = dir_.string();
    const ScenarioRunner runner(scenario);
    const model::RobotModule& module = runner.module();
    sim::Simulation simulation(runner.sceneMjcf(), "framing test scene");
    const Eigen::VectorXd q = model::halfSittingOnFloor(module);
    simulation.setState(q, Eigen::VectorXd::Zero(module.model.nv));
    const mjModel* m = simulation.mujocoModel();
    const mjData* d = simulation.mujocoData();
    const int camera = mj_name2id(m, mjOBJ_CAMERA, kVideoCameraName);
    ASSERT_GE(camera, 0);
    const Eigen::Vector3d p_world_camera(d->cam_xpos + static_cast<std::ptrdiff_t>(3) * camera);
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_world_camera(
        d->cam_xmat + static_cast<std::ptrdiff_t>(9) * camera);
    const double tan_half_fovy = std::tan(0.5 * m->cam_fovy[camera] * kDegree);
    const double aspect = static_cast<double>(scenario.outputs.video_width) /
                          static_cast<double>(scenario.outputs.video_height);
    // MuJoCo's camera looks along its -z, y up: the image coordinates in [-1, 1].
    const auto inPicture = [&](const Eigen::Vector3d& p_world) {
      const Eigen::Vector3d p = R_world_camera.transpose() * (p_world - p_world_camera);
      const double depth = -p.z();
      return depth > 0.0 && std::abs(p.x() / depth / tan_half_fovy / aspect) < 0.95 &&
             std::abs(p.y() / depth / tan_half_fovy) < 0.95;
    };
    model::Data data(module.model);
    model::forwardKinematics(module.model, data, q, Eigen::VectorXd::Zero(module.model.nv));
    for (const int frame : {module.left_foot.frame, module.right_foot.frame, module.camera.frame}) {
      EXPECT_TRUE(inPicture(model::framePlacement(module.model, data, frame).p))
          << module.model.frames[frame].name;
    }
    const Eigen::Vector3d p_world_target = scenario.visual->target.X_world_target.p;
    EXPECT_TRUE(inPicture(p_world_target)) << "the tag";
    EXPECT_TRUE(inPicture({p_world_target.x(), p_world_target.y(), 0.0})) << "the post's base";
  }
}

TEST(VisualScenarioInput, BadValuesNameTheirKey) {
  expectLoadError({"perception.backend=camera"}, "perception.backend");
  expectLoadError({"perception.image.width=320"}, "perception.image");
  expectLoadError({"perception.ground_truth.rate_hz=0"}, "perception.ground_truth.rate_hz");
  expectLoadError({"perception.lost_aftr=1"}, "perception.lost_aftr");
  expectLoadError({"target.border=0.001"}, "target.border");
  expectLoadError({"target.tag_id=600"}, "target.tag_id");
  expectLoadError({"tasks.hand_pbvs.hand=middle"}, "tasks.hand_pbvs.hand");
  expectLoadError({"tasks.hand_pbvs.grasp.position=[1, 2]"}, "tasks.hand_pbvs.grasp.position");
  expectLoadError({"tasks.gaze.desired_px=[1, 2, 3]"}, "tasks.gaze.desired_px");
  expectLoadError({"criteria.max_gaze_error_px=-1"}, "criteria.max_gaze_error_px");
  expectLoadError({"target.yaw=1", "target.rpy_deg=[0, 0, 0]"}, "target.yaw");
  expectLoadError({"tasks.reach={hand: right, targets: [{position: [0.3, -0.2, 0.8], "
                   "duration: 2}]}"},
                  "tasks.hand_pbvs");
}

TEST(VisualScenarioInput, CouplingNeedsBothTasksAndAWalkWithoutSegments) {
  const std::string mission = kScenarios + "mission.yaml";
  const auto expectError = [&](const std::vector<std::string>& overrides, const std::string& key) {
    try {
      (void)loadScenario(mission, overrides);
      ADD_FAILURE() << "no error for " << key;
    } catch (const config::LoadError& error) {
      EXPECT_NE(std::string(error.what()).find(key), std::string::npos) << error.what();
    }
  };
  expectError({"tasks.walk.segments=[{velocity: [0.1, 0, 0], duration: 1}]"},
              "tasks.walk.segments");
  expectError({"tasks.coupling.stop_t_x=0.5"}, "tasks.coupling.stop_t_x");
  expectError({"tasks.coupling.k_v=-1"}, "tasks.coupling.k_v");
  expectError({"tasks.coupling.heading_error=optical"}, "tasks.coupling.heading_error");
  expectError({"tasks.coupling.braking_deceleration=-0.1"}, "tasks.coupling.braking_deceleration");
  expectError({"tasks.coupling.reach_while_walking=-1"}, "tasks.coupling.reach_while_walking");
  expectError({"tasks.coupling.face_alignment={gain: -1}"}, "tasks.coupling.face_alignment.gain");
  expectError({"tasks.coupling.face_alignment={gian: 1}"}, "tasks.coupling.face_alignment.gian");
  expectError({"tasks.coupling.search_head_rate=0"}, "tasks.coupling.search_head_rate");
}

TEST(VisualScenarioInput, TheApproachKeysReachTheCoupling) {
  const std::string mission = kScenarios + "mission.yaml";
  const control::CouplingSupervisorSettings defaults =
      *loadScenario(mission, {}).controller.coupling;
  EXPECT_EQ(defaults.heading_error, control::HeadingError::kBearing);
  const control::CouplingSupervisorSettings paper =
      *loadScenario(mission,
                    {"tasks.coupling.heading_error=gaze", "tasks.coupling.braking_deceleration=0",
                     "tasks.coupling.reach_while_walking=0.25"})
           .controller.coupling;
  EXPECT_EQ(paper.heading_error, control::HeadingError::kGaze);
  EXPECT_EQ(paper.braking_deceleration, 0.0);
  EXPECT_EQ(paper.reach_while_walking, 0.25);
  const control::CouplingSupervisorSettings other =
      *loadScenario(
           mission,
           {"tasks.coupling.face_alignment={gain: 0.3, limit: 0.05}",
            "tasks.coupling.moving_speed=0.03", "tasks.coupling.target_velocity_feedforward=0.5",
            "tasks.coupling.search_head_yaw=0.9", "tasks.coupling.search_look_up=0.2",
            "tasks.coupling.search_head_rate=2"})
           .controller.coupling;
  EXPECT_EQ(other.face_alignment.gain, 0.3);
  EXPECT_EQ(other.face_alignment.limit, 0.05);
  EXPECT_EQ(other.face_alignment.tolerance, defaults.face_alignment.tolerance);
  EXPECT_EQ(other.moving_speed, 0.03);
  EXPECT_EQ(other.target_velocity_feedforward, 0.5);
  EXPECT_EQ(other.scan.yaw, 0.9);
  EXPECT_EQ(other.scan.look_up, 0.2);
  EXPECT_EQ(other.scan.rate, 2.0);
}

// target.polar places the target by range, bearing and height from the robot's start, its face
// toward the start as with position; it replaces position, it does not join it.
TEST(VisualScenarioInput, APolarTargetIsTheSameAsItsPosition) {
  const std::string mission = kScenarios + "mission.yaml";
  const double range = 2.0;
  const double bearing = 2.5;
  const std::string polar = "target={polar: [2.0, 2.5, 0.8], tag_size: 0.1, border: 0.025}";
  const std::string position = "target={position: [" + std::to_string(range * std::cos(bearing)) +
                               ", " + std::to_string(range * std::sin(bearing)) +
                               ", 0.8], tag_size: 0.1, border: 0.025}";
  const model::SE3 a = loadScenario(mission, {polar}).visual->target.X_world_target;
  const model::SE3 b = loadScenario(mission, {position}).visual->target.X_world_target;
  EXPECT_LT((a.p - b.p).norm(), 1e-6);
  EXPECT_LT((a.R - b.R).norm(), 1e-6);
  EXPECT_NEAR(a.p.z(), 0.8, 1e-12);
  expectLoadError({"target.polar=[2.0, 2.5, 0.8]"}, "target.polar");  // with the file's position
  expectLoadError({"target={polar: [-1, 0, 0.9]}"}, "target.polar");
  expectLoadError({"target={polar: [1, 0]}"}, "target.polar");
}

TEST(VisualScenarioInput, TargetAndTasksComeTogether) {
  const std::string stand = std::string(SERVOWALK_SOURCE_DIR) + "/scenarios/stand.yaml";
  try {
    (void)loadScenario(stand, {"target={position: [1, 0, 1]}"});
    ADD_FAILURE() << "a target without visual tasks was accepted";
  } catch (const config::LoadError& error) {
    EXPECT_NE(std::string(error.what()).find("target"), std::string::npos) << error.what();
  }
  try {
    (void)loadScenario(stand, {"tasks.gaze={start: 0.5}"});
    ADD_FAILURE() << "a gaze task without a target was accepted";
  } catch (const config::LoadError& error) {
    EXPECT_NE(std::string(error.what()).find("target"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace servowalk::app
