// The control tick while walking forward at 0.2 m/s on hrp4like: the control layer's whole
// tick (control::VisualWalkingController: the kinematics of the solved state, the walk's
// references with the Herdt MPC every 0.1 s, the whole-body QP and the integration), in closed
// loop on the controller's own integrated state (no physics), as a scenario's loop calls it.
// FromSensors: the same tick from a real robot's readings (encoders, IMU, the feet's F/T
// sensors, made from the integrated state and the QP's contact wrenches), with the floating-base
// estimator and the stabiliser.
// Counters: median, p99 and max of the tick over the run (µs) and the steps taken.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "servowalk/control/visual_walking_controller.hpp"
#include "servowalk/model/forward_kinematics.hpp"
#include "servowalk/model/frames.hpp"
#include "servowalk/model/robot_module.hpp"
#include "servowalk/model/standing_pose.hpp"

namespace {

using Clock = std::chrono::steady_clock;
namespace control = servowalk::control;

double percentile(std::vector<double>& values, double share) {
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(share * static_cast<double>(values.size() - 1))];
}

// scenarios/walk_forward.yaml's settings on `robot`.
control::VisualWalkingSettings walkForward(const servowalk::model::RobotModule& robot) {
  control::VisualWalkingSettings settings;
  settings.whole_body.posture = {1.0, 0.1};
  servowalk::wbc::applyModuleTaskGains(robot, {"posture.stiffness", "posture.weight"},
                                       settings.whole_body);
  control::WalkingSettings& walking = settings.walking.emplace();
  walking.zmp_margin_x = 0.04;
  walking.zmp_weight = 10.0;
  walking.lateral_step_weight = 300.0;
  return settings;
}

// What ideal sensors read on `state` (`data`: its kinematics) with the floor's wrenches on the
// soles the QP found.
void readSensors(const servowalk::model::RobotModule& robot,
                 const servowalk::wbc::WholeBodyController& controller,
                 const servowalk::wbc::RobotState& state, servowalk::model::Data& data,
                 servowalk::wbc::SensorReadings& readings) {
  namespace model = servowalk::model;
  const model::Model& m = robot.model;
  model::forwardKinematics(m, data, state.q, state.v);
  readings.joint_positions = state.q.tail(m.njoints());
  readings.joint_velocities = state.v.tail(m.njoints());
  readings.imu.orientation =
      Eigen::Quaterniond(model::framePlacement(m, data, robot.sensors.imu).R);
  readings.imu.angular_velocity =
      model::frameVelocity(m, data, robot.sensors.imu, model::Reference::kLocal).tail<3>();
  for (int side = 0; side < 2; ++side) {
    readings.foot_wrenches[side] = servowalk::control::forceTorqueReading(
        robot, data, side, controller.qp().contactWrench(side));
  }
}

// Walks forward at 0.2 m/s from 0.5 s, timing `tick(controller, state, t)` (the controller's
// tick on what the robot reads of the integrated `state`), and reports the counters.
template <typename Tick>
void walk(benchmark::State& bench, const servowalk::model::RobotModule& robot,
          const control::VisualWalkingSettings& settings, Tick tick) {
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
    const double us = tick(controller, state, t);
    state.q = controller.wholeBody().integratedConfiguration();
    state.v = controller.wholeBody().integratedVelocity();
    if (tick_us.size() < tick_us.capacity()) {
      tick_us.push_back(us);
    }
  }
  bench.counters["median_us"] = percentile(tick_us, 0.5);
  bench.counters["p99_us"] = percentile(tick_us, 0.99);
  bench.counters["max_us"] = tick_us.back();
  bench.counters["steps"] = controller.walking()->generator().steps();
  bench.counters["qp_failures"] = controller.wholeBody().qpFailures();
  bench.counters["mpc_failures"] = controller.walking()->mpcFailures();
  if (const control::Stabilizer* stabilizer = controller.stabilizer()) {
    bench.counters["stabilizer_failures"] = stabilizer->distributionFailures();
  }
}

// The microseconds `call` takes.
template <typename Call>
double timed(Call call) {
  const Clock::time_point start = Clock::now();
  benchmark::DoNotOptimize(call());
  return std::chrono::duration<double, std::micro>(Clock::now() - start).count();
}

void BM_ControlTickWhileWalking(benchmark::State& bench) {
  const servowalk::model::RobotModule robot = servowalk::model::loadRobotModule(
      std::string(SERVOWALK_SOURCE_DIR) + "/robots/hrp4like/module.yaml");
  walk(bench, robot, walkForward(robot),
       [](control::VisualWalkingController& controller, const servowalk::wbc::RobotState& state,
          double t) { return timed([&] { return &controller.tick(state, t); }); });
}
BENCHMARK(BM_ControlTickWhileWalking)->Unit(benchmark::kMicrosecond)->MinTime(3.0);

void BM_ControlTickWhileWalkingFromSensors(benchmark::State& bench) {
  const servowalk::model::RobotModule robot = servowalk::model::loadRobotModule(
      std::string(SERVOWALK_SOURCE_DIR) + "/robots/hrp4like/module.yaml");
  control::VisualWalkingSettings settings = walkForward(robot);
  settings.stabilizer.emplace();
  servowalk::model::Data data(robot.model);
  servowalk::wbc::SensorReadings readings;
  const servowalk::vision::TargetObservation nothing_seen;
  walk(bench, robot, settings,
       [&](control::VisualWalkingController& controller, const servowalk::wbc::RobotState& state,
           double t) {
         readSensors(robot, controller.wholeBody(), state, data, readings);
         readings.stamp = t;
         return timed([&] { return &controller.tick(readings, nothing_seen, t); });
       });
}
BENCHMARK(BM_ControlTickWhileWalkingFromSensors)->Unit(benchmark::kMicrosecond)->MinTime(3.0);

}  // namespace

BENCHMARK_MAIN();
