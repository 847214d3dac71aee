// The QP of the real whole-body controller (src/servowalk/wbc), captured from a
// WholeBodyController on robots/hrp4like standing in half-sitting and shifting its CoM, and
// solved by the qp layer alone: what one controller tick costs in the solver.
#include <benchmark/benchmark.h>

#include <array>
#include <string>
#include <vector>

#include "servowalk/model/forward_kinematics.hpp"
#include "servowalk/model/frames.hpp"
#include "servowalk/model/robot_module.hpp"
#include "servowalk/qp/dual_active_set_solver.hpp"
#include "servowalk/wbc/controller.hpp"

namespace servowalk::qp {
namespace {

// Two consecutive ticks' problems (H, A, C all change with the state) after `warmup` ticks of
// a CoM shift of (2, 3, −2) cm, which keeps the controller moving.
std::array<Problem, 2> controllerTicks(int warmup) {
  const model::RobotModule robot =
      model::loadRobotModule(std::string(SERVOWALK_SOURCE_DIR) + "/robots/hrp4like/module.yaml");
  const model::Model& model = robot.model;
  model::Data data(model);
  wbc::RobotState state{robot.half_sitting, Eigen::VectorXd::Zero(model.nv)};
  model::forwardKinematics(model, data, state.q, state.v);
  state.q[2] -= model::framePlacement(model, data, robot.left_foot.frame).p.z();
  wbc::ControllerSettings settings;
  wbc::applyModuleTaskGains(robot, {}, settings);
  wbc::WholeBodyController controller(robot, settings);
  controller.reset(state, 0.0);
  controller.com().setReference(
      controller.com().referencePosition() + Eigen::Vector3d(0.02, 0.03, -0.02),
      Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  std::array<Problem, 2> ticks;
  for (int k = 0; k <= warmup + 1; ++k) {
    controller.tick(state, k * 0.005);
    if (k >= warmup) {
      ticks[k - warmup] = controller.qp().problem();
    }
  }
  return ticks;
}

const std::array<Problem, 2>& ticks() {
  static const std::array<Problem, 2> problems = controllerTicks(20);
  return problems;
}

// `iterations` is the mean over every solve timed (the two problems alternate and need
// different counts), the other counters are the last solve's.
void report(benchmark::State& state, const Result& result, double total_iterations) {
  state.counters["active"] = static_cast<double>(result.active_set.size());
  state.counters["iterations"] =
      benchmark::Counter(total_iterations, benchmark::Counter::kAvgIterations);
  state.counters["reused"] = result.reused_factorization ? 1.0 : 0.0;
  state.counters["verified"] = result.warm_start_verified ? 1.0 : 0.0;
  if (result.status != Status::kOptimal) {
    state.SkipWithError("not optimal");
  }
}

void BM_WholeBodyQpCold(benchmark::State& state) {
  DualActiveSetSolver solver(ticks()[0].dimensions());
  std::size_t k = 0;
  double iterations = 0.0;
  for (auto _ : state) {
    const Result& result = solver.solve(ticks()[k++ % 2]);
    benchmark::DoNotOptimize(result.x.data());
    iterations += result.iterations;
  }
  report(state, solver.result(), iterations);
}

// Each tick starts from the other tick's active set, as WholeBodyQp::solve does.
void BM_WholeBodyQpWarm(benchmark::State& state) {
  DualActiveSetSolver solver(ticks()[0].dimensions());
  std::array<std::vector<ActiveConstraint>, 2> warm;
  for (int i = 0; i < 2; ++i) {
    warm[1 - i] = solver.solve(ticks()[i]).active_set;
  }
  std::size_t k = 0;
  double iterations = 0.0;
  for (auto _ : state) {
    const std::size_t i = k++ % 2;
    const Result& result = solver.solve(ticks()[i], warm[i]);
    benchmark::DoNotOptimize(result.x.data());
    iterations += result.iterations;
  }
  report(state, solver.result(), iterations);
}

BENCHMARK(BM_WholeBodyQpCold)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WholeBodyQpWarm)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace servowalk::qp

BENCHMARK_MAIN();
