#include "servowalk/qp/dual_active_set_solver.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <iterator>
#include <limits>
#include <utility>

#include "servowalk/qp/cholesky.hpp"
#include "servowalk/qp/hessian_product.hpp"
#include "servowalk/qp/padding.hpp"
#include "servowalk/qp/triangular_inverse.hpp"

namespace servowalk::qp {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Rounds of changes tried on a warm start before G&I take over.
constexpr int kMaxGuessRounds = 8;
// Multiply-adds of a warm start's range-space factors with the bounds eliminated (Cholesky of
// H_FF, L⁻¹N_F, its QR) against with the bounds as normals (H's Cholesky at hand).
bool isEliminationCheaper(double n, double bounds, double rows) {
  const double free = n - bounds;
  const double q = rows + bounds;
  return free * free * free / 6.0 + free * free * rows / 2.0 + free * rows * rows <
         n * n * q / 2.0 + n * q * q;
}
// Whether the lower triangle of H is bitwise that of the H whose factor is kept, of leading
// dense size `dense` (cholesky.hpp): its dense block's lower triangle and the diagonal after
// it as H_factored holds them, and no entry left of the diagonal past the
// block. One memcmp per column (Eigen's == would compare entry by entry and take −0 for +0);
// a column's first difference ends the comparison.
bool isFactoredHessian(const Eigen::MatrixXd& H, const Eigen::MatrixXd& H_factored,
                       Eigen::Index dense) {
  const Eigen::Index n = H.rows();
  const auto equal = [&](Eigen::Index i, Eigen::Index j, Eigen::Index count) {
    return std::memcmp(&H(i, j), &H_factored(i, j),
                       static_cast<std::size_t>(count) * sizeof(double)) == 0;
  };
  for (Eigen::Index j = 0; j < dense; ++j) {
    if (!equal(j, j, dense - j)) {
      return false;
    }
  }
  for (Eigen::Index i = dense; i < n; ++i) {
    if (!equal(i, i, 1)) {
      return false;
    }
  }
  return denseLeadingSize(H) <= dense;
}
// Steps of iterative refinement allowed to bring a warm start's Nᵀx = b to the tolerance.
constexpr int kMaxRefinements = 3;

// A constraint in G&I's one-sided form nᵀx ≥ b is sign·(row of the block)·x ≥ sign·bound.
double sign(const ActiveConstraint& c) {
  return c.side == Side::kLower ? 1.0 : -1.0;
}

double boundOf(const Problem& p, const ActiveConstraint& c) {
  const bool lower = c.side == Side::kLower;
  switch (c.kind) {
    case ConstraintKind::kEquality:
      return p.b(c.index);
    case ConstraintKind::kInequality:
      return lower ? p.l(c.index) : p.u(c.index);
    case ConstraintKind::kBound:
      return lower ? p.x_lower(c.index) : p.x_upper(c.index);
  }
  return kInfinity;
}

double rowTimes(const Problem& p, const ActiveConstraint& c, const Eigen::VectorXd& x) {
  switch (c.kind) {
    case ConstraintKind::kEquality:
      return p.A.row(c.index).dot(x);
    case ConstraintKind::kInequality:
      return p.C.row(c.index).dot(x);
    case ConstraintKind::kBound:
      return x(c.index);
  }
  return 0.0;
}

// s = nᵀx − b, negative when the constraint is violated (G&I 1983, §4, step 1).
double residual(const Problem& p, const ActiveConstraint& c, const Eigen::VectorXd& x) {
  return sign(c) * (rowTimes(p, c, x) - boundOf(p, c));
}

// The first i with v(i) == value, for a value taken from v.
int firstIndexOf(const Eigen::VectorXd& v, double value) {
  int i = 0;
  while (i + 1 < v.size() && v(i) != value) {
    ++i;
  }
  return i;
}

int blockSize(const Dimensions& dimensions, ConstraintKind kind) {
  switch (kind) {
    case ConstraintKind::kEquality:
      return dimensions.equalities;
    case ConstraintKind::kInequality:
      return dimensions.inequalities;
    case ConstraintKind::kBound:
      return dimensions.variables;
  }
  return 0;
}

}  // namespace

DualActiveSetSolver::DualActiveSetSolver(const Dimensions& dimensions, const Options& options)
    : options_(options) {
  resize(dimensions);
}

