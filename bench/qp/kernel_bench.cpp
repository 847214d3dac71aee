// The qp layer's dense kernels against the Eigen routines they replace, at the sizes of the
// benchmarks' QPs (38: the controller's accelerations, 45: the real controller's free
// variables, 70: a dense controller-sized H).
#include <benchmark/benchmark.h>

#include <Eigen/Cholesky>
#include <random>

#include "servowalk/qp/cholesky.hpp"

namespace servowalk::qp {
namespace {

Eigen::MatrixXd randomPositiveDefinite(int n) {
  std::mt19937 rng(1);
  std::normal_distribution<double> normal;
  const Eigen::MatrixXd B = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return normal(rng); });
  Eigen::MatrixXd H = B * B.transpose();
  H.diagonal().array() += 0.1;
  return H;
}

void BM_CholeskyEigenLlt(benchmark::State& state) {
  const Eigen::MatrixXd H = randomPositiveDefinite(static_cast<int>(state.range(0)));
  Eigen::MatrixXd L = H;
  for (auto _ : state) {
    L = H;
    const Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>, Eigen::Lower> llt(L);
    benchmark::DoNotOptimize(llt.info());
  }
}

void BM_CholeskyInPlace(benchmark::State& state) {
  const Eigen::MatrixXd H = randomPositiveDefinite(static_cast<int>(state.range(0)));
  Eigen::MatrixXd L = H;
  for (auto _ : state) {
    L = H;
    benchmark::DoNotOptimize(choleskyInPlace(L));
  }
}

BENCHMARK(BM_CholeskyEigenLlt)->Arg(38)->Arg(45)->Arg(70)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CholeskyInPlace)->Arg(38)->Arg(45)->Arg(70)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace servowalk::qp

BENCHMARK_MAIN();
