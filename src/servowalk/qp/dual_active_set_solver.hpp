#pragma once

#include <Eigen/Core>
#include <span>
#include <utility>
#include <vector>

#include "servowalk/qp/active_constraint.hpp"
#include "servowalk/qp/active_set_factor.hpp"
#include "servowalk/qp/aligned_products.hpp"
#include "servowalk/qp/options.hpp"
#include "servowalk/qp/problem.hpp"
#include "servowalk/qp/range_space_solver.hpp"
#include "servowalk/qp/result.hpp"
#include "servowalk/qp/status.hpp"

namespace servowalk::qp {

// Dense strictly convex QP solver: the dual active-set method of Goldfarb & Idnani (1983),
// "A numerically stable dual method for solving strictly convex quadratic programs".
// It starts from the unconstrained minimiser and adds violated constraints one at a time,
// keeping every iterate optimal on its active set with non-negative multipliers.
//
// Sized once (constructor or resize), after which solve() neither allocates nor throws.
// The Cholesky factor of H is kept and reused when the next H is bitwise equal (so no
// caller can hand it a stale factor), and a previous active set may seed the next solve.
class DualActiveSetSolver {
 public:
  DualActiveSetSolver() = default;
  explicit DualActiveSetSolver(const Dimensions& dimensions, const Options& options = {});
  void resize(const Dimensions& dimensions);

  [[nodiscard]] const Dimensions& dimensions() const { return dimensions_; }
  [[nodiscard]] Options& options() { return options_; }
  [[nodiscard]] const Options& options() const { return options_; }

  // Solves from the unconstrained minimiser (a cold start).
  const Result& solve(const Problem& problem) { return solve(problem, {}); }
  // Solves from the minimiser on `warm_start` (for instance the previous result's active
  // set, which may alias result().active_set): entries that no longer apply (an infinite
  // side, a normal dependent on those before it) are skipped, an index out of range is
  // kInvalidInput.
  const Result& solve(const Problem& problem, std::span<const ActiveConstraint> warm_start);

  [[nodiscard]] const Result& result() const { return result_; }

 private:
  // How adding one violated constraint ended: it holds now (added, or found to hold after
  // recomputing x) and the next violated constraint is the candidate, or none is left; or
  // the solve stops with a status.
  enum class Step { kNext, kNoneLeft, kStopped };
  // How a change to a warm start left the range-space factors: none was made (the guess is
  // to be checked as it is), kept and updated, or to be factored again (B changed).
  enum class GuessChange { kNone, kFactorKept, kRefactor };

