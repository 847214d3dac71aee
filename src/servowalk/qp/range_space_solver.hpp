#pragma once

#include <Eigen/Core>
#include <vector>

namespace servowalk::qp {

// The equality-constrained QP  min ½ xᵀHx + gᵀx  subject to  Nᵀx = b  and  x_B = x̄_B  on a
// guessed active set: q normals N and the variables B held at a bound. Eliminating x_B
// leaves the free variables F, with H_FF = L Lᵀ, and the QR of M = L⁻¹N_F = Q [R; 0] gives
//   u = R⁻¹ (R⁻ᵀ b̂ + Q₁ᵀ c),  x_F = L⁻ᵀ Q [R⁻ᵀ b̂; −Q₂ᵀ c],  c = L⁻¹ (g_F + H_FB x̄_B),
// b̂ = b − N_Bᵀ x̄_B: G&I's (1983, §3) x = J₁R⁻ᵀb − J₂J₂ᵀg and u = R⁻¹(R⁻ᵀb + J₁ᵀg) with
// J = L⁻ᵀQ never formed. Q stays a product of reflections and rotations, so a set costs
// O(|F|²q) against O(n³) for J. A normal is appended by one more reflection and removed by a
// sweep of Givens rotations on R (as G&I 1983, §4, drop one), both recorded in Q; a change
// of B means factoring again. Sized once; nothing allocates after resize().
class RangeSpaceSolver {
 public:
  // Sizes for n variables and up to max_changes appends and removals after each factor().
  void resize(int n, int max_changes);
  [[nodiscard]] int activeCount() const { return q_; }

  // Factors H_FF + regularisation·I over the variables with fixed[i] == 0 (H's lower
  // triangle read), or uses the leading block of L_H (the factor of H + regularisation·I,
  // diagonal from row L_H_dense on) when F is {0, …, |F|−1}, which must then stay as it is
  // while this solver is used; false if it is not positive definite. Empties the set of
  // normals.
  bool factorHessian(const Eigen::MatrixXd& H, double regularisation, const std::vector<int>& fixed,
                     const Eigen::MatrixXd& L_H, Eigen::Index L_H_dense);
  [[nodiscard]] int freeCount() const { return nf_; }
  // Writes sign·row restricted to the free variables as the j-th normal, before factor()
  // (j < q) or append() (j = activeCount()).
  void setNormal(int j, const Eigen::Ref<const Eigen::VectorXd>& row, double sign);
  // Writes sign·e_i as the j-th normal; only when no variable is fixed.
  void setUnitNormal(int j, int i, double sign);
  // Factors the q normals set; false if one of them has a part outside the span of those
  // before it below `dependency_tolerance`·‖L⁻¹nⱼ‖ (as G&I judge it).
  bool factor(int q, double dependency_tolerance);
  // Appends the normal set at activeCount(); false, and the set unchanged, if it is dependent
  // on the others (as factor() judges it) or |F| normals are in.
  bool append(double dependency_tolerance);
  // Removes the k-th normal (0-based, in order of entry); false, and the factors unusable,
  // once max_changes changes have been made since factor().
  bool remove(int k);
  // Stores g_F + H_FB x̄_B for solve(), from x_fixed: x̄_B on B and 0 on F; before every
  // factor(), which takes it to c. H's lower triangle is read; it is diagonal from row H_dense
  // on (hessian_product.hpp).
  void setCost(const Eigen::MatrixXd& H, Eigen::Index H_dense, const Eigen::VectorXd& g,
               const Eigen::VectorXd& x_fixed);
  // Writes x_F into x (x_B untouched) and u for the right-hand sides b̂ of the normals.
  void solve(const Eigen::Ref<const Eigen::VectorXd>& b_hat, Eigen::VectorXd& x,
             Eigen::Ref<Eigen::VectorXd> u);
  // u alone for the right-hand sides b̂ of the normals: u = R⁻¹(R⁻ᵀb̂ + Q₁ᵀc), as solve()
  // computes it, with no x (so no pass of Q on x; Qᵀc is kept, and only the operations made
  // since it was last brought up to date meet it).
  void solveMultipliers(const Eigen::Ref<const Eigen::VectorXd>& b_hat,
                        Eigen::Ref<Eigen::VectorXd> u);
  // Adds to x_F and u the solution of the same problem with no cost (c = 0) and right-hand
  // sides r: x_F += L⁻ᵀQ [R⁻ᵀr; 0], u += R⁻¹R⁻ᵀr, a step of iterative refinement.
  void correct(const Eigen::Ref<const Eigen::VectorXd>& r, Eigen::VectorXd& x,
               Eigen::Ref<Eigen::VectorXd> u);

