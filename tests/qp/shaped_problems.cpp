#include "shaped_problems.hpp"

#include <cmath>
#include <limits>
#include <random>

namespace servowalk::qp::testing {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

Eigen::MatrixXd gaussian(std::mt19937& rng, Eigen::Index rows, Eigen::Index cols) {
  std::normal_distribution<double> normal;
  return Eigen::MatrixXd::NullaryExpr(rows, cols, [&] { return normal(rng); });
}

// Every datum multiplied by (1 + ε N(0,1)), entry by entry; zeros stay zero.
void perturb(std::mt19937& rng, double epsilon, Eigen::MatrixXd& m) {
  m.array() *= 1.0 + epsilon * gaussian(rng, m.rows(), m.cols()).array();
}

}  // namespace

Problem controllerProblem(unsigned seed, double perturbation, unsigned perturbation_seed) {
  constexpr int kAccelerations = 38;
  constexpr int kForces = 32;
  constexpr int n = kAccelerations + kForces;
  constexpr int kTaskRows = 40;
  constexpr double kTaskOffset = 1.0;
  std::mt19937 rng(seed);
  Problem p({n, 20, 150});
  // Tasks act on the accelerations only; ε‖x‖² (ε = 1e-3) makes the force block definite.
  Eigen::MatrixXd tasks = Eigen::MatrixXd::Zero(kTaskRows, n);
  tasks.leftCols(kAccelerations) = gaussian(rng, kTaskRows, kAccelerations);
  Eigen::MatrixXd H = tasks.transpose() * tasks;
  H.diagonal().array() += 1e-3;
  Eigen::VectorXd x_feasible = gaussian(rng, n, 1);
  x_feasible.tail(kForces) = x_feasible.tail(kForces).cwiseAbs();
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(20, n);
  A.topRows(6) = gaussian(rng, 6, n);
  A.bottomRows(14).leftCols(kAccelerations) = gaussian(rng, 14, kAccelerations);
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(150, n);
  C.topRows(32) = gaussian(rng, 32, n);
  C.bottomRows(118).leftCols(kAccelerations) = gaussian(rng, 118, kAccelerations);
  // The tasks ask for accelerations that the constraints do not allow, so the optimum sits
  // on about 30 of them; the forces' own target is feasible.
  Eigen::VectorXd target = x_feasible;
  target.head(kAccelerations) += kTaskOffset * gaussian(rng, kAccelerations, 1);
  Eigen::MatrixXd g = -H * target;
  if (perturbation > 0.0) {
    std::mt19937 jitter(perturbation_seed);
    perturb(jitter, perturbation, tasks);
    H = tasks.transpose() * tasks;
    H.diagonal().array() += 1e-3;
    perturb(jitter, perturbation, A);
    perturb(jitter, perturbation, C);
    perturb(jitter, perturbation, g);
  }
  p.H = H;
  p.g = g;
  p.A = A;
  p.b = A * x_feasible;
  p.C = C;
  const Eigen::VectorXd Cx = C * x_feasible;
  std::uniform_real_distribution<double> margin(0.2, 1.0);
  for (int i = 0; i < 150; ++i) {
    const double norm = C.row(i).norm();
    p.l(i) = Cx(i) - norm * margin(rng);
    p.u(i) = Cx(i) + norm * margin(rng);
  }
  p.x_lower.tail(kForces).setZero();
  return p;
}

namespace {

// Herdt 2010, eq. 4–5: the CoM state ĉ = (c, ċ, c̈) under piecewise-constant jerk, and the
// ZMP z = c − (h/g) c̈, predicted over N samples of length T.
struct Prediction {
  Eigen::MatrixXd Pvs, Pvu, Pzs, Pzu;
};

Prediction predict(int N, double T, double h_over_g) {
  Prediction P{Eigen::MatrixXd(N, 3), Eigen::MatrixXd::Zero(N, N), Eigen::MatrixXd(N, 3),
               Eigen::MatrixXd::Zero(N, N)};
  for (int i = 1; i <= N; ++i) {
    P.Pvs.row(i - 1) << 0.0, 1.0, i * T;
    P.Pzs.row(i - 1) << 1.0, i * T, i * i * T * T / 2.0 - h_over_g;
    for (int j = 1; j <= i; ++j) {
      const int k = i - j;
      P.Pvu(i - 1, j - 1) = (2 * k + 1) * T * T / 2.0;
      P.Pzu(i - 1, j - 1) = (1 + 3 * k + 3 * k * k) * T * T * T / 6.0 - T * h_over_g;
    }
  }
  return P;
}

}  // namespace

