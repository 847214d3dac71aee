// The visual servoing tasks' update on the HRP-4-class robot: the IBVS gaze (camera frame Jacobian,
// L, L̇, J̇q̇) and the PBVS hand task (θu, L_θu, L̇_θu, J̇q̇), at a random moving state whose
// kinematics (forwardKinematics) are computed once, as the controller does before updating its
// tasks. Run: build/bench/vision/servowalk_vision_bench
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <random>

#include "servowalk/model/forward_kinematics.hpp"
#include "servowalk/model/robot_module.hpp"
#include "servowalk/vision/image_point_task.hpp"
#include "servowalk/vision/pbvs_task.hpp"

namespace {

using servowalk::model::Data;
using servowalk::model::RobotModule;

struct Fixture {
  RobotModule robot = servowalk::model::loadRobotModule(std::string(SERVOWALK_SOURCE_DIR) +
                                                        "/robots/hrp4like/module.yaml");
  Data data{robot.model};
  Eigen::VectorXd q = robot.half_sitting;
  Eigen::VectorXd v = Eigen::VectorXd::Zero(robot.model.nv);

  Fixture() {
    std::mt19937 rng(7);
    std::normal_distribution<double> gaussian(0.0, 0.3);
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      v[i] = gaussian(rng);
    }
    servowalk::model::forwardKinematics(robot.model, data, q, v);
  }
};

void BM_GazeTaskUpdate(benchmark::State& state) {
  Fixture f;
  servowalk::vision::ImagePointTask gaze(f.robot.model, f.robot.camera.frame);
  gaze.setTarget(Eigen::Vector3d(1.5, -0.4, 0.9), Eigen::Vector3d(0.0, 0.02, 0.0));
  for (auto _ : state) {
    gaze.update(f.robot.model, f.data, f.q, f.v);
    benchmark::DoNotOptimize(gaze.jdotQdot().data());
  }
}
BENCHMARK(BM_GazeTaskUpdate)->Unit(benchmark::kMicrosecond);

void BM_PbvsTaskUpdate(benchmark::State& state) {
  Fixture f;
  servowalk::vision::PbvsTask pbvs(f.robot.model, f.robot.right_hand);
  servowalk::model::SE3 target;
  target.p = Eigen::Vector3d(0.45, -0.1, 1.0);
  target.R = Eigen::AngleAxisd(2.0, Eigen::Vector3d(0.3, 0.5, 0.8).normalized()).toRotationMatrix();
  servowalk::model::Vector6d v_target = servowalk::model::Vector6d::Zero();
  v_target[1] = 0.02;
  pbvs.setTarget(target, v_target);
  for (auto _ : state) {
    pbvs.update(f.robot.model, f.data, f.q, f.v);
    benchmark::DoNotOptimize(pbvs.jdotQdot().data());
  }
}
BENCHMARK(BM_PbvsTaskUpdate)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