 private:
  // One factor of Q = O₁ O₂ ⋯: reflection `index` (I − τ v vᵀ, v in column `index` of V_, τ
  // in tau_(index)), or a Givens rotation G of entries (index, index + 1).
  struct Operation {
    bool is_reflection = true;
    int index = 0;
    double c = 1.0;
    double s = 0.0;
  };

  // The lower Cholesky factor of H_FF: the leading block of *factor_.
  [[nodiscard]] Eigen::Block<const Eigen::MatrixXd> choleskyFactor() const;

  // V_ holds its columns padded (padding.hpp), and a reflection's vector is zero outside the
  // entries it acts on, so that the QR's updates run on whole blocks of rows and a reflection
  // applies as its whole column.
  // Zeroes column j of V_ above start, and from |F| to the padding.
  void clearOutsideReflection(int j, int start);

  // Makes the reflection that zeroes v below entry start (v(start) becomes β) and records it.
  double reflectTail(Eigen::VectorXd& v, int start);
  // v ← O_first+1 ⋯ O_last v (or its transpose), on the first |F| entries of v (padded, zero
  // past |F|).
  void applyOperations(Eigen::VectorXd& v, std::size_t first, std::size_t last,
                       bool transpose) const;
  void applyQ(Eigen::VectorXd& v) const;
  // qc_ ← Qᵀc: the operations made since it was last brought up to date applied to it.
  void updateQc();
  // With z the first q entries of w_ (the right-hand sides): z ← R⁻ᵀz and y_ ← L⁻ᵀQ [z; t]
  // over F, t = −Q₂ᵀc with the cost and 0 without; the x part of solve() and correct().
  void solvePrimal(bool with_cost);
  // u = R⁻¹(z + Q₁ᵀc) for z = R⁻ᵀb̂ in the first q entries of w_: the multipliers' last
  // steps, which solve() and solveMultipliers() share.
  void finishMultipliers(Eigen::Ref<Eigen::VectorXd>& u);
  // The first q entries of w_ ← R⁻¹ times themselves (R⁻ᵀ with `transpose`).
  void solveWithR(bool transpose);
  // R(j, j) = value, and its reciprocal for the solves with R.
  void setDiagonalOfR(int j, double value);

  std::vector<int> free_;  // the free variables F in increasing order, |F| = nf_ of them
  // n×n storage, its columns padded, of the lower Cholesky factor of H_FF when F is not a prefix
  Eigen::MatrixXd L_;
  // L_, or the caller's L_H: set by every factorHessian(), before the factor is used.
  const Eigen::MatrixXd* factor_ = nullptr;
  // p×(n+1) storage, as V_'s, of the normals N_F set for factor() and append(); append() turns
  // its column into L⁻¹n, and factor() swaps it with V_.
  Eigen::MatrixXd M_;
  Eigen::MatrixXd R_;  // n×n storage of R, its top-left q×q upper triangle in use
  Eigen::VectorXd R_inverse_diagonal_;  // n, 1/R(j, j) for j < q
  Eigen::VectorXd L_inverse_diagonal_;  // n, 1/L(i, i) of H_FF's factor, for i < |F|
  // p×(n+1) (p = n padded): reflection j's vector from (start, j) on; factor() takes c through
  // the QR in the column after the normals'.
  Eigen::MatrixXd V_;
  std::vector<Operation> operations_;  // Q = O₁ O₂ ⋯ in this order
  Eigen::VectorXd tau_;                // n, τ of the reflection in each column of V_
  int reflections_ = 0;                // columns of V_ in use
  Eigen::VectorXd c_;                  // n, g_F + H_FB x̄_B (first nf_ entries)
  Eigen::VectorXd qc_;                 // p, Qᵀc for the first applied_ operations
  std::size_t applied_ = 0;
  Eigen::VectorXd w_;      // p, scratch
  Eigen::VectorXd y_;      // p, scratch
  Eigen::MatrixXd panel_;  // p×kPaddedRows, scratch for L⁻¹N (cholesky.hpp)
  int max_operations_ = 0;
  int n_ = 0;
  int nf_ = 0;
  int padded_free_ = 0;     // paddedSize(|F|)
  Eigen::Index dense_ = 0;  // L_ (over the free variables) is diagonal from this row on
  int q_ = 0;
};

}  // namespace servowalk::qp
