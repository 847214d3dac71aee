// One solve of the Herdt walking MPC (36 variables, 42 two-sided rows) in mid-walk, warm
// started from the previous sample's active set as in the walking loop.
#include <benchmark/benchmark.h>

#include "servowalk/walking/step_yaw_planner.hpp"
#include "servowalk/walking/walking_mpc.hpp"

namespace {

using servowalk::walking::Footstep;
using servowalk::walking::Side;
using servowalk::walking::WalkingMpc;
using servowalk::walking::WalkingMpcInput;

// Mid-walk at `velocity`, the solver warm from the same problem's last solve.
void solveRepeatedly(benchmark::State& state,
                     const servowalk::walking::WalkingMpcSettings& settings,
                     const Eigen::Vector3d& velocity) {
  WalkingMpc mpc(settings);
  WalkingMpcInput input;
  input.support = {Eigen::Vector2d(0.3, -0.09), 0.1, Side::kRight};
  input.com_x = Eigen::Vector3d(0.32, 0.2, 0.05);
  input.com_y = Eigen::Vector3d(-0.04, -0.05, 0.1);
  input.samples_in_step = 3;
  input.heading = 0.1;
  input.velocity = velocity;
  input.step_yaws = servowalk::walking::planStepYaws(0.1, velocity.z(), 0.1, 0.5, 0.8, 0.4);
  (void)mpc.solve(input);
  for (auto _ : state) {
    benchmark::DoNotOptimize(mpc.solve(input));
  }
}

// The MPC's default settings (walking::WalkingMpcSettings), forward while turning.
void BM_WalkingMpcSolve(benchmark::State& state) {
  solveRepeatedly(state, {}, Eigen::Vector3d(0.2, 0.0, 0.1));
}
BENCHMARK(BM_WalkingMpcSolve)->Unit(benchmark::kMicrosecond);

// The shipped walks' weights (ZMP centring 10, lateral step term 300), sideways.
void BM_WalkingMpcSolveSideways(benchmark::State& state) {
  servowalk::walking::WalkingMpcSettings settings;
  settings.zmp_weight = 10.0;
  settings.lateral_step_weight = 300.0;
  solveRepeatedly(state, settings, Eigen::Vector3d(0.0, 0.1, 0.0));
}
BENCHMARK(BM_WalkingMpcSolveSideways)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
