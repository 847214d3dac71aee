#include <gtest/gtest.h>

#include <random>

#include "random_problems.hpp"
#include "servowalk/qp/dual_active_set_solver.hpp"
#include "shaped_problems.hpp"

namespace servowalk::qp {
namespace {

// KKT residuals are relative (see random_problems.hpp); 1e-9 leaves three to four digits of
// margin over the round-off of a 150-variable factorisation with cond(H) up to about 1e4.
constexpr double kKktTolerance = 1e-9;

TEST(DualActiveSetSolver, SatisfiesKktOnRandomFeasibleProblems) {
  constexpr int kProblems = 4000;
  int active_total = 0;
  for (int seed = 0; seed < kProblems; ++seed) {
    std::mt19937 rng(seed);
    const int n = 1 + seed % 150;
    testing::RandomProblemShape shape;
    shape.dimensions = testing::randomDimensions(rng, n);
    const Problem problem = testing::randomFeasibleProblem(rng, shape);
    DualActiveSetSolver solver(shape.dimensions);
    const Result& result = solver.solve(problem);
    ASSERT_EQ(result.status, Status::kOptimal)
        << "seed " << seed << ": " << toString(result.status);
    const testing::KktResiduals kkt = testing::kktResiduals(problem, result);
    ASSERT_LE(kkt.worst(), kKktTolerance)
        << "seed " << seed << " n " << n << ": stationarity " << kkt.stationarity << " primal "
        << kkt.primal << " dual " << kkt.dual << " complementarity " << kkt.complementarity;
    active_total += static_cast<int>(result.active_set.size());
  }
  // Guards the generator: most constraints must not be slack, or KKT would test little.
  EXPECT_GT(active_total, kProblems * 10);
}

// Solves problems drawn with `draw(rng, n)` for n = 1..150 and checks KKT on each.
template <typename Draw>
void expectKktOnRandomProblems(int count, Draw draw) {
  for (int seed = 0; seed < count; ++seed) {
    std::mt19937 rng(seed);
    const Problem problem = draw(rng, 1 + seed % 150);
    DualActiveSetSolver solver(problem.dimensions());
    const Result& result = solver.solve(problem);
    ASSERT_EQ(result.status, Status::kOptimal)
        << "seed " << seed << ": " << toString(result.status);
    const testing::KktResiduals kkt = testing::kktResiduals(problem, result);
    ASSERT_LE(kkt.worst(), kKktTolerance) << "seed " << seed << ": worst KKT residual";
  }
}

TEST(DualActiveSetSolver, SatisfiesKktOnEqualityOnlyProblems) {
  expectKktOnRandomProblems(300, [](std::mt19937& rng, int n) {
    testing::RandomProblemShape shape;
    shape.dimensions = {n, std::uniform_int_distribution<int>(1, n)(rng), 0};
    shape.finite_bound_share = 0.0;
    return testing::randomFeasibleProblem(rng, shape);
  });
}

TEST(DualActiveSetSolver, SatisfiesKktOnBoundsOnlyProblems) {
  expectKktOnRandomProblems(300, [](std::mt19937& rng, int n) {
    testing::RandomProblemShape shape;
    shape.dimensions = {n, 0, 0};
    shape.finite_bound_share = 0.8;
    return testing::randomFeasibleProblem(rng, shape);
  });
}

// The solver factors H's dense block apart from its diagonal tail (cholesky.hpp), and sparse
// rows meet that structure: a zero assumed where there is none would show here.
TEST(DualActiveSetSolver, SatisfiesKktOnProblemsWithSparseRowsAndABlockDiagonalHessian) {
  expectKktOnRandomProblems(2000, [](std::mt19937& rng, int n) {
    testing::RandomProblemShape shape;
    shape.dimensions = testing::randomDimensions(rng, n);
    return testing::randomStructuredProblem(rng, shape);
  });
}

TEST(DualActiveSetSolver, SatisfiesKktOnControllerAndMpcShapedProblems) {
  for (unsigned seed = 0; seed < 20; ++seed) {
    for (const Problem& problem :
         {testing::controllerProblem(seed), testing::walkingMpcProblem(0.05 * seed, 0.01 * seed)}) {
      DualActiveSetSolver solver(problem.dimensions());
      const Result& result = solver.solve(problem);
      ASSERT_EQ(result.status, Status::kOptimal) << "seed " << seed;
      ASSERT_LE(testing::kktResiduals(problem, result).worst(), kKktTolerance) << "seed " << seed;
    }
  }
}

}  // namespace
}  // namespace servowalk::qp