void DualActiveSetSolver::resize(const Dimensions& dimensions) {
  dimensions_ = dimensions;
  const int n = dimensions.variables;
  const int m = dimensions.inequalities;
  result_.x.setZero(n);
  result_.y_equality.setZero(dimensions.equalities);
  result_.y_inequality.setZero(m);
  result_.y_bound.setZero(n);
  result_.active_set.clear();
  result_.active_set.reserve(n);
  range_.resize(n, n);  // at most n changes of a guess
  guess_.clear();
  guess_.reserve(n);
  H_factored_.setZero(n, n);
  L_.setZero(paddedSize(n), n);  // padded for choleskyInPlace
  L_inverse_transpose_.setZero(n, n);
  has_factor_ = false;
  factor_.resize(n);
  active_.clear();
  active_.reserve(n);
  u_.setZero(n);
  row_closed_.setZero(m);
  bound_closed_.setZero(n);
  bound_gap_.setZero(n);
  fixed_.assign(n, 0);
  row_norm_.setZero(m);
  row_inverse_norm_.setZero(m);
  equality_norm_.setZero(dimensions.equalities);
  row_gap_.setZero(m);
  Cx_.setZero(m);
  C_padded_.setZero(m, paddedSize(n));
  x_padded_.setZero(paddedSize(n));
  has_padded_C_ = paddedSize(n) != n;
  C_single_.setZero(m, paddedSize(n));
  x_single_.setZero(paddedSize(n));
  Cx_single_.setZero(m);
  z_.setZero(n);
  x_fixed_.setZero(n);
  r_.setZero(n);
  b_active_.setZero(n);
}

const Result& DualActiveSetSolver::solve(const Problem& problem,
                                         std::span<const ActiveConstraint> warm_start) {
  result_.iterations = 0;
  result_.reused_factorization = false;
  result_.warm_start_verified = false;
  solved_on_active_set_at_ = -1;
  if (dimensions_.variables == 0 || problem.dimensions() != dimensions_ || !problem.isValid() ||
      !std::isfinite(options_.regularisation)) {
    return finish(problem, Status::kInvalidInput);
  }
  if (has_padded_C_) {
    C_padded_.leftCols(dimensions_.variables) = problem.C;
  }
  has_single_C_ = false;
  if (!factorHessian(problem.H)) {
    return finish(problem, Status::kNotConvex);
  }
  constexpr double kTinyNorm = std::numeric_limits<double>::min();
  has_finite_bound_ =
      (problem.x_lower.array() > -kInfinity).any() || (problem.x_upper.array() < kInfinity).any();
  row_norm_ = problem.C.rowwise().norm();
  row_inverse_norm_ = row_norm_.cwiseMax(kTinyNorm).cwiseInverse();
  equality_norm_ = problem.A.rowwise().norm();
  std::span<const ActiveConstraint> guess = warm_start;
  if (!warm_start.empty() && isInRange(warm_start)) {
    if (solveOnGuess(problem, warm_start)) {
      result_.warm_start_verified = true;
      return finish(problem, Status::kOptimal);
    }
    guess = guess_;
  }
  startUnconstrained(problem);
  Status status = addEqualities(problem);
  if (status == Status::kOptimal && !guess.empty()) {
    status = warmStart(problem, guess);
  }
  if (status == Status::kOptimal) {
    status = iterate(problem);
  }
  if (status == Status::kOptimal) {
    status = refine(problem);
  }
  return finish(problem, status);
}

bool DualActiveSetSolver::factorHessian(const Eigen::MatrixXd& H) {
  if (has_factor_ && regularisation_factored_ == options_.regularisation &&
      isFactoredHessian(H, H_factored_, dense_size_)) {
    result_.reused_factorization = true;
    return true;
  }
  has_factor_ = false;
  has_inverse_ = false;
  regularisation_factored_ = options_.regularisation;
  // Only what the factor reads: the dense block's lower triangle and the diagonal after it.
  dense_size_ = denseLeadingSize(H);
  const Eigen::Index n = H.rows();
  const auto copyReadPart = [&](Eigen::MatrixXd& to) {
    for (Eigen::Index j = 0; j < dense_size_; ++j) {
      to.col(j).segment(j, dense_size_ - j) = H.col(j).segment(j, dense_size_ - j);
    }
    to.diagonal().tail(n - dense_size_) = H.diagonal().tail(n - dense_size_);
  };
  copyReadPart(L_);
  L_.diagonal().array() += options_.regularisation;
  const double max_diagonal = L_.diagonal().cwiseAbs().maxCoeff();
  if (!choleskyInPlace(L_, n, dense_size_) ||
      L_.diagonal().cwiseAbs2().minCoeff() <= options_.min_relative_pivot * max_diagonal) {
    return false;
  }
  copyReadPart(H_factored_);
  has_factor_ = true;
  return true;
}

void DualActiveSetSolver::invertFactor() {
  if (!has_inverse_) {
    // L = [A 0; 0 D], D diagonal: L⁻ᵀ = [A⁻ᵀ 0; 0 D⁻¹].
    const Eigen::Index k = dense_size_;
    L_inverse_transpose_.setZero();
    invertTransposedLower(L_.topLeftCorner(k, k), L_inverse_transpose_.topLeftCorner(k, k));
    const Eigen::Index t = L_.cols() - k;
    L_inverse_transpose_.diagonal().tail(t) = L_.diagonal().tail(t).cwiseInverse();
    has_inverse_ = true;
  }
}

void DualActiveSetSolver::clearActiveSet() {
  active_.clear();
  row_closed_.setZero();
  bound_closed_.setZero();
}

