#pragma once

#include <random>

#include "servowalk/qp/problem.hpp"
#include "servowalk/qp/result.hpp"

namespace servowalk::qp::testing {

// How a random feasible problem is drawn: a point x_feasible is chosen first and every
// constraint is built to hold at it, so the problem is feasible by construction.
struct RandomProblemShape {
  Dimensions dimensions;
  double hessian_shift = 0.1;       // H = MᵀM/n + shift·I
  double cost_scale = 5.0;          // g ~ cost_scale·N(0, 1): pushes the optimum to the boundary
  double finite_bound_share = 0.5;  // chance that each side of a bound on x is finite
  double pinned_row_share = 0.03;   // chance that a row has l = u
};

// M in padded storage (padding.hpp: paddedSize(rows) rows, zero past M's), as choleskyInPlace
// takes it.
Eigen::MatrixXd paddedCopy(const Eigen::MatrixXd& M);

// A rows x cols matrix of independent standard normal entries.
Eigen::MatrixXd gaussian(std::mt19937& rng, Eigen::Index rows, Eigen::Index cols);

// A random dimension set with n variables: up to n/2 equalities and up to 2n inequalities.
Dimensions randomDimensions(std::mt19937& rng, int n);
Problem randomFeasibleProblem(std::mt19937& rng, const RandomProblemShape& shape);

// A rows x cols matrix whose rows are standard normal inside a random span of columns and
// zero outside it, in runs of 1 to 8 rows that share a span.
Eigen::MatrixXd gaussianInSpans(std::mt19937& rng, Eigen::Index rows, Eigen::Index cols);
// A random feasible problem with a controller's structure: H dense on a leading block of
// random size and diagonal after it, every row of A and C zero outside a random span.
Problem randomStructuredProblem(std::mt19937& rng, const RandomProblemShape& shape);

// KKT residuals of a result, each scaled to be dimensionless (see kkt_residuals.cpp).
struct KktResiduals {
  double stationarity = 0.0;     // ‖Hx + g − Aᵀy_eq − Cᵀy_in − y_b‖∞, relative
  double primal = 0.0;           // largest constraint violation, relative to 1 + ‖x‖∞
  double dual = 0.0;             // largest multiplier of the wrong sign or on an infinite side
  double complementarity = 0.0;  // largest |y|·gap, relative to 1 + ‖y‖∞
  [[nodiscard]] double worst() const;
};

KktResiduals kktResiduals(const Problem& problem, const Result& result);

}  // namespace servowalk::qp::testing
