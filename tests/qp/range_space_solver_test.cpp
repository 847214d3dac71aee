// The warm start's range-space solver against the KKT system of the same equality-constrained
// QP solved densely by Eigen's LU, after a factor, after appends and removals, and for the
// refinement's correction.
#include "servowalk/qp/range_space_solver.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <random>
#include <vector>

#include "random_problems.hpp"
#include "servowalk/qp/cholesky.hpp"
#include "servowalk/qp/hessian_product.hpp"

namespace servowalk::qp {
namespace {

constexpr double kTolerance = 1e-10;

// min ½ xᵀHx + gᵀx subject to x_B = x̄_B and n_jᵀx = b_j for the columns n_j of N.
struct EqualityQp {
  Eigen::MatrixXd H;
  Eigen::VectorXd g;
  Eigen::MatrixXd N;  // n × q
  Eigen::VectorXd b;
  std::vector<int> fixed;   // 1 on B
  Eigen::VectorXd x_fixed;  // x̄_B on B, 0 on F
};

// A random such QP whose H is dense on its first `dense` rows and diagonal after them.
EqualityQp randomQp(std::mt19937& rng, int n, int dense, int q, int fixed_count) {
  std::normal_distribution<double> normal;
  const auto random = [&](Eigen::Index rows, Eigen::Index cols) {
    return Eigen::MatrixXd::NullaryExpr(rows, cols, [&] { return normal(rng); });
  };
  EqualityQp qp;
  const Eigen::MatrixXd B = random(dense, dense);
  qp.H = Eigen::MatrixXd::Zero(n, n);
  qp.H.topLeftCorner(dense, dense) = B * B.transpose();
  qp.H.diagonal().array() += 0.5;
  qp.g = random(n, 1);
  qp.N = random(n, q);
  qp.b = random(q, 1);
  qp.fixed.assign(n, 0);
  qp.x_fixed = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < fixed_count; ++k) {
    const int i = (k * 7 + 3) % n;  // distinct for the shapes below
    qp.fixed[i] = 1;
    qp.x_fixed(i) = normal(rng);
  }
  return qp;
}

std::vector<int> freeVariables(const EqualityQp& qp) {
  std::vector<int> free;
  for (int i = 0; i < static_cast<int>(qp.fixed.size()); ++i) {
    if (qp.fixed[i] == 0) {
      free.push_back(i);
    }
  }
  return free;
}

// x_F and u of the QP over the free variables, from its KKT system
// [H_FF −N_F; N_Fᵀ 0] [x_F; u] = [−(g_F + H_FB x̄_B); b − N_Bᵀ x̄_B].
void solveKkt(const EqualityQp& qp, const Eigen::VectorXd& b_hat, Eigen::VectorXd& x,
              Eigen::VectorXd& u) {
  const std::vector<int> free = freeVariables(qp);
  const auto nf = static_cast<Eigen::Index>(free.size());
  const Eigen::Index q = qp.N.cols();
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(nf + q, nf + q);
  Eigen::VectorXd rhs(nf + q);
  const Eigen::VectorXd Hx_fixed = qp.H * qp.x_fixed;
  for (Eigen::Index r = 0; r < nf; ++r) {
    for (Eigen::Index c = 0; c < nf; ++c) {
      K(r, c) = qp.H(free[r], free[c]);
    }
    K.row(r).tail(q) = -qp.N.row(free[r]);
    K.col(r).tail(q) = qp.N.row(free[r]).transpose();
    rhs(r) = -(qp.g(free[r]) + Hx_fixed(free[r]));
  }
  rhs.tail(q) = b_hat;
  const Eigen::VectorXd solution = K.fullPivLu().solve(rhs);
  x = qp.x_fixed;
  for (Eigen::Index r = 0; r < nf; ++r) {
    x(free[r]) = solution(r);
  }
  u = solution.tail(q);
}

// b − N_Bᵀ x̄_B, the right-hand sides the solver takes.
Eigen::VectorXd reducedRightHandSide(const EqualityQp& qp) {
  return qp.b - qp.N.transpose() * qp.x_fixed;
}

// A solver factored on qp: H's own factor when no variable is fixed.
class Factored {
 public:
  explicit Factored(const EqualityQp& qp) : L_H_(testing::paddedCopy(qp.H)) {
    const auto n = static_cast<int>(qp.H.rows());
    dense_ = choleskyInPlace(L_H_, n);
    solver_.resize(n, n);
    EXPECT_TRUE(solver_.factorHessian(qp.H, 0.0, qp.fixed, L_H_, dense_));
    for (Eigen::Index j = 0; j < qp.N.cols(); ++j) {
      setNormal(qp, static_cast<int>(j));
    }
    solver_.setCost(qp.H, dense_, qp.g, qp.x_fixed);
    EXPECT_TRUE(solver_.factor(static_cast<int>(qp.N.cols()), kTolerance));
  }

  void setNormal(const EqualityQp& qp, int j) { solver_.setNormal(j, qp.N.col(j), 1.0); }

  RangeSpaceSolver& solver() { return solver_; }

