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

void BM_WalkingMpcSolve(benchmark::State& state) {
  WalkingMpc mpc({});
  WalkingMpcInput input;
  input.support = {Eigen::Vector2d(0.3, -0.09), 0.1, Side::kRight};
  input.com_x = Eigen::Vector3d(0.32, 0.2, 0.05);
  input.com_y = Eigen::Vector3d(-0.04, -0.05, 0.1);
  input.samples_in_step = 3;
  input.heading = 0.1;
  input.velocity = Eigen::Vector3d(0.2, 0.0, 0.1);
  input.step_yaws = servowalk::walking::planStepYaws(0.1, 0.1, 0.1, 0.5, 0.8, 0.4);
  (void)mpc.solve(input);
  for (auto _ : state) {
    benchmark::DoNotOptimize(mpc.solve(input));
  }
}
BENCHMARK(BM_WalkingMpcSolve)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
