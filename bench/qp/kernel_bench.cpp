// The qp layer's dense kernels against the Eigen routines they replace, at the sizes of the
// benchmarks' QPs (38: the controller's accelerations, 45: the real controller's free
// variables, 70: a dense controller-sized H).
#include <benchmark/benchmark.h>

#include <Eigen/Cholesky>
#include <random>

#include "servowalk/qp/cholesky.hpp"
#include "servowalk/qp/triangular_inverse.hpp"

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

// L⁻ᵀ as the solver formed it before: recursive on 2×2 blocks, [A 0; B C]⁻ᵀ =
// [A⁻ᵀ −A⁻ᵀBᵀC⁻ᵀ; 0 C⁻ᵀ], through Eigen's triangular products, columns solved below 16.
void invertRecursively(const Eigen::Ref<const Eigen::MatrixXd>& L, Eigen::Ref<Eigen::MatrixXd> U,
                       Eigen::Ref<Eigen::MatrixXd> workspace) {
  const Eigen::Index n = L.rows();
  if (n <= 16) {
    U.setZero();
    for (Eigen::Index j = 0; j < n; ++j) {
      auto column = U.col(j).head(j + 1);
      column(j) = 1.0;
      L.topLeftCorner(j + 1, j + 1).triangularView<Eigen::Lower>().transpose().solveInPlace(column);
    }
    return;
  }
  const Eigen::Index h = n / 2;
  const Eigen::Index k = n - h;
  invertRecursively(L.topLeftCorner(h, h), U.topLeftCorner(h, h), workspace);
  invertRecursively(L.bottomRightCorner(k, k), U.bottomRightCorner(k, k), workspace);
  U.bottomLeftCorner(k, h).setZero();
  auto product = workspace.topLeftCorner(h, k);
  product.noalias() = L.bottomLeftCorner(k, h).transpose() *
                      U.bottomRightCorner(k, k).triangularView<Eigen::Upper>();
  auto corner = U.topRightCorner(h, k);
  corner.noalias() = U.topLeftCorner(h, h).triangularView<Eigen::Upper>() * product;
  corner = -corner;
}

Eigen::MatrixXd factorOf(int n) {
  Eigen::MatrixXd L = randomPositiveDefinite(n);
  benchmark::DoNotOptimize(choleskyInPlace(L));
  return L;
}

void BM_InverseRecursive(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Eigen::MatrixXd L = factorOf(n);
  Eigen::MatrixXd U(n, n);
  Eigen::MatrixXd workspace((n + 1) / 2, (n + 1) / 2);
  for (auto _ : state) {
    invertRecursively(L, U, workspace);
    benchmark::DoNotOptimize(U.data());
  }
}

void BM_InverseByColumns(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Eigen::MatrixXd L = factorOf(n);
  Eigen::MatrixXd U(n, n);
  for (auto _ : state) {
    invertTransposedLower(L, U);
    benchmark::DoNotOptimize(U.data());
  }
}

BENCHMARK(BM_CholeskyEigenLlt)->Arg(38)->Arg(45)->Arg(70)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CholeskyInPlace)->Arg(38)->Arg(45)->Arg(70)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_InverseRecursive)->Arg(36)->Arg(40)->Arg(70)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_InverseByColumns)->Arg(36)->Arg(40)->Arg(70)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace servowalk::qp

BENCHMARK_MAIN();
