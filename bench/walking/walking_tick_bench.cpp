// The control tick while walking forward at 0.2 m/s on hrp4like: the control layer's whole
// tick (control::VisualWalkingController: the kinematics of the solved state, the walk's
// references with the Herdt MPC every 0.1 s, the whole-body QP and the integration), in closed
// loop on the controller's own integrated state (no physics), as a scenario's loop calls it.
// Counters: median, p99 and max of the tick over the run (µs) and the steps taken.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "servowalk/control/visual_walking_controller.hpp"
#include "servowalk/model/robot_module.hpp"
#include "servowalk/model/standing_pose.hpp"

namespace {

using Clock = std::chrono::steady_clock;
namespace control = servowalk::control;

double percentile(std::vector<double>& values, double share) {
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(share * static_cast<double>(values.size() - 1))];
}

void BM_ControlTickWhileWalking(benchmark::State& bench) {
  const servowalk::model::RobotModule robot = servowalk::model::loadRobotModule(
      std::string(SERVOWALK_SOURCE_DIR) + "/robots/hrp4like/module.yaml");
  // scenarios/walk_forward.yaml's settings.
  control::VisualWalkingSettings settings;
  settings.whole_body.posture = {1.0, 0.1};
  control::WalkingSettings& walking = settings.walking.emplace();
  walking.zmp_margin_x = 0.04;
  walking.zmp_weight = 10.0;
  walking.lateral_step_weight = 300.0;
  control::VisualWalkingController controller(robot, settings);
  servowalk::wbc::RobotState state{servowalk::model::halfSittingOnFloor(robot),
                                   Eigen::VectorXd::Zero(robot.model.nv)};
  controller.reset(state, 0.0);
  std::vector<double> tick_us;
  tick_us.reserve(1 << 20);
  const double dt = settings.whole_body.dt;
  int k = 0;
  for (auto _ : bench) {
    const double t = dt * k++;
    controller.walking()->setVelocity(t >= 0.5 ? Eigen::Vector3d(0.2, 0.0, 0.0)
                                               : Eigen::Vector3d::Zero());
    const Clock::time_point start = Clock::now();
    const servowalk::wbc::Command& command = controller.tick(state, t);
    const Clock::time_point stop = Clock::now();
    state.q = controller.wholeBody().integratedConfiguration();
    state.v = controller.wholeBody().integratedVelocity();
    benchmark::DoNotOptimize(command);
    if (tick_us.size() < tick_us.capacity()) {
      tick_us.push_back(std::chrono::duration<double, std::micro>(stop - start).count());
    }
  }
  bench.counters["median_us"] = percentile(tick_us, 0.5);
  bench.counters["p99_us"] = percentile(tick_us, 0.99);
  bench.counters["max_us"] = tick_us.back();
  bench.counters["steps"] = controller.walking()->generator().steps();
  bench.counters["qp_failures"] = controller.wholeBody().qpFailures();
  bench.counters["mpc_failures"] = controller.walking()->mpcFailures();
}
BENCHMARK(BM_ControlTickWhileWalking)->Unit(benchmark::kMicrosecond)->MinTime(3.0);

}  // namespace

BENCHMARK_MAIN();