bool DualActiveSetSolver::isInRange(std::span<const ActiveConstraint> warm_start) const {
  return std::all_of(warm_start.begin(), warm_start.end(), [&](const ActiveConstraint& c) {
    return c.index >= 0 && c.index < blockSize(dimensions_, c.kind);
  });
}

bool DualActiveSetSolver::solveOnGuess(const Problem& problem,
                                       std::span<const ActiveConstraint> warm_start) {
  // The equalities and the guessed rows, then the guessed bounds: active_ holds the
  // range-space solver's normals first.
  clearActiveSet();
  const auto n = static_cast<std::size_t>(dimensions_.variables);
  const auto take = [&](const ActiveConstraint& c) {
    if (active_.size() == n) {
      return false;
    }
    active_.push_back(c);
    setActive(c, true);
    return true;
  };
  // G&I then start from the guess as it is (as far as it was taken).
  const auto fail = [&] {
    guess_.assign(active_.begin(), active_.end());
    return false;
  };
  for (int i = 0; i < dimensions_.equalities; ++i) {
    if (!take({ConstraintKind::kEquality, Side::kLower, i})) {
      return fail();
    }
  }
  for (const bool bounds : {false, true}) {
    for (const ActiveConstraint& c : warm_start) {
      if ((c.kind == ConstraintKind::kBound) == bounds && isUsable(problem, c) && !take(c)) {
        return fail();
      }
    }
  }
  bool factored = false;
  for (int round = 0;; ++round) {
    if (!factored && !factorGuess(problem)) {
      return fail();
    }
    factored = true;
    solveGuess(problem);
    GuessChange change = changeGuess(problem, round);
    if (change == GuessChange::kNone) {
      break;
    }
    // Constraints that entered with the factors kept (the round found violated ones) may take
    // over from some in the guess, whose multipliers turn negative: those leave on the
    // multipliers alone, from R (no x, no scan of C), before the next round solves and scans
    // in full.
    if (change == GuessChange::kFactorKept && guess_violated_ && round + 1 < kMaxGuessRounds) {
      const GuessChange dropped = dropOnMultipliers(problem);
      if (dropped != GuessChange::kNone) {
        change = dropped;
        ++round;
      }
    }
    factored = change == GuessChange::kFactorKept;
  }
  guess_.assign(active_.begin(), active_.end());
  return isVerifiedOptimal(problem);
}

bool DualActiveSetSolver::factorGuess(const Problem& problem) {
  const auto bounds = std::count_if(active_.begin(), active_.end(), [](const ActiveConstraint& c) {
    return c.kind == ConstraintKind::kBound;
  });
  const auto q = static_cast<std::ptrdiff_t>(active_.size());
  eliminating_bounds_ = isEliminationCheaper(dimensions_.variables, static_cast<double>(bounds),
                                             static_cast<double>(q - bounds));
  std::fill(fixed_.begin(), fixed_.end(), 0);
  if (eliminating_bounds_) {
    // The normals first, then the fixed bounds (guess_ is free scratch here).
    guess_.clear();
    for (const bool bound : {false, true}) {
      std::copy_if(
          active_.begin(), active_.end(), std::back_inserter(guess_),
          [&](const ActiveConstraint& c) { return (c.kind == ConstraintKind::kBound) == bound; });
    }
    active_.assign(guess_.begin(), guess_.end());
    for (const ActiveConstraint& c : active_) {
      if (c.kind == ConstraintKind::kBound) {
        fixed_[c.index] = 1;
      }
    }
  }
  if (!range_.factorHessian(problem.H, options_.regularisation, fixed_, L_, dense_size_)) {
    return false;
  }
  x_fixed_.setZero();
  int columns = 0;
  for (const ActiveConstraint& c : active_) {
    if (eliminating_bounds_ && c.kind == ConstraintKind::kBound) {
      x_fixed_(c.index) = boundOf(problem, c);
    } else {
      setGuessNormal(problem, c, columns++);
    }
  }
  range_.setCost(problem.H, dense_size_, problem.g, x_fixed_);
  return range_.factor(columns, options_.dependency_tolerance);
}

void DualActiveSetSolver::setGuessRightHandSides(const Problem& problem) {
  // b̂ = b − N_Bᵀ x̄_B is the residual's opposite at x = x̄_B on B and 0 on F: b itself (the
  // same number) when no bound is fixed.
  for (int j = 0; j < range_.activeCount(); ++j) {
    const ActiveConstraint& c = active_[j];
    b_active_(j) =
        eliminating_bounds_ ? -residual(problem, c, x_fixed_) : sign(c) * boundOf(problem, c);
  }
}

void DualActiveSetSolver::solveGuess(const Problem& problem) {
  setGuessRightHandSides(problem);
  const int rows = range_.activeCount();
  result_.x = x_fixed_;
  range_.solve(b_active_.head(rows), result_.x, u_.head(rows));
  solveBoundMultipliers(problem);
}

