#include "servowalk/qp/range_space_solver.hpp"

#include <Eigen/Jacobi>
#include <algorithm>
#include <array>

#include "servowalk/qp/aligned_products.hpp"
#include "servowalk/qp/cholesky.hpp"
#include "servowalk/qp/hessian_product.hpp"
#include "servowalk/qp/householder.hpp"
#include "servowalk/qp/padding.hpp"
#include "servowalk/qp/triangular_solve.hpp"

namespace servowalk::qp {
void RangeSpaceSolver::resize(int n, int max_changes) {
  n_ = n;
  nf_ = 0;
  q_ = 0;
  free_.clear();
  free_.reserve(n);
  const int p = paddedSize(n);
  L_.setZero(p, n);      // padded for choleskyInPlace
  M_.setZero(p, n + 1);  // as V_, whose storage it takes in factor()
  R_.setZero(n, n);
  R_inverse_diagonal_.setZero(n);
  L_inverse_diagonal_.setZero(n);
  V_.setZero(p, n + 1);  // one column more than the normals', for c (factor())
  tau_.setZero(n);
  // n reflections when factored, then at most n rotations or one reflection per change.
  max_operations_ = n * (1 + max_changes);
  operations_.clear();
  operations_.reserve(max_operations_);
  reflections_ = 0;
  c_.setZero(n);
  qc_.setZero(p);
  applied_ = 0;
  w_.setZero(p);
  y_.setZero(p);
  panel_.setZero(p, kPaddedRows);
}

bool RangeSpaceSolver::factorHessian(const Eigen::MatrixXd& H, double regularisation,
                                     const std::vector<int>& fixed, const Eigen::MatrixXd& L_H,
                                     Eigen::Index L_H_dense) {
  q_ = 0;
  free_.clear();
  for (int i = 0; i < n_; ++i) {
    if (fixed[i] == 0) {
      free_.push_back(i);
    }
  }
  nf_ = static_cast<int>(free_.size());
  padded_free_ = paddedSize(nf_);
  // Past |F| the vectors that meet the reflections hold zeros.
  for (Eigen::VectorXd* v : {&qc_, &w_, &y_}) {
    v->tail(v->size() - nf_).setZero();
  }
  if (nf_ == 0 || free_.back() == nf_ - 1) {
    // F = {0, …, nf−1}: the Cholesky factor of H_FF is the leading block of H's.
    factor_ = &L_H;
    dense_ = std::min<Eigen::Index>(L_H_dense, nf_);
    L_inverse_diagonal_.head(nf_) = choleskyFactor().diagonal().cwiseInverse();
    return true;
  }
  factor_ = &L_;
  auto L = L_.topLeftCorner(nf_, nf_);
  for (int k = 0; k < nf_; ++k) {
    for (int i = k; i < nf_; ++i) {
      L(i, k) = H(free_[i], free_[k]);
    }
  }
  L.diagonal().array() += regularisation;
  dense_ = choleskyInPlace(L_, nf_);
  L_inverse_diagonal_.head(nf_) = L.diagonal().cwiseInverse();
  return dense_ >= 0;
}

Eigen::Block<const Eigen::MatrixXd> RangeSpaceSolver::choleskyFactor() const {
  return factor_->topLeftCorner(nf_, nf_);
}

void RangeSpaceSolver::setNormal(int j, const Eigen::Ref<const Eigen::VectorXd>& row, double sign) {
  if (nf_ == n_) {
    M_.col(j).head(n_) = sign * row;
    return;
  }
  for (int k = 0; k < nf_; ++k) {
    M_(k, j) = sign * row(free_[k]);
  }
}

void RangeSpaceSolver::setUnitNormal(int j, int i, double sign) {
  M_.col(j).head(nf_).setZero();
  M_(i, j) = sign;
}

bool RangeSpaceSolver::factor(int q, double dependency_tolerance) {
  // Right-looking Householder QR of M in V_: w = τ Tᵀv, T ← T − v wᵀ on the trailing block.
  // c rides along as column q, so that Qᵀc comes out of the trailing updates instead of a
  // pass of Q on one vector.
  q_ = 0;
  operations_.clear();
  reflections_ = 0;
  if (q > nf_) {
    return false;
  }
  // The normals' storage becomes V_ (a swap of buffers, in place of a copy); M_ takes the old
  // reflections' as scratch for the appends.
  V_.swap(M_);
  V_.block(nf_, 0, padded_free_ - nf_, q + 1).setZero();
  solveLowerInPlace(choleskyFactor(), dense_, L_inverse_diagonal_.head(nf_), V_, q, panel_);
  auto c = V_.col(q).head(nf_);
  c = c_.head(nf_);
  solveLowerVectorInPlace(choleskyFactor(), dense_, L_inverse_diagonal_.head(nf_), false, c);
  const double tolerance = dependency_tolerance * dependency_tolerance;
  for (int j = 0; j < q; ++j) {
    auto column = V_.col(j);
    const double below = column.segment(j + 1, nf_ - j - 1).squaredNorm();
    const double along = column(j) * column(j) + below;
    // The reflections so far are orthogonal: column j keeps the norm of L⁻¹nⱼ.
    if (!(along > tolerance * (column.head(j).squaredNorm() + along))) {
      return false;
    }
    R_.col(j).head(j) = column.head(j);
    setDiagonalOfR(j, makeReflection(column.segment(j, nf_ - j), tau_(j)));
    clearOutsideReflection(j, j);
    // From the aligned start on: v is zero above j, so R's rows there are left as they are.
    const int a = alignedStart(j);
    const int rows = padded_free_ - a;
    auto w = w_.head(q - j);
    multiplyAlignedTranspose(V_, a, j + 1, rows, &V_(a, j), tau_(j), w);
    subtractAlignedOuterProduct(V_.col(j).segment(a, rows), w, V_, a, j + 1, rows);
    operations_.push_back({true, j});
  }
  reflections_ = q;
  q_ = q;
  qc_.head(nf_) = V_.col(q).head(nf_);
  applied_ = operations_.size();
  return true;
}

bool RangeSpaceSolver::append(double dependency_tolerance) {
  if (q_ == nf_ || reflections_ == n_ || static_cast<int>(operations_.size()) >= max_operations_) {
    return false;
  }
  auto m = M_.col(q_).head(nf_);
  solveLowerVectorInPlace(choleskyFactor(), dense_, L_inverse_diagonal_.head(nf_), false, m);
  w_.head(nf_) = m;
  w_.tail(w_.size() - nf_).setZero();
  applyOperations(w_, 0, operations_.size(), true);
  const double outside = w_.segment(q_, nf_ - q_).squaredNorm();
  if (!(outside > dependency_tolerance * dependency_tolerance * m.squaredNorm())) {
    return false;
  }
  R_.col(q_).head(q_) = w_.head(q_);
  setDiagonalOfR(q_, reflectTail(w_, q_));
  ++q_;
  return true;
}

void RangeSpaceSolver::setDiagonalOfR(int j, double value) {
  R_(j, j) = value;
  R_inverse_diagonal_(j) = 1.0 / value;
}

double RangeSpaceSolver::reflectTail(Eigen::VectorXd& v, int start) {
  auto column = V_.col(reflections_).segment(start, nf_ - start);
  column = v.segment(start, nf_ - start);
  const double beta = makeReflection(column, tau_(reflections_));
  clearOutsideReflection(reflections_, start);
  operations_.push_back({true, reflections_});
  ++reflections_;
  return beta;
}

void RangeSpaceSolver::clearOutsideReflection(int j, int start) {
  V_.col(j).head(start).setZero();
  V_.col(j).segment(nf_, padded_free_ - nf_).setZero();
}

bool RangeSpaceSolver::remove(int k) {
  // Deleting column k leaves R upper Hessenberg from column k on; rotations G on rows
  // (j, j+1) restore it and Q ← Q G keeps L⁻¹N_F = Q R (G&I 1983, §4, dropping).
  if (static_cast<int>(operations_.size()) + q_ > max_operations_) {
    q_ = 0;
    return false;
  }
  for (int j = k; j < q_ - 1; ++j) {
    R_.col(j).head(j + 2) = R_.col(j + 1).head(j + 2);
  }
  for (int j = k; j < q_ - 1; ++j) {
    Eigen::JacobiRotation<double> G;
    G.makeGivens(R_(j, j), R_(j + 1, j), &R_(j, j));
    R_inverse_diagonal_(j) = 1.0 / R_(j, j);
    R_(j + 1, j) = 0.0;
    R_.middleCols(j + 1, q_ - 2 - j).applyOnTheLeft(j, j + 1, G.adjoint());
    operations_.push_back({false, j, G.c(), G.s()});
  }
  --q_;
  return true;
}

void RangeSpaceSolver::applyOperations(Eigen::VectorXd& v, std::size_t first, std::size_t last,
                                       bool transpose) const {
  // Qᵀ = ⋯ O₂ᵀ O₁ᵀ applies O₁ first; Q applies the last first.
  auto x = v.head(padded_free_);
  for (std::size_t k = 0; k < last - first; ++k) {
    const Operation& o = operations_[transpose ? first + k : last - 1 - k];
    if (o.is_reflection) {
      const auto m = V_.col(o.index).head(padded_free_);
      x -= (tau_(o.index) * m.dot(x)) * m;
    } else {
      const Eigen::JacobiRotation<double> G(o.c, o.s);
      x.applyOnTheLeft(o.index, o.index + 1, transpose ? G.adjoint() : G);
    }
  }
}

void RangeSpaceSolver::applyQ(Eigen::VectorXd& v) const {
  applyOperations(v, 0, operations_.size(), false);
}

void RangeSpaceSolver::setCost(const Eigen::MatrixXd& H, Eigen::Index H_dense,
                               const Eigen::VectorXd& g, const Eigen::VectorXd& x_fixed) {
  if (nf_ == n_) {
    c_ = g;
  } else {
    multiplyHessian(H, H_dense, x_fixed, y_.head(n_));
    for (int k = 0; k < nf_; ++k) {
      c_(k) = g(free_[k]) + y_(free_[k]);
    }
    y_.tail(y_.size() - nf_).setZero();  // as the reflections need it
  }
}

void RangeSpaceSolver::updateQc() {
  // Qᵀc is kept: operations appended since the last solve are applied to it only.
  applyOperations(qc_, applied_, operations_.size(), true);
  applied_ = operations_.size();
}

void RangeSpaceSolver::solveMultipliers(const Eigen::Ref<const Eigen::VectorXd>& b_hat,
                                        Eigen::Ref<Eigen::VectorXd> u) {
  updateQc();
  w_.head(q_) = b_hat;
  solveWithR(true);
  finishMultipliers(u);
}

void RangeSpaceSolver::finishMultipliers(Eigen::Ref<Eigen::VectorXd>& u) {
  w_.head(q_) += qc_.head(q_);
  solveWithR(false);
  u = w_.head(q_);
}

void RangeSpaceSolver::solve(const Eigen::Ref<const Eigen::VectorXd>& b_hat, Eigen::VectorXd& x,
                             Eigen::Ref<Eigen::VectorXd> u) {
  updateQc();
  w_.head(q_) = b_hat;
  solvePrimal(true);
  for (int k = 0; k < nf_; ++k) {
    x(free_[k]) = y_(k);
  }
  finishMultipliers(u);
}

void RangeSpaceSolver::correct(const Eigen::Ref<const Eigen::VectorXd>& r, Eigen::VectorXd& x,
                               Eigen::Ref<Eigen::VectorXd> u) {
  w_.head(q_) = r;
  solvePrimal(false);
  for (int k = 0; k < nf_; ++k) {
    x(free_[k]) += y_(k);
  }
  solveWithR(false);
  u += w_.head(q_);
}

void RangeSpaceSolver::solveWithR(bool transpose) {
  solveTriangularVector(R_.topLeftCorner(q_, q_), Triangle::kUpper, transpose,
                        R_inverse_diagonal_.head(q_), w_.head(q_));
}

void RangeSpaceSolver::solvePrimal(bool with_cost) {
  solveWithR(true);
  y_.head(q_) = w_.head(q_);
  if (with_cost) {
    y_.segment(q_, nf_ - q_) = -qc_.segment(q_, nf_ - q_);
  } else {
    y_.segment(q_, nf_ - q_).setZero();
  }
  applyQ(y_);
  solveLowerVectorInPlace(choleskyFactor(), dense_, L_inverse_diagonal_.head(nf_), true,
                          y_.head(nf_));
}

}  // namespace servowalk::qp
