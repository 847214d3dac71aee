#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "random_problems.hpp"
#include "servowalk/qp/dual_active_set_solver.hpp"
#include "shaped_problems.hpp"

namespace servowalk::qp {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Relative KKT residuals; see kkt_random_test.cpp for the reason of the value.
constexpr double kKktTolerance = 1e-9;

Eigen::MatrixXd gaussian(std::mt19937& rng, Eigen::Index rows, Eigen::Index cols) {
  std::normal_distribution<double> normal;
  return Eigen::MatrixXd::NullaryExpr(rows, cols, [&] { return normal(rng); });
}

Eigen::MatrixXd randomPositiveDefinite(std::mt19937& rng, int n) {
  const Eigen::MatrixXd M = gaussian(rng, n, n);
  return M.transpose() * M / n + 0.1 * Eigen::MatrixXd::Identity(n, n);
}

// Symmetric with eigenvalues 1 … 10^-log10_condition, logarithmically spaced.
Eigen::MatrixXd withCondition(std::mt19937& rng, int n, double log10_condition) {
  const Eigen::MatrixXd Q = gaussian(rng, n, n).householderQr().householderQ();
  const Eigen::VectorXd eigenvalues =
      Eigen::VectorXd::LinSpaced(n, 0.0, -log10_condition).unaryExpr([](double e) {
        return std::pow(10.0, e);
      });
  return Q * eigenvalues.asDiagonal() * Q.transpose();
}

testing::RandomProblemShape shapeOf(const Dimensions& dimensions) {
  testing::RandomProblemShape shape;
  shape.dimensions = dimensions;
  return shape;
}

const Result& solveExpectingOptimal(DualActiveSetSolver& solver, const Problem& problem) {
  const Result& result = solver.solve(problem);
  EXPECT_EQ(result.status, Status::kOptimal) << toString(result.status);
  EXPECT_LE(testing::kktResiduals(problem, result).worst(), kKktTolerance);
  return result;
}

TEST(DualActiveSetSolver, EqualityOnlyMatchesTheKktLinearSystem) {
  std::mt19937 rng(11);
  const Dimensions d{20, 8, 0};
  Problem p(d);
  p.H = randomPositiveDefinite(rng, 20);
  p.g = gaussian(rng, 20, 1);
  p.A = gaussian(rng, 8, 20);
  p.b = gaussian(rng, 8, 1);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(28, 28);
  K << p.H, -p.A.transpose(), p.A, Eigen::MatrixXd::Zero(8, 8);
  Eigen::VectorXd rhs(28);
  rhs << -p.g, p.b;
  const Eigen::VectorXd expected = K.fullPivLu().solve(rhs);
  DualActiveSetSolver solver(d);
  const Result& result = solveExpectingOptimal(solver, p);
  // The KKT matrix here has a condition number near 1e3: 1e-10 is round-off with margin.
  EXPECT_LE((result.x - expected.head(20)).lpNorm<Eigen::Infinity>(), 1e-10);
  EXPECT_LE((result.y_equality - expected.tail(8)).lpNorm<Eigen::Infinity>(), 1e-10);
}

TEST(DualActiveSetSolver, BoundsOnlyWithDiagonalHessianClampsTheUnconstrainedMinimiser) {
  std::mt19937 rng(12);
  const Dimensions d{30, 0, 0};
  Problem p(d);
  const Eigen::VectorXd h = gaussian(rng, 30, 1).cwiseAbs().array() + 0.5;
  p.H = h.asDiagonal();
  p.g = 3.0 * gaussian(rng, 30, 1);
  p.x_lower.setConstant(-1.0);
  p.x_upper.setConstant(1.0);
  DualActiveSetSolver solver(d);
  const Result& result = solveExpectingOptimal(solver, p);
  const Eigen::VectorXd expected = (-p.g.array() / h.array()).cwiseMax(-1.0).cwiseMin(1.0);
  EXPECT_LE((result.x - expected).lpNorm<Eigen::Infinity>(), 1e-14);
  const Eigen::VectorXd expected_y = h.cwiseProduct(expected) + p.g;
  EXPECT_LE((result.y_bound - expected_y).lpNorm<Eigen::Infinity>(), 1e-13);
}

// min ½‖x − x₀‖² subject to x ≤ u, with x₀_i and u_i in turn from `pairs` (one row per pair).
Problem upperLimitedProblem(const std::vector<std::array<double, 2>>& pairs, int rows) {
  const Dimensions d{rows, 0, rows};
  Problem p(d);
  p.H.setIdentity();
  p.C.setIdentity();
  p.l.setConstant(-kInfinity);
  for (int i = 0; i < rows; ++i) {
    p.g(i) = -pairs[i % pairs.size()][0];
    p.u(i) = pairs[i % pairs.size()][1];
  }
  return p;
}

// G&I's pricing runs in single precision, where 1 ± 2⁻³⁰ is 1: x₀_i = 1 + 2⁻³⁰ above
// u_i = 1 + 2⁻³¹ (violated by 4.7e-10, above the 1e-10 tolerance) looks feasible there, and
// x₀_i = 1 − 2⁻³⁰ below u_i = 1 − 2⁻³¹ looks violated. The first kind must enter, found by the
// pass in double once single precision finds nothing more; the second must not, though single
// precision picks it. Rows violated by 1 are there too, so that single precision picks
// constraints that are violated first.
TEST(DualActiveSetSolver, DecidesViolationsInDoubleWhenSinglePrecisionMisjudgesThem) {
  constexpr int kRows = 24;
  const std::array<double, 2> hidden{1.0 + 0x1p-30, 1.0 + 0x1p-31};
  const std::array<double, 2> seeming{1.0 - 0x1p-30, 1.0 - 0x1p-31};
  const std::array<double, 2> plain{2.0, 1.0};
  for (const auto& pairs : {std::vector{hidden, plain}, std::vector{seeming, plain}}) {
    const Problem p = upperLimitedProblem(pairs, kRows);
    DualActiveSetSolver solver(p.dimensions());
    const Result& result = solveExpectingOptimal(solver, p);
    const Eigen::VectorXd expected = (-p.g).cwiseMin(p.u);
    EXPECT_EQ(result.x, expected);
    const auto entered = (expected.array() < -p.g.array()).count();
    EXPECT_EQ(result.active_set.size(), static_cast<std::size_t>(entered));
  }
}

TEST(DualActiveSetSolver, SkipsRedundantEqualities) {
  std::mt19937 rng(13);
  const Dimensions d{12, 5, 6};
  Problem p = testing::randomFeasibleProblem(rng, shapeOf(d));
  p.A.row(3) = p.A.row(0);                     // duplicate
  p.A.row(4) = 2.0 * p.A.row(1) - p.A.row(2);  // combination
  p.b(3) = p.b(0);
  p.b(4) = 2.0 * p.b(1) - p.b(2);
  DualActiveSetSolver solver(d);
  const Result& result = solveExpectingOptimal(solver, p);
  EXPECT_EQ(result.y_equality(3), 0.0);
  EXPECT_EQ(result.y_equality(4), 0.0);
}

TEST(DualActiveSetSolver, ReportsInconsistentEqualitiesAsInfeasible) {
  std::mt19937 rng(14);
  const Dimensions d{12, 4, 6};
  Problem p = testing::randomFeasibleProblem(rng, shapeOf(d));
  p.A.row(3) = p.A.row(0) + p.A.row(1);
  p.b(3) = p.b(0) + p.b(1) + 1e-3;
  DualActiveSetSolver solver(d);
  EXPECT_EQ(solver.solve(p).status, Status::kInfeasible);
}

// A vertex x* where 2n constraints meet: n of them with positive multipliers, n more through
// the same point (duplicates, multiples and combinations of the first) with zero multiplier.
TEST(DualActiveSetSolver, SolvesDegenerateVertexWithManyDependentActiveConstraints) {
  for (unsigned seed = 0; seed < 50; ++seed) {
    std::mt19937 rng(seed);
    constexpr int n = 15;
    const Dimensions d{n, 0, 3 * n};
    Problem p(d);
    p.H = randomPositiveDefinite(rng, n);
    const Eigen::VectorXd x_star = gaussian(rng, n, 1);
    const Eigen::MatrixXd basis = gaussian(rng, n, n);
    p.C.topRows(n) = basis;
    p.C.middleRows(n, n) = basis.colwise().reverse() * 3.0;      // scaled duplicates
    p.C.bottomRows(n) = gaussian(rng, n, n).cwiseAbs() * basis;  // positive combinations
    p.l = p.C * x_star;
    const Eigen::VectorXd y = gaussian(rng, n, 1).cwiseAbs().array() + 0.1;
    p.g = basis.transpose() * y - p.H * x_star;
    DualActiveSetSolver solver(d);
    const Result& result = solveExpectingOptimal(solver, p);
    EXPECT_LE((result.x - x_star).lpNorm<Eigen::Infinity>(), 1e-9) << "seed " << seed;
  }
}

TEST(DualActiveSetSolver, SolvesProblemsWithDuplicatedAndDependentRows) {
  for (unsigned seed = 0; seed < 200; ++seed) {
    std::mt19937 rng(seed);
    const Dimensions d{20, 4, 40};
    Problem p = testing::randomFeasibleProblem(rng, shapeOf(d));
    for (int i = 0; i < 10; ++i) {
      const double scale = 1.0 + i % 3;  // exact and scaled duplicates
      p.C.row(20 + i) = scale * p.C.row(i);
      p.l(20 + i) = scale * p.l(i);
      p.u(20 + i) = scale * p.u(i);
      p.C.row(30 + i) = p.C.row(i) + p.C.row(i + 10);  // dependent, non-binding bounds
      p.l(30 + i) = -kInfinity;
      p.u(30 + i) = kInfinity;
    }
    DualActiveSetSolver solver(d);
    const Result& result = solver.solve(p);
    ASSERT_EQ(result.status, Status::kOptimal) << "seed " << seed;
    ASSERT_LE(testing::kktResiduals(p, result).worst(), kKktTolerance) << "seed " << seed;
  }
}

TEST(DualActiveSetSolver, DetectsInfeasibleProblems) {
  for (unsigned seed = 0; seed < 300; ++seed) {
    std::mt19937 rng(seed);
    const int n = 1 + seed % 40;
    Dimensions d = testing::randomDimensions(rng, n);
    d.inequalities += 2;
    Problem p = testing::randomFeasibleProblem(rng, shapeOf(d));
    // Two rows that no x satisfies together: c x ≥ t and (−2 c) x ≥ −2 t + 1, with c a
    // combination of rows of the problem so that it interacts with the other constraints.
    const Eigen::RowVectorXd c = gaussian(rng, 1, n);
    const double t = std::normal_distribution<double>()(rng);
    p.C.row(d.inequalities - 2) = c;
    p.l(d.inequalities - 2) = t;
    p.u(d.inequalities - 2) = kInfinity;
    p.C.row(d.inequalities - 1) = -2.0 * c;
    p.l(d.inequalities - 1) = -2.0 * t + 1.0;
    p.u(d.inequalities - 1) = kInfinity;
    DualActiveSetSolver solver(d);
    EXPECT_EQ(solver.solve(p).status, Status::kInfeasible) << "seed " << seed;
  }
}

TEST(DualActiveSetSolver, DetectsEqualitiesOutsideTheBounds) {
  Problem p({2, 1, 0});
  p.A << 1.0, 1.0;
  p.b << 3.0;
  p.x_lower.setConstant(-1.0);
  p.x_upper.setConstant(1.0);
  DualActiveSetSolver solver(p.dimensions());
  EXPECT_EQ(solver.solve(p).status, Status::kInfeasible);
}

// The seed-th of 100 random feasible problems of 5–64 variables with cond(H) = 1e8.
Problem problemWithCondition1e8(unsigned seed) {
  std::mt19937 rng(seed);
  const int n = 5 + static_cast<int>(seed % 60);
  Problem p = testing::randomFeasibleProblem(rng, shapeOf(testing::randomDimensions(rng, n)));
  p.H = withCondition(rng, n, 8.0);
  return p;
}

TEST(DualActiveSetSolver, SatisfiesKktWithHessianOfCondition1e8) {
  for (unsigned seed = 0; seed < 100; ++seed) {
    const Problem p = problemWithCondition1e8(seed);
    DualActiveSetSolver solver(p.dimensions());
    const Result& result = solver.solve(p);
    ASSERT_EQ(result.status, Status::kOptimal) << "seed " << seed;
    ASSERT_LE(testing::kktResiduals(p, result).worst(), kKktTolerance) << "seed " << seed;
  }
}

// The same problems warm-started from their own optimal sets: the range-space path refines
// Nᵀx = b only while an active constraint misses the tolerance, so its answer must meet the
// same KKT bound when H is this ill-conditioned.
TEST(DualActiveSetSolver, WarmStartSatisfiesKktWithHessianOfCondition1e8) {
  int verified = 0;
  for (unsigned seed = 0; seed < 100; ++seed) {
    const Problem p = problemWithCondition1e8(seed);
    DualActiveSetSolver cold(p.dimensions());
    const std::vector<ActiveConstraint> active_set = cold.solve(p).active_set;
    DualActiveSetSolver warm(p.dimensions());
    const Result& result = warm.solve(p, active_set);
    ASSERT_EQ(result.status, Status::kOptimal) << "seed " << seed;
    ASSERT_LE(testing::kktResiduals(p, result).worst(), kKktTolerance) << "seed " << seed;
    verified += result.warm_start_verified ? 1 : 0;
  }
  EXPECT_EQ(verified, 100);  // each on the range-space path, none left to G&I
}

TEST(DualActiveSetSolver, ReportsSemidefiniteAndIndefiniteHessiansAsNotConvex) {
  std::mt19937 rng(15);
  const Dimensions d{10, 2, 10};
  Problem p = testing::randomFeasibleProblem(rng, shapeOf(d));
  const Eigen::MatrixXd M = gaussian(rng, 6, 10);
  DualActiveSetSolver solver(d);
  p.H = M.transpose() * M;  // rank 6
  EXPECT_EQ(solver.solve(p).status, Status::kNotConvex);
  p.H.setZero();  // a linear program
  EXPECT_EQ(solver.solve(p).status, Status::kNotConvex);
  p.H = -Eigen::MatrixXd::Identity(10, 10);
  EXPECT_EQ(solver.solve(p).status, Status::kNotConvex);
  EXPECT_FALSE(solver.result().x.hasNaN());
}

TEST(DualActiveSetSolver, RegularisationSolvesSemidefiniteProblems) {
  std::mt19937 rng(16);
  const Dimensions d{10, 2, 10};
  Problem p = testing::randomFeasibleProblem(rng, shapeOf(d));
  p.x_lower.setConstant(-3.0);  // bounded, so the regularised minimiser stays bounded
  p.x_upper.setConstant(3.0);
  const Eigen::MatrixXd M = gaussian(rng, 6, 10);
  p.H = M.transpose() * M;
  Options options;
  options.regularisation = 1e-6;
  DualActiveSetSolver solver(d, options);
  const Result& result = solver.solve(p);
  ASSERT_EQ(result.status, Status::kOptimal);
  Problem regularised = p;
  regularised.H.diagonal().array() += options.regularisation;
  EXPECT_LE(testing::kktResiduals(regularised, result).worst(), kKktTolerance);
  // Against the semidefinite problem itself, stationarity is off by regularisation·‖x‖ only.
  EXPECT_LE(testing::kktResiduals(p, result).stationarity, 10 * options.regularisation);
}

// The objective is ½xᵀHx + gᵀx of the problem as given (H's lower triangle, without the
// regularisation), however the solver computes it: against Eigen's product with the
// symmetric H, with and without regularisation, on dense and controller-structured H.
TEST(DualActiveSetSolver, ReportsTheObjectiveOfTheProblemAsGiven) {
  std::mt19937 rng(17);
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 1 + trial * 3;
    Problem p = trial % 2 == 0 ? testing::randomFeasibleProblem(
                                     rng, shapeOf(testing::randomDimensions(rng, n)))
                               : testing::controllerProblem(trial, 0.01, 1);
    p.H.triangularView<Eigen::StrictlyUpper>().setConstant(1e3);  // never read
    for (const double regularisation : {0.0, 1e-3}) {
      Options options;
      options.regularisation = regularisation;
      DualActiveSetSolver solver(p.dimensions(), options);
      const Result& result = solver.solve(p);
      ASSERT_EQ(result.status, Status::kOptimal) << "trial " << trial;
      const Eigen::MatrixXd H = p.H.selfadjointView<Eigen::Lower>();
      const double expected = 0.5 * result.x.dot(H * result.x) + p.g.dot(result.x);
      const double scale =
          1.0 + 0.5 * std::abs(result.x.dot(H * result.x)) + std::abs(p.g.dot(result.x));
      EXPECT_NEAR(result.objective, expected, 1e-12 * scale)
          << "trial " << trial << ", ρ " << regularisation;
    }
  }
}

