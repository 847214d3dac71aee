#pragma once

#include <Eigen/Core>
#include <vector>

#include "servowalk/qp/active_constraint.hpp"
#include "servowalk/qp/status.hpp"

namespace servowalk::qp {

// Output of one solve, sized by the solver once. Multipliers follow the convention
//   H x + g = Aᵀ y_equality + Cᵀ y_inequality + y_bound,
// so a multiplier is ≥ 0 on an active lower side, ≤ 0 on an active upper side and 0 on an
// inactive constraint (rows with l = u and equalities take either sign).
struct Result {
  Status status = Status::kInvalidInput;
  Eigen::VectorXd x;             // n, the solution when status is kOptimal
  Eigen::VectorXd y_equality;    // n_eq multipliers of A x = b
  Eigen::VectorXd y_inequality;  // n_ineq multipliers of l ≤ C x ≤ u
  Eigen::VectorXd y_bound;       // n multipliers of x_lower ≤ x ≤ x_upper
  // Linearly independent constraints held with equality, in the order they entered.
  std::vector<ActiveConstraint> active_set;
  double objective = 0.0;  // ½ xᵀ H x + gᵀ x
  int iterations = 0;      // active-set changes: constraints added plus constraints dropped
  bool reused_factorization = false;  // H was bitwise equal to the previous solve's
  // The warm start (changed in at most 8 rounds and by at most n constraints, counted in
  // iterations) was solved on directly and passed the optimality checks, so G&I's iterations
  // were not needed.
  bool warm_start_verified = false;
};

}  // namespace servowalk::qp
