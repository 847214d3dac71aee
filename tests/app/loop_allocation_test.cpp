// The whole control loop of a run allocates nothing once warmed up: a reach, and the mission with
// ground-truth perception (perception, tracker, coupling, walking pattern generator and MPC,
// controller, physics, contact sensing, metrics and the log's row), counted on the loop's
// thread between two instants of the run through its progress callback; with ground-truth
// and with image perception (whose render and AprilTag, which allocate, run on the detection
// worker's thread).
#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "scratch_directory.hpp"
#include "servowalk/app/run_log.hpp"
#include "servowalk/app/scenario.hpp"
#include "servowalk/app/scenario_runner.hpp"

namespace servowalk::app {
namespace {

// A scenario's allocations on the loop's thread from 1 s to its last tick, with `sets`.
std::size_t loopAllocations(const std::string& name, const std::vector<std::string>& sets,
                            bool walks = true) {
  const servowalk::testing::ScratchDirectory scratch("servowalk_loop_allocation", "mission");
  std::vector<std::string> all{"outputs.progress=false", "outputs.video=false",
                               "outputs.screenshots=false"};
  all.insert(all.end(), sets.begin(), sets.end());
  Scenario scenario =
      loadScenario(std::string(SERVOWALK_SOURCE_DIR) + "/scenarios/" + name + ".yaml", all);
  scenario.outputs.dir = scratch.path().string();
  ScenarioRunner runner(scenario);
  RunLog log((scratch.path() / "log.csv").string(), runner.module().model, runner.logColumns());
  // From 1 s (walking has not started, the first MPC solves and captures are done) to the
  // last tick, which the callback sees before the run's summary is built.
  constexpr double kFrom = 1.0;
  const double until = scenario.duration - 2.0 * scenario.control_period;
  std::optional<servowalk::testing::AllocationCounter> counter;
  std::size_t allocations = 0;
  const RunSummary summary = runner.run(&log, [&](double t) {
    if (!counter && t >= kFrom) {
      counter.emplace();
    }
    if (counter && t <= until) {
      allocations = counter->count();
    }
  });
  EXPECT_TRUE(summary.success);
  if (walks) {
    EXPECT_GT(summary.walk->steps, 10);  // it walked in the counted window
  }
  return allocations;
}

std::size_t missionLoopAllocations(const std::vector<std::string>& sets) {
  return loopAllocations("mission", sets);
}

// Reaching five points: the grader records each target's error as its window ends.
TEST(ControlLoop, AllocatesNothingWhileReaching) {
  EXPECT_EQ(loopAllocations("reach_points", {}, false), 0U);
}

TEST(ControlLoop, AllocatesNothingWhileTheMissionWalksAndReaches) {
  EXPECT_EQ(missionLoopAllocations({"perception.backend=ground_truth"}), 0U);
}

// The controller reading the sensors and estimating its floating base.
TEST(ControlLoop, AllocatesNothingReadingTheSensors) {
  EXPECT_EQ(missionLoopAllocations({"perception.backend=ground_truth", "state_source=sensors"}),
            0U);
}

// The same with the walking stabiliser (its wrench distribution QP and leg offsets).
TEST(ControlLoop, AllocatesNothingWithTheStabilizer) {
  EXPECT_EQ(missionLoopAllocations({"perception.backend=ground_truth", "state_source=sensors",
                                    "tasks.walk.stabilizer={}"}),
            0U);
}

// With the mission's own image perception: the render's GL drawing and AprilTag run on the
// perception worker's thread, the scene update, the ground truth and the CSV log on the loop's.
TEST(ControlLoop, AllocatesNothingWithImagePerception) {
  EXPECT_EQ(missionLoopAllocations({}), 0U);
}

}  // namespace
}  // namespace servowalk::app