  bool factorHessian(const Eigen::MatrixXd& H);
  void invertFactor();
  void clearActiveSet();
  [[nodiscard]] bool isInRange(std::span<const ActiveConstraint> warm_start) const;
  bool solveOnGuess(const Problem& problem, std::span<const ActiveConstraint> warm_start);
  bool factorGuess(const Problem& problem);
  // b_active_ ← the right-hand sides b̂ of the guess's normals.
  void setGuessRightHandSides(const Problem& problem);
  void solveGuess(const Problem& problem);
  // After a change that kept the factors: drops the normals whose multipliers (from R alone)
  // are negative; kNone if there are none (or the iteration limit would be passed).
  GuessChange dropOnMultipliers(const Problem& problem);
  void solveBoundMultipliers(const Problem& problem);
  GuessChange changeGuess(const Problem& problem, int round);
  // Whether the j-th active constraint is droppable and has a negative multiplier, and how
  // many of the first `count` do.
  [[nodiscard]] bool hasNegativeMultiplier(const Problem& problem, int j) const;
  [[nodiscard]] int negativeMultiplierCount(const Problem& problem, int count) const;
  // Drops those of the first `count` constraints of the guess that have a negative multiplier,
  // each an iteration; `change` is the round's change so far, and the result adds the drops'.
  GuessChange dropNegativeMultipliers(const Problem& problem, int count, GuessChange change);
  // The most iterations the changes to a guess may take (past them it goes to G&I as it is).
  [[nodiscard]] int guessIterationLimit() const;
  // The constraints that the last findMostViolated() found violated.
  [[nodiscard]] int violatedCount() const;
  // Drops the j-th constraint of the guess, from the range-space factors too if `factored`
  // (they are still usable): kRefactor if they must be made again.
  GuessChange dropFromGuess(int j, bool factored);
  // Adds c to the guess, to the range-space factors too if `factored`: kNone if it is
  // dependent on the guess or the guess is full.
  GuessChange addToGuess(const Problem& problem, const ActiveConstraint& c, bool factored);
  [[nodiscard]] bool isVerifiedOptimal(const Problem& problem);
  // steps: the corrections made (x is as solveGuess left it when 0).
  bool refineOnGuess(const Problem& problem, int& steps);
  void setGuessNormal(const Problem& problem, const ActiveConstraint& c, int j);
  void startUnconstrained(const Problem& problem);
  Status addEqualities(const Problem& problem);
  Status warmStart(const Problem& problem, std::span<const ActiveConstraint> warm_start);
  Status iterate(const Problem& problem);
  Status refine(const Problem& problem);
  // The most violated constraint at x, from C x in double: false if none is.
  bool findMostViolated(const Problem& problem, ActiveConstraint& violated);
  // A violated constraint at x, the most violated by C x in single precision when that one is
  // violated in double too; else findMostViolated.
  bool findViolated(const Problem& problem, ActiveConstraint& violated);
  void multiplyInSingle(const Problem& problem);
  // The most violated constraint by Cx_ and x (findMostViolated's choice), leaving every
  // constraint's violation in row_gap_ and bound_gap_.
  bool selectMostViolated(const Problem& problem, ActiveConstraint& violated);
  // Row i or bound i on the side that the last findMostViolated() found it outside of.
  [[nodiscard]] ActiveConstraint violatedRow(const Problem& problem, int i) const;
  [[nodiscard]] ActiveConstraint violatedBound(const Problem& problem, int i) const;
  // Adds the candidate `constraint` (setCandidate made it), which then holds; on kNext
  // `constraint` is the next candidate.
  Step addConstraint(const Problem& problem, ActiveConstraint& constraint, Status& status);
  // The next candidate, if some constraint is violated: findViolated, then setCandidate.
  Step setNextCandidate(const Problem& problem, ActiveConstraint& constraint);
  void solveOnActiveSet(const Problem& problem);
  void fillActiveRightHandSide(const Problem& problem);
  [[nodiscard]] int mostNegativeMultiplier(const Problem& problem) const;
  void dropNegativeMultipliers(const Problem& problem);
  const Result& finish(const Problem& problem, Status status);

  // Makes the constraint's normal the candidate.
  void setCandidate(const Problem& problem, const ActiveConstraint& constraint);
  // Appends the candidate `constraint` with its multiplier to the active set and the factors.
  void activate(const ActiveConstraint& constraint, double multiplier);
  void deactivate(int k);
  [[nodiscard]] bool isUsable(const Problem& problem, const ActiveConstraint& constraint) const;
  // Distance by which x violates the constraint's hyperplane, ≤ 0 when it holds.
  [[nodiscard]] double violation(const Problem& problem, const ActiveConstraint& constraint) const;
  // ‖n‖ of the constraint's row (1 for a bound).
  [[nodiscard]] double rowNorm(const ActiveConstraint& constraint) const;
  [[nodiscard]] bool isDependent() const;
  [[nodiscard]] bool isDroppable(const Problem& problem, const ActiveConstraint& constraint) const;
  [[nodiscard]] bool isActive(const ActiveConstraint& constraint) const;
  void setActive(const ActiveConstraint& constraint, bool active);

  Dimensions dimensions_;
  Options options_;
  Result result_;

