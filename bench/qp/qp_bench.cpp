#include <benchmark/benchmark.h>

#include <array>
#include <vector>

#include "alglib_reference.hpp"
#include "servowalk/qp/dual_active_set_solver.hpp"
#include "shaped_problems.hpp"

namespace servowalk::qp {
namespace {

// Two ticks of the controller: the same structure, every datum moved by 1 %. Solving them
// in turn makes each solve refactor H, as a real tick must.
std::array<Problem, 2> controllerTicks() {
  return {testing::controllerProblem(7, 0.01, 1), testing::controllerProblem(7, 0.01, 2)};
}

// The same two ticks with the first tick's H in both, so that every solve reuses the factor:
// what a tick costs when only g, A, b, C and the bounds move.
std::array<Problem, 2> controllerTicksSameHessian() {
  std::array<Problem, 2> ticks = controllerTicks();
  ticks[1].H = ticks[0].H;
  return ticks;
}

// Two MPC calls 0.1 s apart: the same H (the step pattern is unchanged), new CoM state.
std::array<Problem, 2> mpcCalls() {
  return {testing::walkingMpcProblem(0.5, 0.15), testing::walkingMpcProblem(0.5, 0.17)};
}

// `iterations` is the mean over every solve timed (the two problems alternate and need
// different counts), the other counters are the last solve's.
void report(benchmark::State& state, const Result& result, double total_iterations) {
  state.counters["active"] = static_cast<double>(result.active_set.size());
  state.counters["iterations"] =
      benchmark::Counter(total_iterations, benchmark::Counter::kAvgIterations);
  state.counters["verified"] = result.warm_start_verified ? 1.0 : 0.0;
  if (result.status != Status::kOptimal) {
    state.SkipWithError("not optimal");
  }
}

template <typename Problems>
void solveCold(benchmark::State& state, const Problems& problems) {
  DualActiveSetSolver solver(problems[0].dimensions());
  std::size_t k = 0;
  double iterations = 0.0;
  for (auto _ : state) {
    const Result& result = solver.solve(problems[k++ % 2]);
    benchmark::DoNotOptimize(result.x.data());
    iterations += result.iterations;
  }
  report(state, solver.result(), iterations);
}

// Each solve starts from the active set of the other problem, as a tick starts from the
// previous tick's.
template <typename Problems>
void solveWarm(benchmark::State& state, const Problems& problems) {
  DualActiveSetSolver solver(problems[0].dimensions());
  std::array<std::vector<ActiveConstraint>, 2> warm;
  for (int i = 0; i < 2; ++i) {
    warm[1 - i] = solver.solve(problems[i]).active_set;
  }
  std::size_t k = 0;
  double iterations = 0.0;
  for (auto _ : state) {
    const std::size_t i = k++ % 2;
    const Result& result = solver.solve(problems[i], warm[i]);
    benchmark::DoNotOptimize(result.x.data());
    iterations += result.iterations;
  }
  report(state, solver.result(), iterations);
}

template <typename Problems>
void solveAlglib(benchmark::State& state, const Problems& problems,
                 testing::AlglibQp::Algorithm algorithm) {
  // 1e-8: as accurate as a controller needs, and faster for ALGLIB than the tests' 1e-12.
  testing::AlglibQp alglib(problems[0].dimensions(), 1e-8, algorithm);
  std::size_t k = 0;
  bool converged = true;
  for (auto _ : state) {
    converged = alglib.solve(problems[k++ % 2]) && converged;
    benchmark::DoNotOptimize(alglib.x().data());
  }
  if (!converged) {
    state.SkipWithError("ALGLIB did not converge");
  }
}

void BM_ControllerCold(benchmark::State& state) {
  solveCold(state, controllerTicks());
}
void BM_ControllerWarm(benchmark::State& state) {
  solveWarm(state, controllerTicks());
}
void BM_ControllerColdSameHessian(benchmark::State& state) {
  solveCold(state, controllerTicksSameHessian());
}
void BM_ControllerWarmSameHessian(benchmark::State& state) {
  solveWarm(state, controllerTicksSameHessian());
}
void BM_ControllerAlglibIpm(benchmark::State& state) {
  solveAlglib(state, controllerTicks(), testing::AlglibQp::Algorithm::kDenseIpm);
}
void BM_MpcCold(benchmark::State& state) {
  solveCold(state, mpcCalls());
}
void BM_MpcWarm(benchmark::State& state) {
  solveWarm(state, mpcCalls());
}
void BM_MpcAlglibIpm(benchmark::State& state) {
  solveAlglib(state, mpcCalls(), testing::AlglibQp::Algorithm::kDenseIpm);
}

BENCHMARK(BM_ControllerCold)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ControllerWarm)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ControllerColdSameHessian)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ControllerWarmSameHessian)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ControllerAlglibIpm)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MpcCold)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MpcWarm)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MpcAlglibIpm)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace servowalk::qp

BENCHMARK_MAIN();