Problem walkingMpcProblem(double phase, double com_velocity) {
  constexpr int N = 16;
  constexpr int kSteps = 2;
  constexpr int n = 2 * N + 2 * kSteps;
  constexpr double T = 0.1;
  constexpr double kStepSamples = 8;                        // 0.8 s steps
  constexpr double alpha = 1.0, beta = 1e-6, gamma = 1e-5;  // Herdt 2010 weights
  constexpr double yaw = 0.1;                               // heading of the feet, rad
  constexpr double half_length = 0.06, half_width = 0.03;   // shrunk sole, m
  const Prediction P = predict(N, T, 0.78 / 9.81);
  // Samples still on the current foot, then kStepSamples on each planned footstep.
  // At most kStepSamples − 1, so that the second footstep has a sample in the horizon.
  const int current = 1 + static_cast<int>(std::lround((1.0 - phase) * (kStepSamples - 2)));
  Eigen::MatrixXd V = Eigen::MatrixXd::Zero(N, kSteps);
  Eigen::VectorXd on_current = Eigen::VectorXd::Zero(N);
  for (int i = 0; i < N; ++i) {
    const int step = i < current ? -1 : std::min(kSteps - 1, (i - current) / 8);
    (step < 0 ? on_current(i) : V(i, step)) = 1.0;
  }
  const Eigen::Vector3d c_x(0.02, com_velocity, 0.0);
  const Eigen::Vector3d c_y(0.07, 0.0, 0.0);
  const Eigen::Vector2d foot(0.0, 0.09);  // current (left) support foot, m
  // Per axis a, variables [X_a (N), F_a (2)]; Herdt 2010, eq. 11.
  Problem p({n, 0, 2 * N + 5 * kSteps});
  Eigen::MatrixXd Z(N, N + kSteps);  // ZMP tracking residual, per axis
  Z << P.Pzu, -V;
  Eigen::MatrixXd Vel = Eigen::MatrixXd::Zero(N, N + kSteps);
  Vel.leftCols(N) = P.Pvu;
  Eigen::MatrixXd block = alpha * Vel.transpose() * Vel + beta * Z.transpose() * Z;
  block.topLeftCorner(N, N).diagonal().array() += gamma;
  const Eigen::VectorXd v_ref = Eigen::VectorXd::Constant(N, 0.2);
  const Eigen::VectorXd zx0 = P.Pzs * c_x - on_current * foot.x();
  const Eigen::VectorXd zy0 = P.Pzs * c_y - on_current * foot.y();
  p.H.setZero();
  p.H.topLeftCorner(N + kSteps, N + kSteps) = block;
  p.H.bottomRightCorner(N + kSteps, N + kSteps) = block;
  p.g.head(N + kSteps) =
      alpha * Vel.transpose() * (P.Pvs * c_x - v_ref) + beta * Z.transpose() * zx0;
  p.g.tail(N + kSteps) = alpha * Vel.transpose() * (P.Pvs * c_y) + beta * Z.transpose() * zy0;
  // ZMP in the support foot's frame: R(yaw)ᵀ (z − f) inside the shrunk sole.
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  for (int i = 0; i < N; ++i) {
    const Eigen::RowVectorXd zx = Z.row(i), zy = Z.row(i);
    p.C.row(i) << cy * zx, sy * zy;
    p.C.row(N + i) << -sy * zx, cy * zy;
    const double ox = cy * zx0(i) + sy * zy0(i), oy = -sy * zx0(i) + cy * zy0(i);
    p.l(i) = -half_length - ox;
    p.u(i) = half_length - ox;
    p.l(N + i) = -half_width - oy;
    p.u(N + i) = half_width - oy;
  }
  // Reachability of each footstep from the one before (Herdt 2010, §IV-B): forward 0.3 m,
  // back 0.2 m, across 0.16–0.3 m with alternating side, and a diagonal cut.
  const int fx = N, fy = 2 * N + kSteps;
  for (int s = 0; s < kSteps; ++s) {
    const double side = s % 2 == 0 ? -1.0 : 1.0;  // first step lands on the right
    const int row = 2 * N + 5 * s;
    const auto difference = [&](int r, double ax, double ay) {
      p.C(r, fx + s) = ax;
      p.C(r, fy + s) = ay;
      if (s > 0) {
        p.C(r, fx + s - 1) = -ax;
        p.C(r, fy + s - 1) = -ay;
      }
    };
    const double prev_x = s == 0 ? foot.x() : 0.0, prev_y = s == 0 ? foot.y() : 0.0;
    const double offset_y = side * prev_y;
    difference(row, 1.0, 0.0);
    p.u(row) = 0.3 + prev_x;
    difference(row + 1, -1.0, 0.0);
    p.u(row + 1) = 0.2 - prev_x;
    difference(row + 2, 0.0, side);
    p.l(row + 2) = 0.16 + offset_y;
    p.u(row + 2) = 0.3 + offset_y;
    difference(row + 3, 1.0, side);
    p.u(row + 3) = 0.5 + prev_x + offset_y;
    difference(row + 4, -1.0, -side);
    p.l(row + 4) = -kInfinity;
    p.u(row + 4) = 0.0 - prev_x - offset_y;
  }
  return p;
}

}  // namespace servowalk::qp::testing
