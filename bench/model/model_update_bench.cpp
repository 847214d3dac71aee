// The full rigid-body model update of the HRP-4-class robot, ours and MuJoCo's equivalent on
// the same model (the oracle scene), in one binary. Report the medians of
//   model_update_bench --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <array>
#include <random>
#include <string>

#include "servowalk/model/center_of_mass.hpp"
#include "servowalk/model/configuration.hpp"
#include "servowalk/model/crba.hpp"
#include "servowalk/model/forward_kinematics.hpp"
#include "servowalk/model/frames.hpp"
#include "servowalk/model/rnea.hpp"
#include "servowalk/model/robot_module.hpp"
#include "servowalk/sim/mjcf_writer.hpp"
#include "servowalk/sim/simulation.hpp"

namespace {

using namespace servowalk;

using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// The robot, one random state (fixed seed) and the six task frames: soles, hands, torso, camera.
struct Fixture {
  Fixture()
      : module(model::loadRobotModule(std::string(SERVOWALK_SOURCE_DIR) +
                                      "/robots/hrp4like/module.yaml")),
        simulation(sim::writeOracleMjcf(module.model), "oracle scene") {
    std::mt19937 rng(42);
    std::normal_distribution<double> normal(0.0, 1.0);
    q = model::randomConfiguration(module.model, rng);
    v = Eigen::VectorXd::NullaryExpr(module.model.nv, [&] { return normal(rng); });
    frames = {module.left_foot.frame, module.right_foot.frame, module.left_hand, module.right_hand,
              module.torso,           module.camera.frame};
    simulation.setState(q, v);
  }

  model::RobotModule module;
  sim::Simulation simulation;
  Eigen::VectorXd q;
  Eigen::VectorXd v;
  std::array<int, 6> frames{};
};

Fixture& fixture() {
  static Fixture instance;
  return instance;
}

// Ours: FK to first order, 6 frame Jacobians, CRBA, nonlinear effects (RNEA at q̈ = 0), CoM and
// its Jacobian.
void BM_ServowalkModelUpdate(benchmark::State& state) {
  Fixture& f = fixture();
  const model::Model& model = f.module.model;
  model::Data data(model);
  model::Matrix6Xd J(6, model.nv);
  for (auto _ : state) {
    model::forwardKinematics(model, data, f.q, f.v);
    for (const int frame : f.frames) {
      model::frameJacobian(model, data, frame, model::Reference::kLocalWorldAligned, J);
      benchmark::DoNotOptimize(J.data());
    }
    model::crba(model, data);
    model::nonLinearEffects(model, data);
    model::centerOfMass(model, data);
    benchmark::DoNotOptimize(data.M.data());
    benchmark::DoNotOptimize(data.nle.data());
    benchmark::DoNotOptimize(data.J_com.data());
  }
}
BENCHMARK(BM_ServowalkModelUpdate);

// MuJoCo's equivalent: kinematics, CoM-frame quantities, composite inertia and the dense mass
// matrix, velocities, RNE without the inertial term (the bias forces).
void mujocoBundle(const mjModel* m, mjData* d, RowMajorMatrix& M, Eigen::VectorXd& bias) {
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_crb(m, d);
  mj_fullM(m, M.data(), d->qM);
  mj_comVel(m, d);
  mj_rne(m, d, 0, bias.data());
}

void BM_MujocoModelUpdate(benchmark::State& state) {
  Fixture& f = fixture();
  const mjModel* m = f.simulation.mujocoModel();
  mjData* d = f.simulation.mujocoData();
  RowMajorMatrix M(m->nv, m->nv);
  Eigen::VectorXd bias(m->nv);
  for (auto _ : state) {
    mujocoBundle(m, d, M, bias);
    benchmark::DoNotOptimize(M.data());
    benchmark::DoNotOptimize(bias.data());
  }
}
BENCHMARK(BM_MujocoModelUpdate);

// The same plus what ours also computes: the 6 frame Jacobians (mj_jac at the frame origins)
// and the CoM Jacobian (mj_jacSubtreeCom), for a like-for-like comparison.
void BM_MujocoModelUpdateWithJacobians(benchmark::State& state) {
  Fixture& f = fixture();
  const model::Model& model = f.module.model;
  const mjModel* m = f.simulation.mujocoModel();
  mjData* d = f.simulation.mujocoData();
  RowMajorMatrix M(m->nv, m->nv);
  RowMajorMatrix J(6, m->nv);
  RowMajorMatrix J_com(3, m->nv);
  Eigen::VectorXd bias(m->nv);
  for (auto _ : state) {
    mujocoBundle(m, d, M, bias);
    for (const int frame : f.frames) {
      const model::Frame& spec = model.frames[frame];
      const int body = spec.body + 1;
      const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R_world_body(d->xmat +
                                                                                        9 * body);
      const Eigen::Vector3d p_world_frame = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * body) +
                                            R_world_body * spec.X_body_frame.p;
      mj_jac(m, d, J.data(), J.data() + 3 * m->nv, p_world_frame.data(), body);
      benchmark::DoNotOptimize(J.data());
    }
    mj_jacSubtreeCom(m, d, J_com.data(), 1);
    benchmark::DoNotOptimize(J_com.data());
  }
}
BENCHMARK(BM_MujocoModelUpdateWithJacobians);

}  // namespace

BENCHMARK_MAIN();
