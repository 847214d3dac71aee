#include "alglib_reference.hpp"

#include <optimization.h>

#include <limits>

namespace servowalk::qp::testing {
namespace {

void copy(const Eigen::VectorXd& from, alglib::real_1d_array& to) {
  for (Eigen::Index i = 0; i < from.size(); ++i) {
    to[i] = from(i);
  }
}

// ALGLIB wants ±∞ as its own constants.
double toAlglib(double bound) {
  if (bound == -std::numeric_limits<double>::infinity()) {
    return alglib::fp_neginf;
  }
  if (bound == std::numeric_limits<double>::infinity()) {
    return alglib::fp_posinf;
  }
  return bound;
}

}  // namespace

struct AlglibQp::State {
  Algorithm algorithm;
  alglib::minqpstate qp;
  alglib::minqpreport report;
  alglib::real_2d_array H, rows;
  alglib::real_1d_array g, x_lower, x_upper, rows_lower, rows_upper, scale, x;
};

AlglibQp::AlglibQp(const Dimensions& d, double tolerance, Algorithm algorithm)
    : state_(std::make_unique<State>()), x_(Eigen::VectorXd::Zero(d.variables)) {
  State& s = *state_;
  const int n = d.variables;
  const int m = d.equalities + d.inequalities;
  s.algorithm = algorithm;
  alglib::minqpcreate(n, s.qp);
  s.H.setlength(n, n);
  s.rows.setlength(m, n);
  for (auto* v : {&s.g, &s.x_lower, &s.x_upper, &s.scale, &s.x}) {
    v->setlength(n);
  }
  s.rows_lower.setlength(m);
  s.rows_upper.setlength(m);
  for (int i = 0; i < n; ++i) {
    s.scale[i] = 1.0;
  }
  alglib::minqpsetscale(s.qp, s.scale);
  switch (algorithm) {
    case Algorithm::kDenseIpm:
      alglib::minqpsetalgodenseipm(s.qp, tolerance);
      break;
    case Algorithm::kDenseAul:
      alglib::minqpsetalgodenseaul(s.qp, tolerance, 1e4, 0);
      break;
    case Algorithm::kBleic:
      alglib::minqpsetalgobleic(s.qp, 0.0, 0.0, tolerance, 0);
      break;
  }
}

AlglibQp::AlglibQp(AlglibQp&&) noexcept = default;
AlglibQp& AlglibQp::operator=(AlglibQp&&) noexcept = default;
AlglibQp::~AlglibQp() = default;

bool AlglibQp::solve(const Problem& p) {
  State& s = *state_;
  const Eigen::Index n = p.g.size();
  const Eigen::Index n_eq = p.A.rows();
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      s.H[i][j] = p.H(i, j);
    }
    s.x_lower[i] = toAlglib(p.x_lower(i));
    s.x_upper[i] = toAlglib(p.x_upper(i));
  }
  for (Eigen::Index r = 0; r < n_eq + p.C.rows(); ++r) {
    const bool equality = r < n_eq;
    const auto row = equality ? p.A.row(r) : p.C.row(r - n_eq);
    for (Eigen::Index j = 0; j < n; ++j) {
      s.rows[r][j] = row(j);
    }
    s.rows_lower[r] = equality ? p.b(r) : toAlglib(p.l(r - n_eq));
    s.rows_upper[r] = equality ? p.b(r) : toAlglib(p.u(r - n_eq));
  }
  copy(p.g, s.g);
  alglib::minqpsetquadraticterm(s.qp, s.H, false);
  alglib::minqpsetlinearterm(s.qp, s.g);
  alglib::minqpsetbc(s.qp, s.x_lower, s.x_upper);
  if (n_eq + p.C.rows() > 0) {
    alglib::minqpsetlc2dense(s.qp, s.rows, s.rows_lower, s.rows_upper);
  }
  alglib::minqpoptimize(s.qp);
  alglib::minqpresults(s.qp, s.x, s.report);
  for (Eigen::Index i = 0; i < n; ++i) {
    x_(i) = s.x[i];
  }
  return s.report.terminationtype > 0;
}

}  // namespace servowalk::qp::testing
