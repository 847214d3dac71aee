#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "random_problems.hpp"
#include "servowalk/qp/cholesky.hpp"
#include "servowalk/qp/dual_active_set_solver.hpp"
#include "shaped_problems.hpp"

namespace servowalk::qp {
namespace {

// Warm and reuse paths are compared with a cold solve by a fresh solver, so that a fast path
// cannot return a wrong answer labelled optimal unseen. The optimum of a
// strictly convex QP is unique, so both must give the same x up to round-off; 1e-8 relative
// leaves room for the different order of operations.
constexpr double kAgreement = 1e-8;

Result coldSolve(const Problem& problem) {
  DualActiveSetSolver solver(problem.dimensions());
  return solver.solve(problem);
}

void expectSameSolution(const Result& actual, const Result& expected, unsigned seed) {
  ASSERT_EQ(actual.status, expected.status) << "seed " << seed;
  if (expected.status == Status::kOptimal) {
    const double scale = 1.0 + expected.x.lpNorm<Eigen::Infinity>();
    EXPECT_LE((actual.x - expected.x).lpNorm<Eigen::Infinity>(), kAgreement * scale)
        << "seed " << seed;
  }
}

Problem randomProblem(std::mt19937& rng, int n) {
  testing::RandomProblemShape shape;
  shape.dimensions = testing::randomDimensions(rng, n);
  return testing::randomFeasibleProblem(rng, shape);
}

// The same problem with g, b and the row bounds moved, as the next control tick would.
Problem nextTick(std::mt19937& rng, const Problem& problem) {
  std::normal_distribution<double> normal(0.0, 0.05);
  Problem next = problem;
  for (double& g : next.g.reshaped()) {
    g += normal(rng);
  }
  const Eigen::VectorXd shift =
      Eigen::VectorXd::NullaryExpr(problem.g.size(), [&] { return normal(rng); });
  next.b += next.A * shift;
  next.l += next.C * shift;
  next.u += next.C * shift;
  next.x_lower += shift;
  next.x_upper += shift;
  return next;
}

// A fresh solver's solve warm-started from the guess {x_i ≥ its lower bound}.
Result warmFromLowerBound(const Problem& problem, int i) {
  DualActiveSetSolver solver(problem.dimensions());
  return solver.solve(problem,
                      std::vector<ActiveConstraint>{{ConstraintKind::kBound, Side::kLower, i}});
}

bool tookFastPath(const Result& result) {
  return result.warm_start_verified;
}

// Whether the constraints of either active set have linearly independent normals (an
// equality's or an inequality's row, a bound's unit vector; scaled to unit length, their
// smallest singular value above 1e-6 of the largest, so that ε·cond leaves the multipliers good
// to 1e-9). If not, the optimum is a degenerate vertex: its multipliers are not unique, and
// two solves that break a tie between constraints holding at once can each end on valid ones.
bool haveUniqueMultipliers(const Problem& problem, const Result& a, const Result& b) {
  std::vector<ActiveConstraint> both = a.active_set;
  for (const ActiveConstraint& c : b.active_set) {
    const auto same = [&](const ActiveConstraint& d) {
      return d.kind == c.kind && d.index == c.index;
    };
    if (std::none_of(both.begin(), both.end(), same)) {
      both.push_back(c);
    }
  }
  const Eigen::Index n = problem.g.size();
  if (static_cast<Eigen::Index>(both.size()) > n) {
    return false;
  }
  Eigen::MatrixXd N = Eigen::MatrixXd::Zero(n, static_cast<Eigen::Index>(both.size()));
  for (Eigen::Index j = 0; j < N.cols(); ++j) {
    const ActiveConstraint& c = both[static_cast<std::size_t>(j)];
    if (c.kind == ConstraintKind::kBound) {
      N(c.index, j) = 1.0;
    } else {
      N.col(j) = (c.kind == ConstraintKind::kEquality ? problem.A : problem.C).row(c.index);
    }
    N.col(j).normalize();
  }
  if (N.cols() == 0) {
    return true;
  }
  const Eigen::VectorXd sigma = Eigen::JacobiSVD<Eigen::MatrixXd>(N).singularValues();
  return sigma.minCoeff() > 1e-6 * sigma.maxCoeff();
}

// The multipliers agree to 1e-9 where they are unique; at a degenerate vertex, those of
// `actual` must satisfy the KKT conditions to 1e-9 (its x is checked against expected's apart).
void expectSameMultipliers(const Problem& problem, const Result& actual, const Result& expected,
                           unsigned seed) {
  if (!haveUniqueMultipliers(problem, actual, expected)) {
    EXPECT_LE(testing::kktResiduals(problem, actual).worst(), 1e-9) << "seed " << seed;
    return;
  }
  const auto agree = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& e) {
    return (a - e).lpNorm<Eigen::Infinity>() <= 1e-9 * (1.0 + e.lpNorm<Eigen::Infinity>());
  };
  EXPECT_TRUE(agree(actual.y_equality, expected.y_equality)) << "seed " << seed;
  EXPECT_TRUE(agree(actual.y_inequality, expected.y_inequality)) << "seed " << seed;
  EXPECT_TRUE(agree(actual.y_bound, expected.y_bound)) << "seed " << seed;
}

TEST(WarmStart, FromItsOwnActiveSetIsVerifiedAndEqualsTheColdSolveTo1e9) {
  int fast = 0;
  for (unsigned seed = 0; seed < 300; ++seed) {
    std::mt19937 rng(seed);
    const Problem problem = randomProblem(rng, 1 + seed % 80);
    DualActiveSetSolver solver(problem.dimensions());
    const Result cold = solver.solve(problem);
    const Result& warm = solver.solve(problem, solver.result().active_set);  // aliases
    ASSERT_EQ(warm.status, cold.status) << "seed " << seed;
    if (cold.status != Status::kOptimal) {
      continue;
    }
    // 1e-9: both solve the same equality-constrained QP, by different factorisations.
    const double scale = 1.0 + cold.x.lpNorm<Eigen::Infinity>();
    EXPECT_LE((warm.x - cold.x).lpNorm<Eigen::Infinity>(), 1e-9 * scale) << "seed " << seed;
    expectSameMultipliers(problem, warm, cold, seed);
    EXPECT_EQ(warm.active_set.size(), cold.active_set.size()) << "seed " << seed;
    fast += tookFastPath(warm) ? 1 : 0;
    EXPECT_EQ(warm.iterations, 0) << "seed " << seed;
  }
  // A set dependent by the fast path's standard or needing more refinement may fall back;
  // almost every own set is verified as it is.
  EXPECT_GE(fast, 280);
}

// On problems with a controller's structure (H dense on a leading block, diagonal after it,
// which the factors exploit) the fast path's own set must be verified and agree with the cold
// solve, and the next tick's warm solve too. Narrow spans
// shared by runs of rows make some equalities redundant; G&I leave those out of their set,
// while the fast path takes every equality and so falls back to G&I (as it must for a
// dependent set): the count of verified sets is over the problems without them.
TEST(WarmStart, WithSparseRowsAndABlockDiagonalHessianEqualsTheColdSolve) {
  int fast = 0;
  int independent = 0;
  for (unsigned seed = 0; seed < 300; ++seed) {
    std::mt19937 rng(seed);
    testing::RandomProblemShape shape;
    shape.dimensions = testing::randomDimensions(rng, 1 + static_cast<int>(seed % 80));
    const Problem problem = testing::randomStructuredProblem(rng, shape);
    DualActiveSetSolver solver(problem.dimensions());
    const Result cold = solver.solve(problem);
    ASSERT_EQ(cold.status, Status::kOptimal) << "seed " << seed;
    const Result warm = solver.solve(problem, cold.active_set);
    const double scale = 1.0 + cold.x.lpNorm<Eigen::Infinity>();
    EXPECT_LE((warm.x - cold.x).lpNorm<Eigen::Infinity>(), 1e-9 * scale) << "seed " << seed;
    expectSameMultipliers(problem, warm, cold, seed);
    const auto equalities = std::count_if(
        cold.active_set.begin(), cold.active_set.end(),
        [](const ActiveConstraint& c) { return c.kind == ConstraintKind::kEquality; });
    if (equalities == problem.dimensions().equalities) {
      ++independent;
      fast += tookFastPath(warm) ? 1 : 0;
    }
    const Problem next = nextTick(rng, problem);
    expectSameSolution(solver.solve(next, warm.active_set), coldSolve(next), seed);
  }
  EXPECT_GE(independent, 150);
  EXPECT_GE(fast, independent - independent / 20)  // as for dense rows: 95 % at least
      << fast << " of " << independent;
}

TEST(WarmStart, GuessMissingABindingConstraintIsCorrectedToTheColdSolution) {
  for (unsigned seed = 0; seed < 300; ++seed) {
    std::mt19937 rng(seed);
    const Problem problem = randomProblem(rng, 1 + seed % 80);
    const Result cold = coldSolve(problem);
    std::vector<ActiveConstraint> guess = cold.active_set;
    const auto binding = std::find_if(guess.begin(), guess.end(), [](const ActiveConstraint& c) {
      return c.kind != ConstraintKind::kEquality;
    });
    if (binding == guess.end()) {
      continue;
    }
    guess.erase(binding);  // its optimum on the rest violates it (or has a multiplier < 0)
    DualActiveSetSolver solver(problem.dimensions());
    expectSameSolution(solver.solve(problem, guess), cold, seed);
  }
}

TEST(WarmStart, GuessWithAnInactiveConstraintIsCorrectedToTheColdSolution) {
  for (unsigned seed = 0; seed < 300; ++seed) {
    std::mt19937 rng(seed);
    const Problem problem = randomProblem(rng, 1 + seed % 80);
    const Result cold = coldSolve(problem);
    const Dimensions d = problem.dimensions();
    std::vector<ActiveConstraint> guess = cold.active_set;
    for (int i = 0; i < d.inequalities; ++i) {
      if (cold.y_inequality(i) == 0.0 && std::isfinite(problem.u(i))) {
        guess.insert(guess.begin(), {ConstraintKind::kInequality, Side::kUpper, i});
        break;
      }
    }
    DualActiveSetSolver solver(d);
    expectSameSolution(solver.solve(problem, guess), cold, seed);
  }
}

// min ½‖x − (2, 0.5)‖² with x₀ ≤ 1 and x₁ ≥ 0: the optimum (1, 0.5) has x₀ ≤ 1 active. The
// guess {x₁ ≥ 0} is wrong twice: on it x = (2, 0) violates x₀ ≤ 1, and x₁'s multiplier is
// −0.5, so a round drops the one and adds the other (both bounds eliminated, so the round's
// factors are made again). The fast path must end at the optimum with those two changes.
TEST(WarmStart, GuessToDropFromAndAddToIsVerified) {
  Problem problem({2, 0, 0});
  problem.H.setIdentity();
  problem.g << -2.0, -0.5;
  problem.x_upper(0) = 1.0;
  problem.x_lower(1) = 0.0;
  const Result warm = warmFromLowerBound(problem, 1);
  ASSERT_EQ(warm.status, Status::kOptimal);
  EXPECT_TRUE(tookFastPath(warm));
  EXPECT_EQ(warm.iterations, 2);
  EXPECT_NEAR(warm.x(0), 1.0, 1e-15);
  EXPECT_NEAR(warm.x(1), 0.5, 1e-15);
  EXPECT_NEAR(warm.y_bound(0), -1.0, 1e-15);
  EXPECT_EQ(warm.y_bound(1), 0.0);
}

TEST(WarmStart, DependentGuessFallsBackToTheColdSolution) {
  for (unsigned seed = 0; seed < 100; ++seed) {
    std::mt19937 rng(seed);
    Problem problem = randomProblem(rng, 10 + seed % 60);
    const Dimensions d = problem.dimensions();
    if (d.inequalities < 3) {
      continue;
    }
    // Row 2 = row 0 + row 1 with bounds that make it hold with equality where both do.
    problem.C.row(2) = problem.C.row(0) + problem.C.row(1);
    problem.l(0) = problem.u(0);
    problem.l(1) = problem.u(1);
    problem.l(2) = problem.u(2) = problem.u(0) + problem.u(1);
    const Result cold = coldSolve(problem);
    const std::vector<ActiveConstraint> guess{{ConstraintKind::kInequality, Side::kUpper, 0},
                                              {ConstraintKind::kInequality, Side::kUpper, 1},
                                              {ConstraintKind::kInequality, Side::kUpper, 2}};
    DualActiveSetSolver solver(d);
    const Result& warm = solver.solve(problem, guess);
    expectSameSolution(warm, cold, seed);
    EXPECT_FALSE(tookFastPath(warm)) << "seed " << seed;
  }
}

TEST(WarmStart, GuessInfeasibleForAnotherRowIsNotAccepted) {
  // One variable, x ≥ 1 guessed active, but row 0 asks x ≥ 2: the guess's x = 1 violates it.
  Problem problem({1, 0, 1});
  problem.H(0, 0) = 1.0;
  problem.g(0) = 0.0;
  problem.C(0, 0) = 1.0;
  problem.l(0) = 2.0;
  problem.x_lower(0) = 1.0;
  const Result warm = warmFromLowerBound(problem, 0);
  ASSERT_EQ(warm.status, Status::kOptimal);
  EXPECT_GE(warm.iterations, 1);  // the bound dropped or the row added
  EXPECT_DOUBLE_EQ(warm.x(0), 2.0);
  EXPECT_EQ(warm.y_bound(0), 0.0);
  EXPECT_DOUBLE_EQ(warm.y_inequality(0), 2.0);
}

TEST(WarmStart, FromThePreviousTickMatchesAColdSolve) {
  for (unsigned seed = 0; seed < 300; ++seed) {
    std::mt19937 rng(seed);
    const Problem first = randomProblem(rng, 1 + seed % 80);
    const Problem second = nextTick(rng, first);
    DualActiveSetSolver solver(first.dimensions());
    const std::vector<ActiveConstraint> previous = solver.solve(first).active_set;
    expectSameSolution(solver.solve(second, previous), coldSolve(second), seed);
  }
}

TEST(WarmStart, FromAnArbitraryActiveSetMatchesAColdSolve) {
  for (unsigned seed = 0; seed < 300; ++seed) {
    std::mt19937 rng(seed);
    const Problem problem = randomProblem(rng, 1 + seed % 80);
    const Dimensions d = problem.dimensions();
    std::vector<ActiveConstraint> guess;
    std::bernoulli_distribution coin(0.3);
    for (int i = 0; i < d.inequalities; ++i) {
      if (coin(rng)) {
        guess.push_back({ConstraintKind::kInequality, coin(rng) ? Side::kUpper : Side::kLower, i});
      }
    }
    for (int i = 0; i < d.variables; ++i) {
      if (coin(rng)) {
        guess.push_back({ConstraintKind::kBound, coin(rng) ? Side::kUpper : Side::kLower, i});
      }
    }
    DualActiveSetSolver solver(d);
    expectSameSolution(solver.solve(problem, guess), coldSolve(problem), seed);
  }
}

TEST(WarmStart, ControllerTicksMatchColdSolves) {
  DualActiveSetSolver solver(testing::controllerProblem(3).dimensions());
  std::vector<ActiveConstraint> previous = solver.solve(testing::controllerProblem(3)).active_set;
  for (unsigned tick = 1; tick < 30; ++tick) {
    const Problem problem = testing::controllerProblem(3, 0.02, tick);
    expectSameSolution(solver.solve(problem, previous), coldSolve(problem), tick);
    previous = solver.result().active_set;
  }
}

TEST(WarmStart, WithEliminatedBoundsAndADiagonalHessianTailEqualsTheColdSolve) {
  // H = [H_dd 0; 0 D] (as the controller's force weights), every bound finite and a strong
  // cost, so that many bounds are active and the fast path eliminates them; sizes that are
  // not multiples of the solvers' padding.
  int verified = 0;
  for (unsigned seed = 0; seed < 200; ++seed) {
    std::mt19937 rng(seed);
    testing::RandomProblemShape shape;
    const int n = 9 + static_cast<int>(seed % 64);
    shape.dimensions = {n, 0, n / 4};
    shape.finite_bound_share = 1.0;
    shape.cost_scale = 20.0;
    Problem problem = testing::randomFeasibleProblem(rng, shape);
    const int tail = n / 3;
    problem.H.bottomLeftCorner(tail, n - tail).setZero();
    problem.H.topRightCorner(n - tail, tail).setZero();
    const Eigen::VectorXd diagonal = problem.H.diagonal().tail(tail);
    problem.H.bottomRightCorner(tail, tail) = diagonal.asDiagonal();
    const Result cold = coldSolve(problem);
    if (cold.status != Status::kOptimal) {
      continue;
    }
    DualActiveSetSolver solver(problem.dimensions());
    const Result& warm = solver.solve(problem, cold.active_set);
    expectSameSolution(warm, cold, seed);
    expectSameMultipliers(problem, warm, cold, seed);
    verified += tookFastPath(warm) ? 1 : 0;
  }
  EXPECT_GE(verified, 150);
}

TEST(FactorReuse, HappensOnlyForABitwiseEqualHessianAndMatchesAFreshSolver) {
  for (unsigned seed = 0; seed < 200; ++seed) {
    std::mt19937 rng(seed);
    const Problem first = randomProblem(rng, 1 + seed % 80);
    Problem second = nextTick(rng, first);
    DualActiveSetSolver solver(first.dimensions());
    ASSERT_FALSE(solver.solve(first).reused_factorization);
    const Result& reused = solver.solve(second);
    EXPECT_TRUE(reused.reused_factorization) << "seed " << seed;
    // Same factor, same operations: the result is bitwise that of a fresh solver.
    const Result fresh = coldSolve(second);
    ASSERT_EQ(reused.status, fresh.status) << "seed " << seed;
    EXPECT_EQ(reused.x, fresh.x) << "seed " << seed;
    second.H(0, 0) *= 1.0 + 1e-15;
    EXPECT_FALSE(solver.solve(second).reused_factorization) << "seed " << seed;
    expectSameSolution(solver.result(), coldSolve(second), seed);
  }
}

// A controller-shaped H (a dense block, then a diagonal): the factor is kept while H's lower
// triangle is bitwise the same, whatever its strict upper triangle holds (it is not read), and
// dropped for a change in the dense block's last entry, in the diagonal after it, or left of
// that diagonal (where the factored H was zero); each solve against a fresh solver's.
TEST(FactorReuse, FollowsTheLowerTriangleOfAHessianWithADiagonalTail) {
  const Problem problem = testing::controllerProblem(3);
  const auto n = static_cast<int>(problem.H.rows());
  DualActiveSetSolver solver(problem.dimensions());
  ASSERT_EQ(solver.solve(problem).status, Status::kOptimal);
  Problem upper_changed = problem;
  upper_changed.H(0, n - 1) = 7.0;
  EXPECT_TRUE(solver.solve(upper_changed).reused_factorization);
  expectSameSolution(solver.result(), coldSolve(problem), 0);
  const auto dense = static_cast<int>(denseLeadingSize(problem.H));
  ASSERT_LT(dense, n - 1);
  const auto changed = [&](int i, int j, double value) {
    Problem other = problem;
    other.H(i, j) = value;
    other.H(j, i) = value;
    return other;
  };
  const int last = n - 1;
  const double corner = problem.H(dense - 1, dense - 1) * (1.0 + 1e-15);
  for (const Problem& other : {changed(last, 0, 1e-3), changed(last, last - 1, 1e-3),
                               changed(last, last, 2.0), changed(dense - 1, dense - 1, corner)}) {
    solver.solve(problem);
    EXPECT_FALSE(solver.solve(other).reused_factorization);
    expectSameSolution(solver.result(), coldSolve(other), 0);
  }
}

TEST(FactorReuse, CombinedWithWarmStartMatchesAColdSolve) {
  for (unsigned seed = 0; seed < 200; ++seed) {
    std::mt19937 rng(seed);
    const Problem first = randomProblem(rng, 1 + seed % 80);
    const Problem second = nextTick(rng, first);
    DualActiveSetSolver solver(first.dimensions());
    const std::vector<ActiveConstraint> previous = solver.solve(first).active_set;
    const Result& warm = solver.solve(second, previous);
    EXPECT_TRUE(warm.reused_factorization);
    expectSameSolution(warm, coldSolve(second), seed);
  }
}

TEST(FactorReuse, IsDroppedWhenTheRegularisationChanges) {
  std::mt19937 rng(5);
  const Problem problem = randomProblem(rng, 20);
  DualActiveSetSolver solver(problem.dimensions());
  solver.solve(problem);
  solver.options().regularisation = 1e-3;
  EXPECT_FALSE(solver.solve(problem).reused_factorization);
  Problem regularised = problem;
  regularised.H.diagonal().array() += 1e-3;
  expectSameSolution(solver.result(), coldSolve(regularised), 5);
}

TEST(FactorReuse, IsDroppedAfterANotConvexHessian) {
  std::mt19937 rng(6);
  const Problem problem = randomProblem(rng, 20);
  Problem indefinite = problem;
  indefinite.H(3, 3) = -1.0;
  DualActiveSetSolver solver(problem.dimensions());
  solver.solve(problem);
  EXPECT_EQ(solver.solve(indefinite).status, Status::kNotConvex);
  EXPECT_FALSE(solver.solve(problem).reused_factorization);
  expectSameSolution(solver.result(), coldSolve(problem), 6);
}

}  // namespace
}  // namespace servowalk::qp