DualActiveSetSolver::GuessChange DualActiveSetSolver::dropOnMultipliers(const Problem& problem) {
  // The normals' multipliers of the changed guess from R alone (the bounds held fixed keep
  // theirs from the last solve, which needs x): the negative ones leave as in changeGuess.
  setGuessRightHandSides(problem);
  const int rows = range_.activeCount();
  range_.solveMultipliers(b_active_.head(rows), u_.head(rows));
  const int negative = negativeMultiplierCount(problem, rows);
  if (negative == 0 || result_.iterations + negative > guessIterationLimit()) {
    return GuessChange::kNone;
  }
  return dropNegativeMultipliers(problem, rows, GuessChange::kNone);
}

DualActiveSetSolver::GuessChange DualActiveSetSolver::dropNegativeMultipliers(
    const Problem& problem, int count, GuessChange change) {
  // From the last, so that the positions (and u_) of those still to be looked at stay.
  for (int j = count - 1; j >= 0; --j) {
    if (hasNegativeMultiplier(problem, j)) {
      ++result_.iterations;
      const GuessChange made = dropFromGuess(j, change != GuessChange::kRefactor);
      change = change == GuessChange::kRefactor ? change : made;
    }
  }
  return change;
}

int DualActiveSetSolver::guessIterationLimit() const {
  return std::min(dimensions_.variables, options_.max_iterations);
}

void DualActiveSetSolver::solveBoundMultipliers(const Problem& problem) {
  // Row i of H x + g = N u for each variable held at a bound: sign·u_i = (Hx + g − N_rows u)_i.
  const int rows = range_.activeCount();
  if (static_cast<std::size_t>(rows) == active_.size()) {
    return;
  }
  multiplyHessian(problem.H, dense_size_, result_.x, r_);
  r_ += problem.g + options_.regularisation * result_.x;
  for (int j = 0; j < rows; ++j) {
    const ActiveConstraint& c = active_[j];
    if (c.kind == ConstraintKind::kEquality) {
      r_ -= u_(j) * problem.A.row(c.index).transpose();
    } else {
      r_ -= (sign(c) * u_(j)) * problem.C.row(c.index).transpose();
    }
  }
  for (std::size_t j = rows; j < active_.size(); ++j) {
    const ActiveConstraint& c = active_[j];
    u_(static_cast<Eigen::Index>(j)) = sign(c) * r_(c.index);
  }
}

DualActiveSetSolver::GuessChange DualActiveSetSolver::changeGuess(const Problem& problem,
                                                                  int round) {
  // The next active set of a primal-dual active-set method (Hintermüller, Ito & Kunisch 2002,
  // §2): every constraint whose multiplier is negative leaves and every violated one enters
  // (the most violated first), so that one solve follows all of them.
  // A round that would take the changes past n (the size of a whole new guess) is not made:
  // a guess that far from the optimum goes to G&I as it is.
  ActiveConstraint violated;
  const bool has_violated = findMostViolated(problem, violated);
  guess_violated_ = has_violated;
  const auto active = static_cast<int>(active_.size());
  const int changes =
      negativeMultiplierCount(problem, active) + (has_violated ? violatedCount() : 0);
  if (changes == 0 || round == kMaxGuessRounds ||
      result_.iterations + changes > guessIterationLimit()) {
    return GuessChange::kNone;
  }
  GuessChange change = dropNegativeMultipliers(problem, active, GuessChange::kNone);
  const auto count = [&](GuessChange made) {
    result_.iterations += made == GuessChange::kNone ? 0 : 1;
    if (change != GuessChange::kRefactor && made != GuessChange::kNone) {
      change = made;
    }
  };
  if (!has_violated) {
    return change;
  }
  // findMostViolated left every constraint's violation in row_gap_ and bound_gap_.
  const auto add = [&](const ActiveConstraint& c) {
    if (!isActive(c)) {
      count(addToGuess(problem, c, change != GuessChange::kRefactor));
    }
  };
  add(violated);
  const double tolerance = options_.primal_tolerance;
  for (int i = 0; i < dimensions_.inequalities; ++i) {
    if (row_gap_(i) > tolerance) {
      add(violatedRow(problem, i));
    }
  }
  for (int i = 0; has_finite_bound_ && i < dimensions_.variables; ++i) {
    if (bound_gap_(i) > tolerance) {
      add(violatedBound(problem, i));
    }
  }
  return change;
}

bool DualActiveSetSolver::hasNegativeMultiplier(const Problem& problem, int j) const {
  return u_(j) < 0.0 && isDroppable(problem, active_[j]);
}

int DualActiveSetSolver::negativeMultiplierCount(const Problem& problem, int count) const {
  int negative = 0;
  for (int j = 0; j < count; ++j) {
    negative += hasNegativeMultiplier(problem, j) ? 1 : 0;
  }
  return negative;
}

int DualActiveSetSolver::violatedCount() const {
  const double tolerance = options_.primal_tolerance;
  const auto rows = (row_gap_.array() > tolerance).count();
  const auto bounds = has_finite_bound_ ? (bound_gap_.array() > tolerance).count() : 0;
  return static_cast<int>(rows + bounds);
}

