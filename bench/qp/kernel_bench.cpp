// The qp layer's hand-written kernels against the Eigen routines they replace, at the sizes of
// the benchmarks' QPs (38: the controller's accelerations, 45: the real controller's free
// variables, 70: a dense controller-sized H; 44 and 40: the normals of their warm starts).
#include <benchmark/benchmark.h>

#include <Eigen/Cholesky>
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

Eigen::MatrixXd factorOf(int n) {
  Eigen::MatrixXd L = testing::paddedCopy(randomPositiveDefinite(n));
  benchmark::DoNotOptimize(choleskyInPlace(L, n));
  return L.topRows(n);
}

// L⁻ᵀ: Eigen's triangular solve of Lᵀ U = I against the product by columns
// (triangular_inverse.hpp).
void BM_InverseEigen(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Eigen::MatrixXd L = factorOf(n);
  Eigen::MatrixXd U(n, n);
  for (auto _ : state) {
    U.setIdentity();
    L.triangularView<Eigen::Lower>().transpose().solveInPlace(U);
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
// factor of a warm start, range_space_solver.hpp): Eigen's triangular solve on the dense block
// against the blocked solve on padded columns.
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
  Eigen::MatrixXd X = c.N;
  for (auto _ : state) {
    X = c.N;
    c.L.topLeftCorner(c.dense, c.dense)
        .triangularView<Eigen::Lower>()
        .solveInPlace(X.topRows(c.dense));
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

// d = Jᵀn over all of J (70 columns of 72 padded rows): Eigen's product against the
// fixed-length dots (aligned_products.hpp).
void BM_ColumnDotsEigen(benchmark::State& state) {
  const Eigen::MatrixXd J = Eigen::MatrixXd::Random(72, 70);
  const Eigen::VectorXd n = Eigen::VectorXd::Random(72);
  Eigen::VectorXd d(70);
  for (auto _ : state) {
    d.noalias() = J.transpose() * n;
    benchmark::DoNotOptimize(d.data());
  }
}

void BM_ColumnDots(benchmark::State& state) {
  const Eigen::MatrixXd J = Eigen::MatrixXd::Random(72, 70);
  const Eigen::VectorXd n = Eigen::VectorXd::Random(72);
  Eigen::VectorXd d(70);
  for (auto _ : state) {
    multiplyAlignedTranspose(J, 0, 0, 72, n.data(), 1.0, d);
    benchmark::DoNotOptimize(d.data());
  }
}

// C x for `rows` padded rows of 72 entries (the real controller's 48 rows; the controller-shaped
// C's 150, which do not fit the L1 cache): Eigen's product against the fixed-length dots.
void BM_RowDotsEigen(benchmark::State& state) {
  const RowMajorMatrix C = RowMajorMatrix::Random(state.range(0), 72);
  const Eigen::VectorXd x = Eigen::VectorXd::Random(72);
  Eigen::VectorXd y(C.rows());
  for (auto _ : state) {
    y.noalias() = C * x;
    benchmark::DoNotOptimize(y.data());
  }
}

void BM_RowDots(benchmark::State& state) {
  const RowMajorMatrix C = RowMajorMatrix::Random(state.range(0), 72);
  const Eigen::VectorXd x = Eigen::VectorXd::Random(72);
  Eigen::VectorXd y(C.rows());
  for (auto _ : state) {
    multiplyAlignedRows(C, 0, 0, 72, x.data(), y);
    benchmark::DoNotOptimize(y.data());
  }
}

BENCHMARK(BM_ColumnDotsEigen);
BENCHMARK(BM_ColumnDots);
BENCHMARK(BM_RowDotsEigen)->Arg(48)->Arg(150);
BENCHMARK(BM_RowDots)->Arg(48)->Arg(150);
BENCHMARK(BM_TriangularSolveEigen)->Args({38, 44})->Args({45, 40})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TriangularSolvePadded)->Args({38, 44})->Args({45, 40})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TriangularSolveVectorEigen)->ArgsProduct({{38, 44}, {0, 1}});
BENCHMARK(BM_TriangularSolveVector)->ArgsProduct({{38, 44}, {0, 1}});
BENCHMARK(BM_CholeskyEigenLlt)->Arg(38)->Arg(45)->Arg(70)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CholeskyInPlace)->Arg(38)->Arg(45)->Arg(70)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_InverseEigen)->Arg(36)->Arg(40)->Arg(70)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_InverseByColumns)->Arg(36)->Arg(40)->Arg(70)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace servowalk::qp

BENCHMARK_MAIN();
