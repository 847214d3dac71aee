// The control tick while walking forward at 0.2 m/s on hrp4like (issue 6): the walk's
// references (app::WalkPlan: the pattern generator's tick, with the Herdt MPC every 0.1 s, the
// CoM, feet, contacts and torso), then WholeBodyController::tick, as a scenario's control
// loop runs them, in closed loop on the controller's own integrated state (no physics).
// Counters: median, p99 and max over the ticks, µs, of the walk's references plus the
// controller's tick; of the controller's tick alone; and the steps taken.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "servowalk/app/walk_plan.hpp"
#include "servowalk/model/center_of_mass.hpp"
#include "servowalk/model/forward_kinematics.hpp"
#include "servowalk/model/robot_module.hpp"
#include "servowalk/sim/standing_pose.hpp"
#include "servowalk/wbc/controller.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using servowalk::model::RobotModule;
namespace app = servowalk::app;
namespace wbc = servowalk::wbc;

// The scenario walk_forward.yaml's walk: 0.2 m/s from 0.5 s on, for longer than any run.
app::Walk forward() {
  app::Walk walk;
  walk.segments.push_back({Eigen::Vector3d(0.2, 0.0, 0.0), 1e6, 1.0});
  walk.zmp_margin_x = 0.04;
  return walk;
}

double percentile(std::vector<double>& values, double share) {
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(share * static_cast<double>(values.size() - 1))];
}

void BM_ControlTickWhileWalking(benchmark::State& bench) {
  const RobotModule robot = servowalk::model::loadRobotModule(std::string(SERVOWALK_SOURCE_DIR) +
                                                              "/robots/hrp4like/module.yaml");
  wbc::ControllerSettings settings;
  settings.posture = {1.0, 0.1};
  wbc::WholeBodyController controller(robot, settings);
  wbc::RobotState state{servowalk::sim::halfSittingOnFloor(robot),
                        Eigen::VectorXd::Zero(robot.model.nv)};
  controller.reset(state, 0.0);
  app::WalkPlan walk(forward(), settings.dt);
  walk.start(controller);
  servowalk::model::Data data(robot.model);
  std::vector<double> total_us;
  std::vector<double> controller_us;
  total_us.reserve(1 << 20);
  controller_us.reserve(1 << 20);
  int k = 0;
  for (auto _ : bench) {
    const double t = settings.dt * k++;
    const Clock::time_point start = Clock::now();
    servowalk::model::forwardKinematics(robot.model, data, state.q, state.v);
    servowalk::model::centerOfMass(robot.model, data);
    walk.apply(controller, t, data, data);
    const Clock::time_point middle = Clock::now();
    const wbc::Command& command = controller.tick(state, t);
    const Clock::time_point stop = Clock::now();
    state.q = controller.integratedConfiguration();
    state.v = controller.integratedVelocity();
    benchmark::DoNotOptimize(command);
    if (total_us.size() < total_us.capacity()) {
      total_us.push_back(std::chrono::duration<double, std::micro>(stop - start).count());
      controller_us.push_back(std::chrono::duration<double, std::micro>(stop - middle).count());
    }
  }
  bench.counters["median_us"] = percentile(total_us, 0.5);
  bench.counters["p99_us"] = percentile(total_us, 0.99);
  bench.counters["max_us"] = total_us.back();
  bench.counters["controller_median_us"] = percentile(controller_us, 0.5);
  bench.counters["controller_p99_us"] = percentile(controller_us, 0.99);
  bench.counters["steps"] = walk.generator().steps();
  bench.counters["qp_failures"] = controller.qpFailures();
  bench.counters["mpc_failures"] = walk.mpcFailures();
}
BENCHMARK(BM_ControlTickWhileWalking)->Unit(benchmark::kMicrosecond)->MinTime(3.0);

}  // namespace

BENCHMARK_MAIN();