DualActiveSetSolver::GuessChange DualActiveSetSolver::dropFromGuess(int j, bool factored) {
  const ActiveConstraint dropped = active_[j];
  setActive(dropped, false);
  active_.erase(active_.begin() + j);
  const bool fixed = eliminating_bounds_ && dropped.kind == ConstraintKind::kBound;
  const bool kept = factored && !fixed && range_.remove(j);
  return kept ? GuessChange::kFactorKept : GuessChange::kRefactor;
}

DualActiveSetSolver::GuessChange DualActiveSetSolver::addToGuess(const Problem& problem,
                                                                 const ActiveConstraint& c,
                                                                 bool factored) {
  if (active_.size() == static_cast<std::size_t>(dimensions_.variables)) {
    return GuessChange::kNone;
  }
  if (!factored || (eliminating_bounds_ && c.kind == ConstraintKind::kBound)) {
    // The factors are made again from active_, rows before bounds as solveOnGuess takes them.
    const auto first_bound =
        std::find_if(active_.begin(), active_.end(),
                     [](const ActiveConstraint& a) { return a.kind == ConstraintKind::kBound; });
    active_.insert(c.kind == ConstraintKind::kBound ? active_.end() : first_bound, c);
    setActive(c, true);
    return GuessChange::kRefactor;
  }
  const int rows = range_.activeCount();
  if (rows == range_.freeCount()) {
    return GuessChange::kNone;
  }
  setGuessNormal(problem, c, rows);
  if (!range_.append(options_.dependency_tolerance)) {
    return GuessChange::kNone;
  }
  active_.insert(active_.begin() + rows, c);
  setActive(c, true);
  return GuessChange::kFactorKept;
}

bool DualActiveSetSolver::isVerifiedOptimal(const Problem& problem) {
  // KKT at the guess: H x + g = N u holds by construction; after iterative refinement every
  // active constraint must hold to the primal tolerance, no other be violated, and no
  // droppable multiplier be negative: the checks G&I end on.
  const auto q = static_cast<Eigen::Index>(active_.size());
  int steps = 0;
  if (!refineOnGuess(problem, steps) || !u_.head(q).allFinite() ||
      mostNegativeMultiplier(problem) >= 0) {
    return false;
  }
  if (steps == 0) {
    return !guess_violated_;  // the x and set that changeGuess last scanned
  }
  ActiveConstraint violated;
  return !findMostViolated(problem, violated);
}

bool DualActiveSetSolver::refineOnGuess(const Problem& problem, int& steps) {
  // Iterative refinement of Nᵀx = b while some active constraint misses the tolerance: each
  // step adds the solution for the residual's opposite with no cost, whose error is relative
  // to that correction's size (Higham 2002, §12.1). Solving again for b̂ − (Nᵀx − b) would
  // repeat the whole solve's error each time (with cond(H) = 1e8 it could cycle above the
  // tolerance). Unlike G&I's iterates, x here comes from the factors in one solve, with no
  // drift of accumulated steps to remove. The bounds in the set hold exactly.
  const int rows = range_.activeCount();
  for (steps = 0;; ++steps) {
    bool holds = result_.x.allFinite();
    for (int j = 0; j < rows; ++j) {
      const double s = residual(problem, active_[j], result_.x);
      b_active_(j) = -s;
      holds = holds && std::abs(s) <= options_.primal_tolerance * rowNorm(active_[j]);
    }
    if (holds || steps == kMaxRefinements) {
      return holds;
    }
    range_.correct(b_active_.head(rows), result_.x, u_.head(rows));
    solveBoundMultipliers(problem);
  }
}

void DualActiveSetSolver::setGuessNormal(const Problem& problem, const ActiveConstraint& c, int j) {
  switch (c.kind) {
    case ConstraintKind::kEquality:
      range_.setNormal(j, problem.A.row(c.index).transpose(), 1.0);
      return;
    case ConstraintKind::kInequality:
      range_.setNormal(j, problem.C.row(c.index).transpose(), sign(c));
      return;
    case ConstraintKind::kBound:
      range_.setUnitNormal(j, c.index, sign(c));
      return;
  }
}

void DualActiveSetSolver::startUnconstrained(const Problem& problem) {
  // x = −H⁻¹ g = −L⁻ᵀ L⁻¹ g, the minimiser with no constraint (G&I 1983, §4, step 0).
  invertFactor();
  z_.noalias() = L_inverse_transpose_.transpose().triangularView<Eigen::Lower>() * problem.g;
  result_.x.noalias() = L_inverse_transpose_.triangularView<Eigen::Upper>() * z_;
  result_.x = -result_.x;
  factor_.reset(L_inverse_transpose_);
  clearActiveSet();
}

