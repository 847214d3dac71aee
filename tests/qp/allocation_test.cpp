#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "allocation_counter.hpp"
#include "random_problems.hpp"
#include "servowalk/qp/dual_active_set_solver.hpp"
#include "shaped_problems.hpp"

namespace servowalk::qp {
namespace {

// Every path of solve(), counted with the test support's malloc wrapper: cold, warm from its
// own result (aliasing, verified as it is), warm from a list (changed, with bounds fixed or
// freed, or falling back to G&I), factor reuse, infeasible, not convex, invalid.
TEST(DualActiveSetSolver, DoesNotAllocateInSolveOnceSized) {
  const Problem controller = testing::controllerProblem(1);
  const Problem next_tick = testing::controllerProblem(1, 0.01, 2);
  std::mt19937 rng(3);
  testing::RandomProblemShape shape;
  shape.dimensions = {150, 40, 200};
  const Problem large = testing::randomFeasibleProblem(rng, shape);
  Problem infeasible = large;
  infeasible.l(0) = infeasible.u(0) = 1.0;
  infeasible.C.row(0).setZero();
  Problem indefinite = large;
  indefinite.H(0, 0) = -1.0;
  Problem invalid = large;
  invalid.g(3) = std::nan("");
  DualActiveSetSolver controller_solver(controller.dimensions());
  DualActiveSetSolver large_solver(shape.dimensions);
  std::vector<ActiveConstraint> warm;
  warm.reserve(200);
  std::vector<ActiveConstraint> rows_only;
  rows_only.reserve(200);
  std::vector<ActiveConstraint> every_bound;
  every_bound.reserve(shape.dimensions.variables);
  for (int i = 0; i < shape.dimensions.variables; ++i) {
    every_bound.push_back({ConstraintKind::kBound, Side::kLower, i});
  }

  servowalk::testing::AllocationCounter counter;
  EXPECT_EQ(controller_solver.solve(controller).status, Status::kOptimal);
  warm.assign(controller_solver.result().active_set.begin(),
              controller_solver.result().active_set.end());
  EXPECT_EQ(controller_solver.solve(next_tick, warm).status, Status::kOptimal);
  EXPECT_EQ(controller_solver.solve(next_tick, controller_solver.result().active_set).status,
            Status::kOptimal);
  EXPECT_TRUE(controller_solver.result().reused_factorization);
  EXPECT_EQ(large_solver.solve(large).status, Status::kOptimal);
  EXPECT_EQ(large_solver.solve(large, large_solver.result().active_set).status, Status::kOptimal);
  EXPECT_TRUE(large_solver.result().warm_start_verified);
  // Without its bounds, on the same H: the range-space factors from the stored L⁻ᵀ.
  for (const ActiveConstraint& c : large_solver.result().active_set) {
    if (c.kind != ConstraintKind::kBound) {
      rows_only.push_back(c);
    }
  }
  EXPECT_EQ(large_solver.solve(large).status, Status::kOptimal);
  EXPECT_EQ(large_solver.solve(large, rows_only).status, Status::kOptimal);
  EXPECT_EQ(large_solver.solve(large, every_bound).status, Status::kOptimal);
  EXPECT_FALSE(large_solver.result().warm_start_verified);
  EXPECT_EQ(large_solver.solve(infeasible).status, Status::kInfeasible);
  EXPECT_EQ(large_solver.solve(indefinite).status, Status::kNotConvex);
  EXPECT_EQ(large_solver.solve(invalid).status, Status::kInvalidInput);
  EXPECT_EQ(counter.count(), 0U);
}

}  // namespace
}  // namespace servowalk::qp
