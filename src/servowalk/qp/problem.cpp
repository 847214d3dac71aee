#include "servowalk/qp/problem.hpp"

#include <cmath>
#include <limits>

namespace servowalk::qp {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// 0·v is ±0 for every finite v and NaN for ±∞ and NaN: one vectorised sum finds any of them,
// where Eigen's allFinite() tests entry by entry.
template <typename Derived>
bool isFinite(const Eigen::DenseBase<Derived>& m) {
  return !std::isnan((m.derived().array() * 0.0).sum());
}

// Interval bounds lower ≤ upper, none NaN (a comparison with NaN is false), and each side able
// to hold some value: one pass without early exit, which the compiler vectorises.
bool areValidBounds(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
  if (lower.size() != upper.size()) {
    return false;
  }
  bool valid = true;
  for (Eigen::Index i = 0; i < lower.size(); ++i) {
    valid &= (lower(i) <= upper(i)) & (lower(i) < kInfinity) & (upper(i) > -kInfinity);
  }
  return valid;
}

}  // namespace

Problem::Problem(const Dimensions& dimensions) {
  resize(dimensions);
}

void Problem::resize(const Dimensions& dimensions) {
  const int n = dimensions.variables;
  H.setIdentity(n, n);
  g.setZero(n);
  A.setZero(dimensions.equalities, n);
  b.setZero(dimensions.equalities);
  C.setZero(dimensions.inequalities, n);
  l.setConstant(dimensions.inequalities, -kInfinity);
  u.setConstant(dimensions.inequalities, kInfinity);
  x_lower.setConstant(n, -kInfinity);
  x_upper.setConstant(n, kInfinity);
}

Dimensions Problem::dimensions() const {
  return {static_cast<int>(g.size()), static_cast<int>(A.rows()), static_cast<int>(C.rows())};
}

bool Problem::isValid() const {
  const Eigen::Index n = g.size();
  const bool sizes_match = H.rows() == n && H.cols() == n && A.cols() == n &&
                           b.size() == A.rows() && C.cols() == n && l.size() == C.rows() &&
                           x_lower.size() == n;
  return sizes_match && isFinite(H) && isFinite(g) && isFinite(A) && isFinite(b) && isFinite(C) &&
         areValidBounds(l, u) && areValidBounds(x_lower, x_upper);
}

}  // namespace servowalk::qp
