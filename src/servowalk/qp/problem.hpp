#pragma once

#include <Eigen/Core>

namespace servowalk::qp {

// Sizes of a dense QP: n variables, n_eq equality rows, n_ineq two-sided inequality rows.
struct Dimensions {
  int variables = 0;
  int equalities = 0;
  int inequalities = 0;

  friend bool operator==(const Dimensions&, const Dimensions&) = default;
};

// Constraint matrices are row-major: each row is a constraint normal that the solver reads
// as one contiguous vector.
using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// A dense convex QP, sized once and refilled in place by its owner:
//   minimise ½ xᵀ H x + gᵀ x  subject to  A x = b,  l ≤ C x ≤ u,  x_lower ≤ x ≤ x_upper.
// l, u, x_lower and x_upper may hold ±infinity for a missing side; a row with l = u is an
// equality in disguise and is handled as such. H must be symmetric: only its lower triangle
// is read.
struct Problem {
  Problem() = default;
  // Sizes every member and sets the unconstrained problem H = I, g = 0, no finite bound.
  explicit Problem(const Dimensions& dimensions);

  void resize(const Dimensions& dimensions);
  // The dimensions implied by the member sizes, valid only if isConsistent().
  [[nodiscard]] Dimensions dimensions() const;
  // True when every member has the size implied by g, the data is finite (bounds may be
  // infinite but not NaN), l ≤ u, x_lower ≤ x_upper, and no lower bound is +∞ nor upper −∞.
  [[nodiscard]] bool isValid() const;

  Eigen::MatrixXd H;        // n×n Hessian, symmetric positive definite
  Eigen::VectorXd g;        // n linear cost
  RowMajorMatrix A;         // n_eq×n equality matrix
  Eigen::VectorXd b;        // n_eq equality right-hand side
  RowMajorMatrix C;         // n_ineq×n inequality matrix
  Eigen::VectorXd l;        // n_ineq lower bounds of C x, −∞ allowed
  Eigen::VectorXd u;        // n_ineq upper bounds of C x, +∞ allowed
  Eigen::VectorXd x_lower;  // n lower bounds of x, −∞ allowed
  Eigen::VectorXd x_upper;  // n upper bounds of x, +∞ allowed
};

}  // namespace servowalk::qp