Status DualActiveSetSolver::addEqualities(const Problem& problem) {
  // Equalities enter first with full steps of either sign and never leave; one dependent on
  // those before it is redundant if it holds already and makes the problem infeasible if not.
  Eigen::VectorXd& x = result_.x;
  for (int i = 0; i < dimensions_.equalities; ++i) {
    const ActiveConstraint c{ConstraintKind::kEquality, Side::kLower, i};
    setCandidate(problem, c);
    const double s = residual(problem, c, x);
    if (isDependent()) {
      if (std::abs(s) > options_.primal_tolerance * problem.A.row(i).norm()) {
        return Status::kInfeasible;
      }
      continue;
    }
    if (result_.iterations >= options_.max_iterations) {
      return Status::kIterationLimit;
    }
    const int q = factor_.activeCount();
    const double t = -s / factor_.nullSpaceSquaredNorm();
    factor_.dualDirection(r_.head(q));
    x += t * factor_.primalDirection();
    u_.head(q) -= t * r_.head(q);
    activate(c, t);
    ++result_.iterations;
  }
  return Status::kOptimal;
}

Status DualActiveSetSolver::warmStart(const Problem& problem,
                                      std::span<const ActiveConstraint> warm_start) {
  for (const ActiveConstraint& c : warm_start) {
    if (c.index < 0 || c.index >= blockSize(dimensions_, c.kind)) {
      return Status::kInvalidInput;
    }
    if (!isUsable(problem, c)) {
      continue;
    }
    setCandidate(problem, c);
    if (!isDependent()) {
      activate(c, 0.0);
    }
  }
  solveOnActiveSet(problem);
  dropNegativeMultipliers(problem);
  return Status::kOptimal;
}

void DualActiveSetSolver::solveOnActiveSet(const Problem& problem) {
  // One step of iterative refinement: solving again for b + (b − Nᵀx) removes most of the
  // error that J's conditioning (cond(H)^½) puts into Nᵀx = b.
  const int q = factor_.activeCount();
  fillActiveRightHandSide(problem);
  factor_.solveOnActiveSet(problem.g, b_active_.head(q), result_.x, u_.head(q));
  for (int j = 0; j < q; ++j) {
    b_active_(j) -= residual(problem, active_[j], result_.x);
  }
  factor_.solveOnActiveSet(problem.g, b_active_.head(q), result_.x, u_.head(q));
  solved_on_active_set_at_ = result_.iterations;
}

void DualActiveSetSolver::fillActiveRightHandSide(const Problem& problem) {
  for (std::size_t j = 0; j < active_.size(); ++j) {
    b_active_(static_cast<Eigen::Index>(j)) = sign(active_[j]) * boundOf(problem, active_[j]);
  }
}

int DualActiveSetSolver::mostNegativeMultiplier(const Problem& problem) const {
  int worst = -1;
  double most_negative = 0.0;
  for (std::size_t j = 0; j < active_.size(); ++j) {
    const double u = u_(static_cast<Eigen::Index>(j));
    if (u < most_negative && isDroppable(problem, active_[j])) {
      most_negative = u;
      worst = static_cast<int>(j);
    }
  }
  return worst;
}

void DualActiveSetSolver::dropNegativeMultipliers(const Problem& problem) {
  // A warm active set may hold constraints whose multiplier is negative on the new data;
  // dropping the most negative until none is left restores G&I's dual feasibility.
  for (;;) {
    const int worst = mostNegativeMultiplier(problem);
    if (worst < 0) {
      return;
    }
    deactivate(worst);
    solveOnActiveSet(problem);
  }
}

Status DualActiveSetSolver::iterate(const Problem& problem) {
  ActiveConstraint violated;
  Status status = Status::kOptimal;
  for (Step step = setNextCandidate(problem, violated); step == Step::kNext;) {
    step = addConstraint(problem, violated, status);
  }
  return status;
}

DualActiveSetSolver::Step DualActiveSetSolver::setNextCandidate(const Problem& problem,
                                                                ActiveConstraint& constraint) {
  if (!findViolated(problem, constraint)) {
    return Step::kNoneLeft;
  }
  setCandidate(problem, constraint);
  return Step::kNext;
}

Status DualActiveSetSolver::refine(const Problem& problem) {
  // The iterates accumulate steps x += t z; recomputing x and u on the final active set
  // removes that drift (1e-8 with cond(H) = 1e8). Should this reveal a violated constraint or
  // a negative multiplier, the iterations resume from there.
  constexpr int kMaxRounds = 3;
  Status status = Status::kOptimal;
  for (int round = 0; round < kMaxRounds && status == Status::kOptimal; ++round) {
    const int iterations = result_.iterations;
    if (solved_on_active_set_at_ != iterations) {
      solveOnActiveSet(problem);
      dropNegativeMultipliers(problem);
    }
    status = iterate(problem);
    if (result_.iterations == iterations) {
      break;
    }
  }
  return status;
}

bool DualActiveSetSolver::findMostViolated(const Problem& problem, ActiveConstraint& violated) {
  // Violations are measured as distances to the constraint's hyperplane, so that the
  // choice and the tolerance do not depend on how a row is scaled.
  const RowMajorMatrix& C = has_padded_C_ ? C_padded_ : problem.C;
  x_padded_.head(dimensions_.variables) = result_.x;
  multiplyAlignedRows(C, 0, 0, C.cols(), x_padded_.data(), Cx_);
  return selectMostViolated(problem, violated);
}