 private:
  Eigen::MatrixXd L_H_;
  Eigen::Index dense_ = 0;
  RangeSpaceSolver solver_;
};

void expectNear(const Eigen::VectorXd& actual, const Eigen::VectorXd& expected,
                const std::string& what) {
  EXPECT_LE((actual - expected).norm(), kTolerance * (1.0 + expected.norm())) << what;
}

// Expects x and u to solve qp's KKT system with right-hand sides b_hat.
void expectKktSolution(const EqualityQp& qp, const Eigen::VectorXd& b_hat, const Eigen::VectorXd& x,
                       const Eigen::VectorXd& u) {
  Eigen::VectorXd x_kkt;
  Eigen::VectorXd u_kkt;
  solveKkt(qp, b_hat, x_kkt, u_kkt);
  const std::string what = "n " + std::to_string(qp.H.rows()) + " q " + std::to_string(qp.N.cols());
  expectNear(x, x_kkt, "x, " + what);
  expectNear(u, u_kkt, "u, " + what);
}

struct Shape {
  int n;
  int dense;
  int q;
  int fixed;
};

const std::vector<Shape> kShapes = {{1, 1, 1, 0},    {5, 5, 2, 0},    {9, 4, 3, 2},
                                    {16, 16, 8, 0},  {38, 20, 17, 0}, {70, 38, 44, 0},
                                    {70, 38, 30, 9}, {72, 72, 40, 5}};

TEST(RangeSpaceSolver, SolvesTheKktSystemOnEveryShape) {
  std::mt19937 rng(41);
  for (const Shape& s : kShapes) {
    const EqualityQp qp = randomQp(rng, s.n, s.dense, s.q, s.fixed);
    Factored factored(qp);
    Eigen::VectorXd x = qp.x_fixed;
    Eigen::VectorXd u(s.q);
    const Eigen::VectorXd b_hat = reducedRightHandSide(qp);
    factored.solver().solve(b_hat, x, u);
    expectKktSolution(qp, b_hat, x, u);
  }
}

// And the multipliers alone, taken first (so that Qᵀc has the new reflection and the rotations
// still to meet), are the full solve's bit for bit: both take the same steps on them.
TEST(RangeSpaceSolver, SolvesTheKktSystemAfterAppendsAndRemovals) {
  std::mt19937 rng(42);
  for (const Shape& s : kShapes) {
    if (s.q < 2) {
      continue;
    }
    EqualityQp qp = randomQp(rng, s.n, s.dense, s.q, s.fixed);
    // Factored on all but the last normal, which is then appended; normal 1 then leaves.
    EqualityQp first = qp;
    first.N = qp.N.leftCols(s.q - 1);
    first.b = qp.b.head(s.q - 1);
    Factored factored(first);
    factored.setNormal(qp, s.q - 1);
    ASSERT_TRUE(factored.solver().append(kTolerance));
    ASSERT_TRUE(factored.solver().remove(1));
    EqualityQp changed = qp;
    changed.N.resize(s.n, s.q - 1);
    changed.N << qp.N.col(0), qp.N.rightCols(s.q - 2);
    changed.b.resize(s.q - 1);
    changed.b << qp.b(0), qp.b.tail(s.q - 2);
    Eigen::VectorXd x = qp.x_fixed;
    Eigen::VectorXd u(s.q - 1);
    Eigen::VectorXd u_alone(s.q - 1);
    const Eigen::VectorXd b_hat = reducedRightHandSide(changed);
    factored.solver().solveMultipliers(b_hat, u_alone);
    factored.solver().solve(b_hat, x, u);
    expectKktSolution(changed, b_hat, x, u);
    for (int j = 0; j < s.q - 1; ++j) {
      EXPECT_EQ(u_alone(j), u(j)) << "n " << s.n << " q " << s.q << " j " << j;
    }
  }
}

// The correction is the solution's change with the right-hand sides: x(b̂) + δx(r) = x(b̂ + r).
TEST(RangeSpaceSolver, CorrectionAddsTheSolutionForTheChangeOfTheRightHandSides) {
  std::mt19937 rng(43);
  std::normal_distribution<double> normal;
  for (const Shape& s : kShapes) {
    const EqualityQp qp = randomQp(rng, s.n, s.dense, s.q, s.fixed);
    Factored factored(qp);
    const Eigen::VectorXd b_hat = reducedRightHandSide(qp);
    const Eigen::VectorXd r = Eigen::VectorXd::NullaryExpr(s.q, [&] { return normal(rng); });
    Eigen::VectorXd x = qp.x_fixed;
    Eigen::VectorXd u(s.q);
    factored.solver().solve(b_hat, x, u);
    factored.solver().correct(r, x, u);
    expectKktSolution(qp, b_hat + r, x, u);
    const std::string what = "n " + std::to_string(s.n) + " q " + std::to_string(s.q);
    for (int i = 0; i < s.n; ++i) {
      if (qp.fixed[i] != 0) {
        EXPECT_EQ(x(i), qp.x_fixed(i)) << what;
      }
    }
  }
}

}  // namespace
}  // namespace servowalk::qp
