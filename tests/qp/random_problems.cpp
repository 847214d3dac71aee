#include "random_problems.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "servowalk/qp/padding.hpp"

namespace servowalk::qp::testing {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

double positiveMargin(std::mt19937& rng) {
  // A quarter of the margins are zero, so that x_feasible sits on several constraints.
  std::uniform_real_distribution<double> uniform(-0.5, 2.0);
  return std::max(0.0, uniform(rng));
}

void setRows(std::mt19937& rng, const RandomProblemShape& shape, const Eigen::VectorXd& x,
             Problem& p) {
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const Eigen::VectorXd Cx = p.C * x;
  for (Eigen::Index i = 0; i < p.C.rows(); ++i) {
    const double kind = uniform(rng);
    if (kind < shape.pinned_row_share) {
      p.l(i) = p.u(i) = Cx(i);
      continue;
    }
    p.l(i) = kind < 0.4 ? Cx(i) - positiveMargin(rng) : -kInfinity;
    p.u(i) = kind > 0.3 ? Cx(i) + positiveMargin(rng) : kInfinity;
  }
}

void setBounds(std::mt19937& rng, const RandomProblemShape& shape, const Eigen::VectorXd& x,
               Problem& p) {
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    p.x_lower(i) =
        uniform(rng) < shape.finite_bound_share ? x(i) - positiveMargin(rng) : -kInfinity;
    p.x_upper(i) = uniform(rng) < shape.finite_bound_share ? x(i) + positiveMargin(rng) : kInfinity;
  }
}

}  // namespace

Eigen::MatrixXd paddedCopy(const Eigen::MatrixXd& M) {
  Eigen::MatrixXd padded = Eigen::MatrixXd::Zero(paddedSize(static_cast<int>(M.rows())), M.cols());
  padded.topRows(M.rows()) = M;
  return padded;
}

Eigen::MatrixXd gaussian(std::mt19937& rng, Eigen::Index rows, Eigen::Index cols) {
  std::normal_distribution<double> normal;
  return Eigen::MatrixXd::NullaryExpr(rows, cols, [&] { return normal(rng); });
}

Dimensions randomDimensions(std::mt19937& rng, int n) {
  std::uniform_int_distribution<int> equalities(0, n / 2);
  std::uniform_int_distribution<int> inequalities(0, 2 * n);
  return {n, equalities(rng), inequalities(rng)};
}

Problem randomFeasibleProblem(std::mt19937& rng, const RandomProblemShape& shape) {
  const Dimensions& d = shape.dimensions;
  Problem p(d);
  const Eigen::MatrixXd M = gaussian(rng, d.variables, d.variables);
  p.H = M.transpose() * M / d.variables;
  p.H.diagonal().array() += shape.hessian_shift;
  p.g = shape.cost_scale * gaussian(rng, d.variables, 1);
  const Eigen::VectorXd x_feasible = gaussian(rng, d.variables, 1);
  p.A = gaussian(rng, d.equalities, d.variables);
  p.b = p.A * x_feasible;
  p.C = gaussian(rng, d.inequalities, d.variables);
  setRows(rng, shape, x_feasible, p);
  setBounds(rng, shape, x_feasible, p);
  return p;
}

Eigen::MatrixXd gaussianInSpans(std::mt19937& rng, Eigen::Index rows, Eigen::Index cols) {
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(rows, cols);
  std::uniform_int_distribution<Eigen::Index> run_length(1, 8);
  for (Eigen::Index i = 0; i < rows;) {
    const Eigen::Index run = std::min(run_length(rng), rows - i);
    const Eigen::Index begin = std::uniform_int_distribution<Eigen::Index>(0, cols - 1)(rng);
    const Eigen::Index end = std::uniform_int_distribution<Eigen::Index>(begin + 1, cols)(rng);
    M.block(i, begin, run, end - begin) = gaussian(rng, run, end - begin);
    i += run;
  }
  return M;
}