  // What the factor below read of the H it factored, for the reuse test: the dense block's
  // lower triangle and the diagonal after it (that H being zero left of the diagonal past the
  // block).
  Eigen::MatrixXd H_factored_;
  // n×n lower Cholesky factor, H = L Lᵀ, its columns padded (paddedSize(n)×n storage,
  // cholesky.hpp): only the leading dense_size_ block's lower triangle and the diagonal after it
  // are written and read.
  Eigen::MatrixXd L_;
  Eigen::Index dense_size_ = 0;          // L_ is diagonal from this row on (cholesky.hpp)
  Eigen::MatrixXd L_inverse_transpose_;  // n×n upper triangular L⁻ᵀ, J of the empty set
  double regularisation_factored_ = 0.0;
  bool has_factor_ = false;
  bool has_inverse_ = false;  // L_inverse_transpose_ is that of L_ (formed when first needed)

  // A warm start is first solved on as given (with a few changes) by the range-space method
  // and kept if it passes the optimality checks; otherwise G&I start from guess_, the guess
  // as it was changed.
  RangeSpaceSolver range_;
  std::vector<ActiveConstraint> guess_;
  // Whether the guess's bounds are eliminated (fixed_[i] = 1 on them) or are normals.
  bool eliminating_bounds_ = false;
  std::vector<int> fixed_;

  // Active set: constraints in order of entry and their multipliers u (Hx + g = N u, G&I's
  // sign convention: u ≥ 0 for inequalities held in their one-sided form nᵀx ≥ b).
  ActiveSetFactor factor_;
  std::vector<ActiveConstraint> active_;
  Eigen::VectorXd u_;
  // 0 while a row (n_ineq) or a bound (n) can enter, −∞ while it is active: added to its
  // distance outside its interval, so that the search for the most violated one skips it.
  Eigen::VectorXd row_closed_;
  Eigen::VectorXd bound_closed_;
  // Iteration count when x and u were last recomputed on the active set (-1: not yet).
  int solved_on_active_set_at_ = -1;

  Eigen::VectorXd row_norm_;          // n_ineq, ‖C_i‖
  Eigen::VectorXd row_inverse_norm_;  // n_ineq, 1/‖C_i‖ (1/DBL_MIN for a zero row)
  Eigen::VectorXd equality_norm_;     // n_eq, ‖A_i‖
  Eigen::VectorXd row_gap_;           // n_ineq, distance of C_i x outside [l_i, u_i]
  Eigen::VectorXd bound_gap_;         // n, distance of x_i outside [x_lower_i, x_upper_i]
  bool has_finite_bound_ = false;     // some x_i has a finite bound (else no bound is searched)
  // Whether changeGuess's last scan found a constraint violated: when the rounds end, x and
  // the guess are still those it scanned.
  bool guess_violated_ = false;
  Eigen::VectorXd Cx_;  // n_ineq, C x at the current iterate
  // C with its rows padded by zeros (padding.hpp), and x likewise, so that the products C x
  // (G&I's, and the warm fast path's, one per round) have a fixed length
  // (aligned_products.hpp); C is copied in every solve when n is not a multiple of
  // kPaddedRows.
  RowMajorMatrix C_padded_;
  Eigen::VectorXd x_padded_;
  bool has_padded_C_ = false;
  // C and x rounded to single precision (their rows padded likewise), and their product, for
  // findViolated. C is rounded when a solve first needs it (has_single_C_).
  SingleRowMajorMatrix C_single_;
  Eigen::VectorXf x_single_;
  Eigen::VectorXf Cx_single_;
  bool has_single_C_ = false;
  Eigen::VectorXd z_;        // n, scratch (unconstrained start, objective)
  Eigen::VectorXd x_fixed_;  // n, a warm start's bounds x̄_B on B, 0 on F
  Eigen::VectorXd r_;        // n, dual step direction of the active multipliers
  // n, right-hand sides of the active constraints (of a refinement's correction in refineOnGuess)
  Eigen::VectorXd b_active_;
};

}  // namespace servowalk::qp
