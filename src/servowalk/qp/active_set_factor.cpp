#include "servowalk/qp/active_set_factor.hpp"

#include <Eigen/Jacobi>
#include <algorithm>
#include <utility>

#include "servowalk/qp/aligned_products.hpp"
#include "servowalk/qp/householder.hpp"
#include "servowalk/qp/padding.hpp"
#include "servowalk/qp/triangular_solve.hpp"

namespace servowalk::qp {

void ActiveSetFactor::resize(int n) {
  const int p = paddedSize(n);
  n_ = n;
  q_ = 0;
  J_.setZero(p, n);
  J_.topRows(n).setIdentity();
  R_.setZero(p, n);
  R_inverse_diagonal_.setZero(n);
  d_.setZero(n);
  z_.setZero(p);
  w_.setZero(p);
  x_.setZero(p);
  padded_.setZero(p);
  has_z_ = false;
}

void ActiveSetFactor::reset(const Eigen::MatrixXd& L_inverse_transpose) {
  J_.topRows(n_) = L_inverse_transpose;
  q_ = 0;
  has_z_ = false;
}

const Eigen::VectorXd& ActiveSetFactor::padded(const Eigen::Ref<const Eigen::VectorXd>& v) {
  padded_.head(n_) = v;
  return padded_;
}

void ActiveSetFactor::setNormal(const Eigen::Ref<const Eigen::VectorXd>& row, double sign) {
  multiplyAlignedTranspose(J_, 0, 0, J_.rows(), padded(row).data(), sign, d_);
  has_z_ = false;
}

void ActiveSetFactor::setUnitNormal(int i, double sign) {
  d_ = sign * J_.row(i).transpose();
  has_z_ = false;
}

double ActiveSetFactor::nullSpaceSquaredNorm() const {
  return d_.tail(n_ - q_).squaredNorm();
}

Eigen::VectorBlock<const Eigen::VectorXd> ActiveSetFactor::primalDirection() {
  if (!has_z_) {
    multiplyAligned(J_, 0, q_, J_.rows(), d_.tail(n_ - q_), z_.data());
    has_z_ = true;
  }
  return std::as_const(z_).head(n_);
}

void ActiveSetFactor::dualDirection(Eigen::Ref<Eigen::VectorXd> r) const {
  r = d_.head(q_);
  solveTriangularVector(R_.topLeftCorner(q_, q_), Triangle::kUpper, false,
                        R_inverse_diagonal_.head(q_), r);
}

void ActiveSetFactor::append() {
  // A reflection P with P d₂ = β e₁ turns J₂ into J₂ P, so that Jᵀ n = [d₁; β; 0]
  // (G&I 1983, §4, adding a constraint; a Householder form of their Givens sweep).
  // With v = (d₂ − β e₁)/(d₂(0) − β), J₂ v = (z − β J₂ e₁)/(d₂(0) − β) reuses z = J₂ d₂, so
  // J₂ P = J₂ − τ (J₂ v) vᵀ costs one rank-one update.
  const int m = n_ - q_;
  primalDirection();
  auto d2 = d_.tail(m);
  auto J2 = J_.rightCols(m);
  const double d2_head = d2(0);
  double tau = 0.0;
  const double beta = makeReflection(d2, tau);
  if (tau != 0.0) {
    w_ = (tau / (d2_head - beta)) * (z_ - beta * J2.col(0));
    subtractAlignedOuterProduct(w_, d2, J_, 0, q_, J_.rows());
  }
  R_.col(q_).head(q_) = d_.head(q_);
  R_(q_, q_) = beta;
  R_inverse_diagonal_(q_) = 1.0 / beta;
  ++q_;
  has_z_ = false;
}

void ActiveSetFactor::remove(int k) {
  // Deleting column k leaves R upper Hessenberg from column k on; Givens rotations G on
  // rows (j, j+1) restore it and J ← J G keeps L⁻¹N = Q R (G&I 1983, §4, dropping).
  for (int j = k; j < q_ - 1; ++j) {
    R_.col(j).head(j + 2) = R_.col(j + 1).head(j + 2);
  }
  for (int j = k; j < q_ - 1; ++j) {
    Eigen::JacobiRotation<double> G;
    G.makeGivens(R_(j, j), R_(j + 1, j), &R_(j, j));
    R_(j + 1, j) = 0.0;
    R_inverse_diagonal_(j) = 1.0 / R_(j, j);
    R_.middleCols(j + 1, q_ - 2 - j).applyOnTheLeft(j, j + 1, G.adjoint());
    J_.applyOnTheRight(j, j + 1, G);
    d_.applyOnTheLeft(j, j + 1, G.adjoint());
  }
  --q_;
  has_z_ = false;
}

void ActiveSetFactor::solveOnActiveSet(const Eigen::VectorXd& g,
                                       const Eigen::Ref<const Eigen::VectorXd>& b,
                                       Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> u) {
  // x = J [R⁻ᵀb; −J₂ᵀg], one product with all of J.
  const auto R = R_.topLeftCorner(q_, q_);
  const auto R_inverse_diagonal = R_inverse_diagonal_.head(q_);
  multiplyAlignedTranspose(J_, 0, 0, J_.rows(), padded(g).data(), 1.0, w_.head(n_));
  u = b;
  solveTriangularVector(R, Triangle::kUpper, true, R_inverse_diagonal, u);
  padded_.head(q_) = u;
  padded_.segment(q_, n_ - q_) = -w_.segment(q_, n_ - q_);
  multiplyAligned(J_, 0, 0, J_.rows(), padded_.head(n_), x_.data());
  x = x_.head(n_);
  u += w_.head(q_);
  solveTriangularVector(R, Triangle::kUpper, false, R_inverse_diagonal, u);
}

}  // namespace servowalk::qp