bool DualActiveSetSolver::findViolated(const Problem& problem, ActiveConstraint& violated) {
  // G&I may add any violated constraint (1983, §4, step 1). Pricing in single precision reads
  // half of C's bytes; its pick enters only if violated in double, and only a pass in double
  // finds that none is, so that no constraint is taken to hold on single precision's word.
  if (dimensions_.inequalities > 0) {
    multiplyInSingle(problem);
    if (selectMostViolated(problem, violated) &&
        violation(problem, violated) > options_.primal_tolerance) {
      return true;
    }
  }
  return findMostViolated(problem, violated);
}

void DualActiveSetSolver::multiplyInSingle(const Problem& problem) {
  if (!has_single_C_) {
    C_single_.leftCols(dimensions_.variables) = problem.C.cast<float>();
    has_single_C_ = true;
  }
  x_single_.head(dimensions_.variables) = result_.x.cast<float>();
  multiplyAlignedRows(C_single_, 0, 0, C_single_.cols(), x_single_.data(), Cx_single_);
  Cx_ = Cx_single_.cast<double>();
}

bool DualActiveSetSolver::selectMostViolated(const Problem& problem, ActiveConstraint& violated) {
  // The active constraints' gaps are −∞ (row_closed_, bound_closed_), so that both searches
  // are one vectorised maximum; the first constraint to reach it is taken, rows before bounds.
  row_gap_ =
      (problem.l - Cx_).cwiseMax(Cx_ - problem.u).cwiseProduct(row_inverse_norm_) + row_closed_;
  const Eigen::VectorXd& x = result_.x;
  double bound_worst = -kInfinity;
  if (has_finite_bound_) {
    bound_gap_ = (problem.x_lower - x).cwiseMax(x - problem.x_upper) + bound_closed_;
    bound_worst = bound_gap_.maxCoeff();
  }
  const double row_worst = dimensions_.inequalities > 0 ? row_gap_.maxCoeff() : -kInfinity;
  if (!(std::max(row_worst, bound_worst) > options_.primal_tolerance)) {
    return false;
  }
  violated = bound_worst > row_worst ? violatedBound(problem, firstIndexOf(bound_gap_, bound_worst))
                                     : violatedRow(problem, firstIndexOf(row_gap_, row_worst));
  return true;
}

ActiveConstraint DualActiveSetSolver::violatedRow(const Problem& problem, int i) const {
  const bool below = problem.l(i) - Cx_(i) > Cx_(i) - problem.u(i);
  return {ConstraintKind::kInequality, below ? Side::kLower : Side::kUpper, i};
}

ActiveConstraint DualActiveSetSolver::violatedBound(const Problem& problem, int i) const {
  const Eigen::VectorXd& x = result_.x;
  const bool below = problem.x_lower(i) - x(i) > x(i) - problem.x_upper(i);
  return {ConstraintKind::kBound, below ? Side::kLower : Side::kUpper, i};
}

DualActiveSetSolver::Step DualActiveSetSolver::addConstraint(const Problem& problem,
                                                             ActiveConstraint& constraint,
                                                             Status& status) {
  // G&I 1983, §4, step 2: move along (z, −r) until the constraint holds (full step t₂) or an
  // active multiplier reaches zero (partial step t₁, that constraint leaves), then repeat.
  double multiplier = 0.0;
  bool polished = false;
  // A drop rotates J, and d = Jᵀn with it (active_set_factor.hpp): n is multiplied once.
  for (;;) {
    if (result_.iterations >= options_.max_iterations) {
      status = Status::kIterationLimit;
      return Step::kStopped;
    }
    const int q = factor_.activeCount();
    factor_.dualDirection(r_.head(q));
    int blocking = -1;
    double t1 = kInfinity;
    for (int j = 0; j < q; ++j) {
      if (r_(j) > 0.0 && u_(j) < t1 * r_(j) && isDroppable(problem, active_[j])) {
        t1 = u_(j) / r_(j);
        blocking = j;
      }
    }
    const bool dependent = isDependent();
    if (dependent && blocking < 0) {
      // At a degenerate vertex of an ill-conditioned problem a violation can be round-off
      // only: infeasibility is declared if it survives recomputing x on the active set.
      if (polished) {
        status = Status::kInfeasible;
        return Step::kStopped;
      }
      polished = true;
      ++result_.iterations;
      solveOnActiveSet(problem);
      dropNegativeMultipliers(problem);
      if (violation(problem, constraint) <= options_.primal_tolerance) {
        return setNextCandidate(problem, constraint);
      }
      continue;
    }
    const double t2 = dependent ? kInfinity
                                : std::max(0.0, -residual(problem, constraint, result_.x) /
                                                    factor_.nullSpaceSquaredNorm());
    const double t = std::min(t1, t2);
    if (!dependent) {
      result_.x += t * factor_.primalDirection();
    }
    u_.head(q) -= t * r_.head(q);
    multiplier += t;
    ++result_.iterations;
    if (t2 <= t1) {
      activate(constraint, multiplier);
      return setNextCandidate(problem, constraint);
    }
    deactivate(blocking);
  }
}

