// The whole-body controller's tick on hrp4like in double support with posture, CoM, torso and
// both-hands tasks (budget: median <= 150 µs, p99 <= 300 µs): model update (FK, CRBA, nonlinear
// effects, CoM), QP build and solve, integration. The CoM sways and both hands move on smooth
// references, so the QP's active set changes as in a run.
// Run: servowalk_wbc_bench --benchmark_repetitions=1 (reports the median, p99 and max
// over the ticks as counters, µs).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "servowalk/model/forward_kinematics.hpp"
#include "servowalk/model/frames.hpp"
#include "servowalk/model/robot_module.hpp"
#include "servowalk/wbc/controller.hpp"

namespace {

using servowalk::model::RobotModule;
using servowalk::model::SE3;
namespace wbc = servowalk::wbc;

const RobotModule& robot() {
  static const RobotModule module = servowalk::model::loadRobotModule(
      std::string(SERVOWALK_SOURCE_DIR) + "/robots/hrp4like/module.yaml");
  return module;
}

// Half-sitting with the soles on z = 0.
wbc::RobotState standing() {
  const auto& model = robot().model;
  servowalk::model::Data data(model);
  wbc::RobotState state{robot().half_sitting, Eigen::VectorXd::Zero(model.nv)};
  servowalk::model::forwardKinematics(model, data, state.q, state.v);
  state.q[2] -= servowalk::model::framePlacement(model, data, robot().left_foot.frame).p.z();
  return state;
}

// Sinusoidal references (position, velocity, acceleration) of amplitude a at ω rad/s.
void setReferences(wbc::WholeBodyController& controller, const Eigen::Vector3d& com0,
                   const SE3& left0, const SE3& right0, double t) {
  const double w = 2.0 * M_PI * 0.5;
  const double s = std::sin(w * t);
  const double c = std::cos(w * t);
  controller.com().setReference(com0 + Eigen::Vector3d(0, 0.03 * s, 0),
                                Eigen::Vector3d(0, 0.03 * w * c, 0),
                                Eigen::Vector3d(0, -0.03 * w * w * s, 0));
  for (auto [task, X0, sign] : {std::tuple{&controller.leftHand(), left0, 1.0},
                                std::tuple{&controller.rightHand(), right0, -1.0}}) {
    SE3 X = X0;
    X.p += Eigen::Vector3d(0.05 * s, 0.0, sign * 0.05 * s);
    servowalk::model::Vector6d v = servowalk::model::Vector6d::Zero();
    servowalk::model::Vector6d a = servowalk::model::Vector6d::Zero();
    v.head<3>() << 0.05 * w * c, 0.0, sign * 0.05 * w * c;
    a.head<3>() << -0.05 * w * w * s, 0.0, -sign * 0.05 * w * w * s;
    task->setReference(X, v, a);
  }
}

void BM_ControllerTickDoubleSupport(benchmark::State& bench) {
  wbc::ControllerSettings settings;
  settings.hand = {100.0, 1000.0};
  wbc::applyModuleTaskGains(robot(), {"hand.stiffness", "hand.weight"}, settings);
  wbc::WholeBodyController controller(robot(), settings);
  const wbc::RobotState state = standing();
  controller.reset(state, 0.0);
  const Eigen::Vector3d com0 = controller.com().referencePosition();
  const SE3 left0 = controller.leftHand().reference();
  const SE3 right0 = controller.rightHand().reference();
  std::vector<double> ticks_us;
  ticks_us.reserve(1 << 20);
  int k = 0;
  for (auto _ : bench) {
    const double t = 0.005 * k++;
    setReferences(controller, com0, left0, right0, t);
    const auto start = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(controller.tick(state, t));
    const auto stop = std::chrono::steady_clock::now();
    if (ticks_us.size() < ticks_us.capacity()) {
      ticks_us.push_back(std::chrono::duration<double, std::micro>(stop - start).count());
    }
  }
  std::sort(ticks_us.begin(), ticks_us.end());
  const auto at = [&](double share) {
    return ticks_us[static_cast<std::size_t>(share * static_cast<double>(ticks_us.size() - 1))];
  };
  bench.counters["median_us"] = at(0.5);
  bench.counters["p99_us"] = at(0.99);
  bench.counters["max_us"] = ticks_us.back();
  bench.counters["qp_failures"] = controller.qpFailures();
}
BENCHMARK(BM_ControllerTickDoubleSupport)->Unit(benchmark::kMicrosecond)->MinTime(3.0);

}  // namespace

BENCHMARK_MAIN();