TEST(DualActiveSetSolver, StopsAtTheIterationLimit) {
  std::mt19937 rng(17);
  const Dimensions d{30, 5, 60};
  const Problem p = testing::randomFeasibleProblem(rng, shapeOf(d));
  DualActiveSetSolver solver(d);
  const int needed = solver.solve(p).iterations;
  ASSERT_GT(needed, 6);
  solver.options().max_iterations = needed - 1;
  EXPECT_EQ(solver.solve(p).status, Status::kIterationLimit);
  EXPECT_EQ(solver.result().iterations, needed - 1);
  solver.options().max_iterations = 3;  // stops inside the equality phase
  EXPECT_EQ(solver.solve(p).status, Status::kIterationLimit);
}

TEST(DualActiveSetSolver, RejectsInvalidInput) {
  std::mt19937 rng(18);
  const Dimensions d{6, 2, 4};
  const Problem valid = testing::randomFeasibleProblem(rng, shapeOf(d));
  DualActiveSetSolver solver(d);
  ASSERT_EQ(solver.solve(valid).status, Status::kOptimal);
  const auto expectInvalid = [&](const char* what, auto&& corrupt) {
    Problem p = valid;
    corrupt(p);
    EXPECT_EQ(solver.solve(p).status, Status::kInvalidInput) << what;
  };
  expectInvalid("NaN in H", [](Problem& p) { p.H(1, 2) = std::nan(""); });
  expectInvalid("Inf in g", [](Problem& p) { p.g(0) = kInfinity; });
  expectInvalid("Inf in A", [](Problem& p) { p.A(1, 1) = -kInfinity; });
  expectInvalid("NaN in b", [](Problem& p) { p.b(0) = std::nan(""); });
  expectInvalid("NaN in C", [](Problem& p) { p.C(3, 5) = std::nan(""); });
  expectInvalid("NaN in l", [](Problem& p) { p.l(2) = std::nan(""); });
  expectInvalid("l > u", [](Problem& p) { p.l(1) = p.u(1) + 1.0; });
  expectInvalid("x_lower > x_upper", [](Problem& p) {
    p.x_lower(0) = 1.0;
    p.x_upper(0) = 0.0;
  });
  expectInvalid("lower bound +inf", [](Problem& p) { p.x_lower(3) = p.x_upper(3) = kInfinity; });
  expectInvalid("upper bound -inf", [](Problem& p) { p.l(0) = p.u(0) = -kInfinity; });
  expectInvalid("H not square", [](Problem& p) { p.H.conservativeResize(6, 5); });
  expectInvalid("too few columns in C", [](Problem& p) { p.C.conservativeResize(4, 5); });
  expectInvalid("other dimensions", [](Problem& p) { p.resize({6, 1, 4}); });
  const std::vector<ActiveConstraint> out_of_range{{ConstraintKind::kInequality, Side::kLower, 4}};
  EXPECT_EQ(solver.solve(valid, out_of_range).status, Status::kInvalidInput);
  solver.options().regularisation = std::nan("");
  EXPECT_EQ(solver.solve(valid).status, Status::kInvalidInput);
}