Problem randomStructuredProblem(std::mt19937& rng, const RandomProblemShape& shape) {
  const Dimensions& d = shape.dimensions;
  const int n = d.variables;
  const int dense = std::uniform_int_distribution<int>(0, n)(rng);
  Problem p(d);
  p.H.setZero();
  if (dense > 0) {
    const Eigen::MatrixXd M = gaussian(rng, dense, dense);
    p.H.topLeftCorner(dense, dense) = M.transpose() * M / dense;
  }
  std::uniform_real_distribution<double> tail(0.1, 2.0);
  for (int i = dense; i < n; ++i) {
    p.H(i, i) = tail(rng);
  }
  p.H.diagonal().array() += shape.hessian_shift;
  p.g = shape.cost_scale * gaussian(rng, n, 1);
  const Eigen::VectorXd x_feasible = gaussian(rng, n, 1);
  p.A = gaussianInSpans(rng, d.equalities, n);
  p.b = p.A * x_feasible;
  p.C = gaussianInSpans(rng, d.inequalities, n);
  setRows(rng, shape, x_feasible, p);
  setBounds(rng, shape, x_feasible, p);
  return p;
}

double KktResiduals::worst() const {
  return std::max({stationarity, primal, dual, complementarity});
}

namespace {

// Violation, wrong-sign multiplier and complementarity product of one two-sided constraint
// lower ≤ value ≤ upper with multiplier y (≥ 0 on the lower side, ≤ 0 on the upper one).
void accumulate(double value, double lower, double upper, double y, KktResiduals& k) {
  k.primal = std::max({k.primal, lower - value, value - upper});
  const double y_lower = std::max(y, 0.0);
  const double y_upper = std::max(-y, 0.0);
  if (std::isinf(lower)) {
    k.dual = std::max(k.dual, y_lower);
  } else {
    k.complementarity = std::max(k.complementarity, y_lower * std::abs(value - lower));
  }
  if (std::isinf(upper)) {
    k.dual = std::max(k.dual, y_upper);
  } else {
    k.complementarity = std::max(k.complementarity, y_upper * std::abs(upper - value));
  }
}

}  // namespace

KktResiduals kktResiduals(const Problem& p, const Result& r) {
  KktResiduals k;
  const Eigen::VectorXd Hx = p.H * r.x;
  const Eigen::VectorXd Ay = p.A.transpose() * r.y_equality;
  const Eigen::VectorXd Cy = p.C.transpose() * r.y_inequality;
  const Eigen::VectorXd gradient = Hx + p.g - Ay - Cy - r.y_bound;
  const double scale = 1.0 + std::max({Hx.lpNorm<Eigen::Infinity>(), p.g.lpNorm<Eigen::Infinity>(),
                                       Ay.lpNorm<Eigen::Infinity>(), Cy.lpNorm<Eigen::Infinity>(),
                                       r.y_bound.lpNorm<Eigen::Infinity>()});
  k.stationarity = gradient.lpNorm<Eigen::Infinity>() / scale;
  const Eigen::VectorXd Ax = p.A * r.x;
  const Eigen::VectorXd Cx = p.C * r.x;
  for (Eigen::Index i = 0; i < Ax.size(); ++i) {
    k.primal = std::max(k.primal, std::abs(Ax(i) - p.b(i)));
  }
  for (Eigen::Index i = 0; i < Cx.size(); ++i) {
    accumulate(Cx(i), p.l(i), p.u(i), r.y_inequality(i), k);
  }
  for (Eigen::Index i = 0; i < r.x.size(); ++i) {
    accumulate(r.x(i), p.x_lower(i), p.x_upper(i), r.y_bound(i), k);
  }
  const double y_max =
      std::max({r.y_equality.lpNorm<Eigen::Infinity>(), r.y_inequality.lpNorm<Eigen::Infinity>(),
                r.y_bound.lpNorm<Eigen::Infinity>()});
  k.primal /= 1.0 + r.x.lpNorm<Eigen::Infinity>();
  k.dual /= 1.0 + y_max;
  k.complementarity /= 1.0 + y_max;
  return k;
}

}  // namespace servowalk::qp::testing
