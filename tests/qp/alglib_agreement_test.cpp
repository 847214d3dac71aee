#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "alglib_reference.hpp"
#include "random_problems.hpp"
#include "servowalk/qp/dual_active_set_solver.hpp"
#include "shaped_problems.hpp"

namespace servowalk::qp {
namespace {

// The shared set: random feasible problems of 1 to 40 variables, and controller- and
// MPC-shaped ones (the benchmark's kind).
std::vector<Problem> sharedProblems() {
  std::vector<Problem> problems;
  for (unsigned seed = 0; seed < 150; ++seed) {
    std::mt19937 rng(seed);
    testing::RandomProblemShape shape;
    shape.dimensions = testing::randomDimensions(rng, 1 + seed % 40);
    problems.push_back(testing::randomFeasibleProblem(rng, shape));
  }
  for (unsigned seed = 0; seed < 5; ++seed) {
    problems.push_back(testing::controllerProblem(seed));
    problems.push_back(testing::walkingMpcProblem(0.2 * seed, 0.05 * seed));
  }
  return problems;
}

// ALGLIB's interior-point solver, asked for 1e-12, ends within about 1e-7 relative of the
// optimum on the random problems and 1e-6 on the controller-shaped ones (cond(H) ≈ 1e5):
// x is compared to 1e-5 and the objective to 1e-8, plus what ALGLIB's own constraint
// violation can buy: Σ|y| times its largest violation (it is 1e-9 with |y| ≈ 3e3 on the MPC).
constexpr double kAgreement = 1e-5;
constexpr double kObjectiveAgreement = 1e-8;

TEST(AlglibAgreement, DenseIpmFindsTheSameOptimum) {
  const std::vector<Problem> problems = sharedProblems();
  for (std::size_t k = 0; k < problems.size(); ++k) {
    const Problem& problem = problems[k];
    DualActiveSetSolver solver(problem.dimensions());
    const Result& ours = solver.solve(problem);
    ASSERT_EQ(ours.status, Status::kOptimal) << "problem " << k;
    testing::AlglibQp alglib(problem.dimensions());
    ASSERT_TRUE(alglib.solve(problem)) << "problem " << k;
    const double scale = 1.0 + ours.x.lpNorm<Eigen::Infinity>();
    EXPECT_LE((alglib.x() - ours.x).lpNorm<Eigen::Infinity>(), kAgreement * scale)
        << "problem " << k;
    const double alglib_objective =
        0.5 * alglib.x().dot(problem.H * alglib.x()) + problem.g.dot(alglib.x());
    Result alglib_result = ours;
    alglib_result.x = alglib.x();
    const double alglib_violation = testing::kktResiduals(problem, alglib_result).primal *
                                    (1.0 + alglib.x().lpNorm<Eigen::Infinity>());
    const double multipliers =
        ours.y_equality.lpNorm<1>() + ours.y_inequality.lpNorm<1>() + ours.y_bound.lpNorm<1>();
    EXPECT_LE(
        std::abs(ours.objective - alglib_objective),
        kObjectiveAgreement * (1.0 + std::abs(ours.objective)) + multipliers * alglib_violation)
        << "problem " << k;
  }
}

TEST(AlglibAgreement, BothReportInfeasibleProblems) {
  Problem problem({3, 1, 1});
  problem.A << 1.0, 1.0, 1.0;
  problem.b << 1.0;
  problem.C << 1.0, 1.0, 1.0;
  problem.l << 2.0;
  DualActiveSetSolver solver(problem.dimensions());
  EXPECT_EQ(solver.solve(problem).status, Status::kInfeasible);
  testing::AlglibQp alglib(problem.dimensions());
  EXPECT_FALSE(alglib.solve(problem));
}

}  // namespace
}  // namespace servowalk::qp
