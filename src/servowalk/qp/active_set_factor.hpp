#pragma once

#include <Eigen/Core>

namespace servowalk::qp {

// The factors that Goldfarb & Idnani (1983, §3) keep for the active set: with H = L Lᵀ and
// N (n×q) the normals of the q active constraints, L⁻¹ N = Q [R; 0] (Q orthogonal, R upper
// triangular q×q) and J = L⁻ᵀ Q = [J₁ J₂] (J₁ n×q). Adding a constraint is one Householder
// reflection of J₂ and dropping one is a sweep of Givens rotations, O(n²) each: the factors
// are updated, never recomputed.
class ActiveSetFactor {
 public:
  ActiveSetFactor() = default;
  explicit ActiveSetFactor(int n) { resize(n); }
  void resize(int n);

  // Empties the active set: J = L⁻ᵀ, q = 0.
  void reset(const Eigen::MatrixXd& L_inverse_transpose);
  [[nodiscard]] int activeCount() const { return q_; }

  // Makes sign·row the candidate normal n, with d = Jᵀ n (G&I 1983, §4, step 2(a)).
  void setNormal(const Eigen::Ref<const Eigen::VectorXd>& row, double sign);
  // Makes sign·e_i the candidate normal (a bound on x_i): d = sign·J.row(i)ᵀ in O(n).
  void setUnitNormal(int i, double sign);
  // ‖d₂‖² = nᵀ z, the curvature of the primal step; 0 when n depends on the active normals.
  [[nodiscard]] double nullSpaceSquaredNorm() const;
  // ‖d‖² = ‖L⁻¹ n‖², the scale against which ‖d₂‖² is judged.
  [[nodiscard]] double squaredNorm() const { return d_.squaredNorm(); }
  // z = J₂ d₂, the primal step direction (G&I 1983, §4, step 2(a)); kept for append().
  Eigen::VectorBlock<const Eigen::VectorXd> primalDirection();
  // r = R⁻¹ d₁, minus the dual step direction of the active multipliers (same step).
  void dualDirection(Eigen::Ref<Eigen::VectorXd> r) const;
  // Appends the candidate normal to the active set; requires nullSpaceSquaredNorm() > 0.
  void append();
  // Removes the k-th active constraint (0-based, in order of entry). The candidate stays:
  // J ← J G turns d into Gᵀd, so n is not multiplied again.
  void remove(int k);
  // The minimiser x of ½ xᵀHx + gᵀx on {x : Nᵀx = b} and its multipliers u (Hx + g = N u):
  // x = J₁ R⁻ᵀ b − J₂ J₂ᵀ g and u = R⁻¹ (R⁻ᵀ b + J₁ᵀ g), from L⁻¹N = Q₁R.
  void solveOnActiveSet(const Eigen::VectorXd& g, const Eigen::Ref<const Eigen::VectorXd>& b,
                        Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> u);

 private:
  // J and R are stored with their columns padded (padding.hpp), for Jᵀn, J₂d₂ and the
  // rank-one and Givens updates.
  // Copies v into the head of padded_ (its tail stays zero) and returns all of it.
  const Eigen::VectorXd& padded(const Eigen::Ref<const Eigen::VectorXd>& v);

  Eigen::MatrixXd J_;  // p×n (p = n padded), L⁻ᵀ Q in its top n rows
  Eigen::MatrixXd R_;  // p×n storage of R, its top-left q×q upper triangle in use
  Eigen::VectorXd R_inverse_diagonal_;  // n, 1/R(j, j) for j < q, for the solves with R
  Eigen::VectorXd d_;                   // n, Jᵀ n of the candidate normal n
  Eigen::VectorXd z_;       // p, J₂ d₂ of the candidate, valid when has_z_ (0 past n)
  Eigen::VectorXd w_;       // p, scratch: J₂ v in append(), Jᵀ g in solveOnActiveSet()
  Eigen::VectorXd x_;       // p, scratch: x in solveOnActiveSet()
  Eigen::VectorXd padded_;  // p, a vector of length n followed by zeros
  int n_ = 0;
  int q_ = 0;
  bool has_z_ = false;
};

}  // namespace servowalk::qp
