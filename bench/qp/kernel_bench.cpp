// The qp layer's dense kernels against the Eigen routines they replace, at the sizes of the
// benchmarks' QPs (38: the controller's accelerations, 45: the real controller's free
// variables, 70: a dense controller-sized H; 44 and 40: the normals of their warm starts).
#include <benchmark/benchmark.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <random>

#include "random_problems.hpp"
#include "servowalk/qp/aligned_products.hpp"
#include "servowalk/qp/cholesky.hpp"
#include "servowalk/qp/padding.hpp"
#include "servowalk/qp/triangular_inverse.hpp"
#include "servowalk/qp/triangular_solve.hpp"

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
  const Eigen::MatrixXd H =
      testing::paddedCopy(randomPositiveDefinite(static_cast<int>(state.range(0))));
  Eigen::MatrixXd L = H;
  for (auto _ : state) {
    L = H;
    benchmark::DoNotOptimize(choleskyInPlace(L, H.cols()));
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
  Eigen::MatrixXd L = testing::paddedCopy(randomPositiveDefinite(n));
  benchmark::DoNotOptimize(choleskyInPlace(L, n));
  return L.topRows(n);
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

// L⁻¹N for q normals over n = 70 variables with H dense on its first `dense` (the range-space
// factor of a warm start, range_space_solver.hpp): Eigen's triangular solve, by blocks of 32
// rows as the solver called it before, against the blocked solve on padded columns.
struct TriangularSolveCase {
  Eigen::MatrixXd L;
  Eigen::Index dense;
  Eigen::MatrixXd N;
};

TriangularSolveCase triangularSolveCase(const benchmark::State& state) {
  constexpr int n = 70;
  const auto dense = static_cast<int>(state.range(0));
  Eigen::MatrixXd H = testing::paddedCopy(Eigen::MatrixXd::Identity(n, n));
  H.topLeftCorner(dense, dense) = randomPositiveDefinite(dense);
  const Eigen::Index k = choleskyInPlace(H, n);
  return {H.topRows(n), k, Eigen::MatrixXd::Random(n, state.range(1))};
}

void BM_TriangularSolveEigen(benchmark::State& state) {
  const TriangularSolveCase c = triangularSolveCase(state);
  constexpr Eigen::Index kBlock = 32;
  Eigen::MatrixXd X = c.N;
  for (auto _ : state) {
    X = c.N;
    for (Eigen::Index k = 0; k < c.dense; k += kBlock) {
      const Eigen::Index b = std::min(kBlock, c.dense - k);
      c.L.block(k, k, b, b).triangularView<Eigen::Lower>().solveInPlace(X.middleRows(k, b));
      const Eigen::Index rest = c.dense - k - b;
      X.middleRows(k + b, rest).noalias() -= c.L.block(k + b, k, rest, b) * X.middleRows(k, b);
    }
    const Eigen::Index tail = c.L.rows() - c.dense;
    X.bottomRows(tail).array().colwise() /= c.L.diagonal().tail(tail).array();
    benchmark::DoNotOptimize(X.data());
  }
}

void BM_TriangularSolvePadded(benchmark::State& state) {
  const TriangularSolveCase c = triangularSolveCase(state);
  const Eigen::Index n = c.L.rows();
  const Eigen::Index q = c.N.cols();
  Eigen::MatrixXd X = Eigen::MatrixXd::Zero(paddedSize(static_cast<int>(n)), q);
  Eigen::MatrixXd panel(X.rows(), kPaddedRows);
  const Eigen::VectorXd inverse_diagonal = c.L.diagonal().cwiseInverse();
  for (auto _ : state) {
    X.topRows(n) = c.N;
    solveLowerInPlace(c.L, c.dense, inverse_diagonal, X, q, panel);
    benchmark::DoNotOptimize(X.data());
  }
}

// One vector through R (q × q upper, in 70 × 70 storage as the range-space solver keeps it),
// R z = b for range(1) = 0 and Rᵀ z = b for 1: Eigen's triangular solve against the blocked
// substitution (triangular_solve.hpp).
struct VectorSolveCase {
  Eigen::MatrixXd R;
  Eigen::VectorXd inverse_diagonal;
  Eigen::VectorXd b;
};

VectorSolveCase vectorSolveCase(const benchmark::State& state) {
  const auto q = static_cast<int>(state.range(0));
  Eigen::MatrixXd H = randomPositiveDefinite(70);
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(70, 70);
  R.topLeftCorner(q, q) = Eigen::LLT<Eigen::MatrixXd>(H.topLeftCorner(q, q)).matrixL().transpose();
  return {R, R.diagonal().head(q).cwiseInverse(), Eigen::VectorXd::Random(q)};
}

void BM_TriangularSolveVectorEigen(benchmark::State& state) {
  const VectorSolveCase c = vectorSolveCase(state);
  const auto R = c.R.topLeftCorner(c.b.size(), c.b.size()).triangularView<Eigen::Upper>();
  Eigen::VectorXd z = c.b;
  for (auto _ : state) {
    z = c.b;
    if (state.range(1) == 0) {
      R.solveInPlace(z);
    } else {
      R.transpose().solveInPlace(z);
    }
    benchmark::DoNotOptimize(z.data());
  }
}

void BM_TriangularSolveVector(benchmark::State& state) {
  const VectorSolveCase c = vectorSolveCase(state);
  const auto R = c.R.topLeftCorner(c.b.size(), c.b.size());
  Eigen::VectorXd z = c.b;
  for (auto _ : state) {
    z = c.b;
    solveTriangularVector(R, Triangle::kUpper, state.range(1) != 0, c.inverse_diagonal, z);
    benchmark::DoNotOptimize(z.data());
  }
}

// A G&I step's products stream J (72 × 70 doubles, 40 KB) and C's rows: bytes read per second
// beside a plain sum's. They read about as fast as the sum, yet reading J₂ once less per step
// did not make a step faster (docs/qp.md, sessions 10 and 11).
void BM_ReadBandwidth(benchmark::State& state) {
  const Eigen::VectorXd v = Eigen::VectorXd::Random(state.range(0));
  for (auto _ : state) {
    benchmark::DoNotOptimize(v.sum());
  }
  state.SetBytesProcessed(state.iterations() * state.range(0) * 8);
}

// d = Jᵀn over all of J: 70 columns of 72 rows.
void BM_ColumnDots(benchmark::State& state) {
  const Eigen::MatrixXd J = Eigen::MatrixXd::Random(72, 70);
  const Eigen::VectorXd n = Eigen::VectorXd::Random(72);
  Eigen::VectorXd d(70);
  for (auto _ : state) {
    multiplyAlignedTranspose(J, 0, 0, 72, n.data(), 1.0, d);
    benchmark::DoNotOptimize(d.data());
  }
  state.SetBytesProcessed(state.iterations() * J.size() * 8);
}

// C x for `rows` padded rows of `h` entries (the controller-shaped C: 32 rows over all 72
// variables, 118 over the first 40; 150 × 72 does not fit the L1 cache).
void BM_RowDots(benchmark::State& state) {
  const auto rows = state.range(0);
  const auto h = state.range(1);
  const RowMajorMatrix C = RowMajorMatrix::Random(rows, 72);
  const Eigen::VectorXd x = Eigen::VectorXd::Random(72);
  Eigen::VectorXd y(rows);
  for (auto _ : state) {
    multiplyAlignedRows(C, 0, 0, h, x.data(), y);
    benchmark::DoNotOptimize(y.data());
  }
  state.SetBytesProcessed(state.iterations() * rows * h * 8);
}

BENCHMARK(BM_ReadBandwidth)->Arg(5040)->Arg(10800)->Arg(1048576);  // J, C, 8 MB
BENCHMARK(BM_ColumnDots);
BENCHMARK(BM_RowDots)->Args({32, 72})->Args({118, 40})->Args({150, 72});
BENCHMARK(BM_TriangularSolveEigen)->Args({38, 44})->Args({45, 40})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TriangularSolvePadded)->Args({38, 44})->Args({45, 40})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TriangularSolveVectorEigen)->ArgsProduct({{38, 44}, {0, 1}});
BENCHMARK(BM_TriangularSolveVector)->ArgsProduct({{38, 44}, {0, 1}});
BENCHMARK(BM_CholeskyEigenLlt)->Arg(38)->Arg(45)->Arg(70)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CholeskyInPlace)->Arg(38)->Arg(45)->Arg(70)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_InverseRecursive)->Arg(36)->Arg(40)->Arg(70)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_InverseByColumns)->Arg(36)->Arg(40)->Arg(70)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace servowalk::qp

BENCHMARK_MAIN();