// A NaN or an infinity at any entry of the data, in the validation's vectorised body as well as
// its tail, on a controller-sized problem: H, g, A, b and C (whose sums run by 64 entries), and
// NaN in each bound.
TEST(DualActiveSetSolver, RejectsANonFiniteEntryAnywhere) {
  const Problem valid = testing::controllerProblem(7);
  DualActiveSetSolver solver(valid.dimensions());
  ASSERT_EQ(solver.solve(valid).status, Status::kOptimal);
  Problem p = valid;
  const auto expectEachEntryInvalid = [&](auto& data, const char* what, auto&& values) {
    for (Eigen::Index i = 0; i < data.size(); ++i) {
      const double kept = data.data()[i];
      for (const double bad : values) {
        data.data()[i] = bad;
        ASSERT_EQ(solver.solve(p).status, Status::kInvalidInput) << what << " " << i << " " << bad;
      }
      data.data()[i] = kept;
    }
  };
  const std::array<double, 3> non_finite{std::nan(""), kInfinity, -kInfinity};
  const std::array<double, 1> nan{std::nan("")};
  expectEachEntryInvalid(p.H, "H", non_finite);
  expectEachEntryInvalid(p.g, "g", non_finite);
  expectEachEntryInvalid(p.A, "A", non_finite);
  expectEachEntryInvalid(p.b, "b", non_finite);
  expectEachEntryInvalid(p.C, "C", non_finite);
  expectEachEntryInvalid(p.l, "l", nan);
  expectEachEntryInvalid(p.u, "u", nan);
  expectEachEntryInvalid(p.x_lower, "x_lower", nan);
  expectEachEntryInvalid(p.x_upper, "x_upper", nan);
  EXPECT_EQ(solver.solve(p).status, Status::kOptimal);
}

}  // namespace
}  // namespace servowalk::qp