void DualActiveSetSolver::setCandidate(const Problem& problem, const ActiveConstraint& c) {
  switch (c.kind) {
    case ConstraintKind::kEquality:
      factor_.setNormal(problem.A.row(c.index).transpose(), 1.0);
      return;
    case ConstraintKind::kInequality:
      factor_.setNormal(problem.C.row(c.index).transpose(), sign(c));
      return;
    case ConstraintKind::kBound:
      factor_.setUnitNormal(c.index, sign(c));
      return;
  }
}

void DualActiveSetSolver::activate(const ActiveConstraint& constraint, double multiplier) {
  u_(factor_.activeCount()) = multiplier;
  active_.push_back(constraint);
  setActive(constraint, true);
  factor_.append();
}

void DualActiveSetSolver::deactivate(int k) {
  const int q = factor_.activeCount();
  setActive(active_[k], false);
  factor_.remove(k);
  active_.erase(active_.begin() + k);
  for (int j = k; j < q - 1; ++j) {
    u_(j) = u_(j + 1);
  }
}

bool DualActiveSetSolver::isUsable(const Problem& problem, const ActiveConstraint& c) const {
  return !isActive(c) && std::isfinite(boundOf(problem, c));
}

double DualActiveSetSolver::violation(const Problem& problem, const ActiveConstraint& c) const {
  const double inverse_norm =
      c.kind == ConstraintKind::kInequality ? row_inverse_norm_(c.index) : 1.0;
  return -residual(problem, c, result_.x) * inverse_norm;
}

double DualActiveSetSolver::rowNorm(const ActiveConstraint& c) const {
  switch (c.kind) {
    case ConstraintKind::kEquality:
      return equality_norm_(c.index);
    case ConstraintKind::kInequality:
      return row_norm_(c.index);
    case ConstraintKind::kBound:
      return 1.0;
  }
  return 1.0;
}

bool DualActiveSetSolver::isDependent() const {
  const double tolerance = options_.dependency_tolerance;
  return factor_.nullSpaceSquaredNorm() <= tolerance * tolerance * factor_.squaredNorm();
}

bool DualActiveSetSolver::isDroppable(const Problem& problem, const ActiveConstraint& c) const {
  switch (c.kind) {
    case ConstraintKind::kEquality:
      return false;
    case ConstraintKind::kInequality:
      return problem.l(c.index) != problem.u(c.index);
    case ConstraintKind::kBound:
      return problem.x_lower(c.index) != problem.x_upper(c.index);
  }
  return false;
}

bool DualActiveSetSolver::isActive(const ActiveConstraint& c) const {
  switch (c.kind) {
    case ConstraintKind::kEquality:
      return true;  // every equality is active once G&I start, and never offered again
    case ConstraintKind::kInequality:
      return row_closed_(c.index) != 0.0;
    case ConstraintKind::kBound:
      return bound_closed_(c.index) != 0.0;
  }
  return true;
}

void DualActiveSetSolver::setActive(const ActiveConstraint& c, bool active) {
  const double closed = active ? -kInfinity : 0.0;
  switch (c.kind) {
    case ConstraintKind::kEquality:
      return;  // equalities never leave, and are never searched for
    case ConstraintKind::kInequality:
      row_closed_(c.index) = closed;
      return;
    case ConstraintKind::kBound:
      bound_closed_(c.index) = closed;
      return;
  }
}

const Result& DualActiveSetSolver::finish(const Problem& problem, Status status) {
  Result& result = result_;
  result.y_equality.setZero();
  result.y_inequality.setZero();
  result.y_bound.setZero();
  result.active_set.clear();
  result.objective = kInfinity;
  if (status != Status::kInvalidInput && status != Status::kNotConvex) {
    for (std::size_t j = 0; j < active_.size(); ++j) {
      const ActiveConstraint& c = active_[j];
      const double y = sign(c) * u_(static_cast<Eigen::Index>(j));
      switch (c.kind) {
        case ConstraintKind::kEquality:
          result.y_equality(c.index) = y;
          break;
        case ConstraintKind::kInequality:
          result.y_inequality(c.index) = y;
          break;
        case ConstraintKind::kBound:
          result.y_bound(c.index) = y;
          break;
      }
      result.active_set.push_back(c);
    }
    const Eigen::VectorXd& x = result.x;
    multiplyHessian(problem.H, dense_size_, x, z_);
    result.objective = 0.5 * x.dot(z_) + problem.g.dot(x);
  } else {
    result.x.setZero();
  }
  const auto q = static_cast<Eigen::Index>(active_.size());
  const bool finite =
      result.x.allFinite() && u_.head(q).allFinite() && std::isfinite(result.objective);
  result.status = (status == Status::kOptimal && !finite) ? Status::kNumericalFailure : status;
  return result;
}

}  // namespace servowalk::qp
