#include "servowalk/walking/walking_mpc.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace servowalk::walking {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kReachabilityRows = 5;

Eigen::Matrix2d rotation(double yaw) {
  return Eigen::Rotation2Dd(yaw).toRotationMatrix();
}

// N x N moving average: row i averages samples max(1, i - window + 1) .. i (1-based).
Eigen::MatrixXd movingAverage(int n, int window) {
  Eigen::MatrixXd W = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    const int first = std::max(0, i - window + 1);
    W.row(i).segment(first, i - first + 1).setConstant(1.0 / (i - first + 1));
  }
  return W;
}

}  // namespace

WalkingMpc::WalkingMpc(const WalkingMpcSettings& settings)
    : settings_(settings),
      prediction_(settings.horizon, settings.period, settings.com_height, settings.gravity),
      n_(settings.horizon),
      problem_(qp::Dimensions{2 * n_ + 4, 0, 2 * n_ + 2 * kReachabilityRows}),
      solver_(qp::Dimensions{2 * n_ + 4, 0, 2 * n_ + 2 * kReachabilityRows}),
      U_(Eigen::MatrixXd::Zero(n_, 2)),
      U_current_(Eigen::VectorXd::Zero(n_)),
      ref_x_(n_),
      ref_y_(n_),
      A_(n_, n_ + 2),
      b_(n_) {
  W_ = movingAverage(n_, std::max(1, settings.velocity_window));
  Pvu_tracked_ = W_ * prediction_.Pvu;
  Pvs_tracked_ = W_ * prediction_.Pvs;
}

int WalkingMpc::supportIndex(const WalkingMpcInput& input, int sample) const {
  return (input.samples_in_step + sample) / settings_.step_samples;
}

qp::Status WalkingMpc::solve(const WalkingMpcInput& input) {
  sides_ = {other(input.support.side), input.support.side};
  yaws_ = input.step_yaws;
  buildCost(input);
  buildZmpConstraints(input);
  buildReachability(input);
  buildBounds(input);
  return solver_.solve(problem_, solver_.result().active_set).status;
}

void WalkingMpc::buildCost(const WalkingMpcInput& input) {
  const LipmPrediction& P = prediction_;
  U_.setZero();
  U_current_.setZero();
  for (int i = 1; i <= n_; ++i) {
    const int k = supportIndex(input, i);
    if (k == 0) {
      U_current_[i - 1] = 1.0;
    } else {
      U_(i - 1, k - 1) = 1.0;
    }
    // The reference velocity turns with the planned heading (Herdt et al. 2010, §3.3).
    const Eigen::Vector2d v_world =
        rotation(input.heading + input.velocity.z() * i * settings_.period) *
        input.velocity.head<2>();
    ref_x_[i - 1] = v_world.x();
    ref_y_[i - 1] = v_world.y();
  }
  const double alpha = settings_.velocity_weight;
  const double beta = settings_.zmp_weight;
  // Hessian block of one axis: α [Pvu 0]ᵀ[Pvu 0] + β [Pzu -U]ᵀ[Pzu -U] + γ diag(I, 0).
  auto H = problem_.H.topLeftCorner(n_ + 2, n_ + 2);
  A_.leftCols(n_) = Pvu_tracked_;
  A_.rightCols(2).setZero();
  H.noalias() = alpha * A_.transpose() * A_;
  A_.leftCols(n_) = P.Pzu;
  A_.rightCols(2) = -U_;
  H.noalias() += beta * A_.transpose() * A_;
  H.diagonal().head(n_).array() += settings_.jerk_weight;
  problem_.H.bottomRightCorner(n_ + 2, n_ + 2) = H;
  problem_.H.topRightCorner(n_ + 2, n_ + 2).setZero();
  problem_.H.bottomLeftCorner(n_ + 2, n_ + 2).setZero();

  const auto gradient = [&](const Eigen::Vector3d& c_hat, const Eigen::VectorXd& ref,
                            double support, Eigen::Ref<Eigen::VectorXd> g) {
    b_.noalias() = Pvs_tracked_ * c_hat;
    b_.noalias() -= W_ * ref;
    g.head(n_).noalias() = alpha * Pvu_tracked_.transpose() * b_;
    g.tail(2).setZero();
    b_.noalias() = P.Pzs * c_hat;
    b_ -= support * U_current_;
    g.head(n_).noalias() += beta * P.Pzu.transpose() * b_;
    g.tail(2).noalias() -= beta * U_.transpose() * b_;
  };
  gradient(input.com_x, ref_x_, input.support.position.x(), problem_.g.head(n_ + 2));
  gradient(input.com_y, ref_y_, input.support.position.y(), problem_.g.tail(n_ + 2));
  addLateralStepTerm(input);
}

void WalkingMpc::addLateralStepTerm(const WalkingMpcInput& input) {
  // Only while the reference moves sideways: forward, turning and stopping, Herdt's cost alone
  // places the feet (at a zero reference the stop's steps must catch the CoM's momentum).
  const double delta = settings_.lateral_step_weight;
  if (delta <= 0.0 || input.velocity.y() == 0.0) {
    return;
  }
  // Each step's displacement from the foot before it, across that step's yaw: the feet
  // distance plus |vy| T_step on the foot's side (so that the trailing foot lands at the feet
  // distance), shifted by vy T_step. δ/2 (u_kᵀ F − t_k)² over F = [F₀x, F₁x, F₀y, F₁y], with
  // u₀ = n₀ on F₀ (from the fixed support f) and u₁ = n₁ on F₁ − F₀, n_k step k's lateral axis.
  const double vy_step = input.velocity.y() * settings_.step_samples * settings_.period;
  const double across = settings_.feet_distance + std::abs(vy_step);
  const std::array<Eigen::Index, 4> index{n_, n_ + 1, 2 * n_ + 2, 2 * n_ + 3};
  for (int k = 0; k < 2; ++k) {
    const double side = sides_[k] == Side::kLeft ? 1.0 : -1.0;
    const Eigen::Vector2d n = rotation(yaws_[k]) * Eigen::Vector2d::UnitY();
    Eigen::Vector4d u;
    double t = vy_step + side * across;
    if (k == 0) {
      u << n.x(), 0.0, n.y(), 0.0;
      t += n.dot(input.support.position);
    } else {
      u << -n.x(), n.x(), -n.y(), n.y();
    }
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) {
        problem_.H(index[r], index[c]) += delta * u[r] * u[c];
      }
      problem_.g[index[r]] -= delta * u[r] * t;
    }
  }
}

void WalkingMpc::buildZmpConstraints(const WalkingMpcInput& input) {
  const LipmPrediction& P = prediction_;
  const double a = settings_.foot_length / 2 - settings_.zmp_margin_x;
  const double b = settings_.foot_width / 2 - settings_.zmp_margin_y;
  problem_.C.topRows(2 * n_).setZero();
  for (int i = 1; i <= n_; ++i) {
    const int k = supportIndex(input, i);
    const double yaw = k == 0 ? input.support.yaw : yaws_[k - 1];
    const Eigen::Matrix2d Rt = rotation(yaw).transpose();
    const Eigen::Vector2d z_free(P.Pzs.row(i - 1).dot(input.com_x),
                                 P.Pzs.row(i - 1).dot(input.com_y));
    // Rᵀ (z - f) within the shrunk sole, z = Pzs ĉ + Pzu X⃛ and f fixed or a variable.
    Eigen::Vector2d offset = Rt * z_free;
    if (k == 0) {
      offset -= Rt * input.support.position;
    }
    for (int r = 0; r < 2; ++r) {
      const int row = 2 * (i - 1) + r;
      problem_.C.block(row, 0, 1, i) = Rt(r, 0) * P.Pzu.block(i - 1, 0, 1, i);
      problem_.C.block(row, n_ + 2, 1, i) = Rt(r, 1) * P.Pzu.block(i - 1, 0, 1, i);
      if (k > 0) {
        problem_.C(row, n_ + k - 1) = -Rt(r, 0);
        problem_.C(row, 2 * n_ + 2 + k - 1) = -Rt(r, 1);
      }
      const bool spanning = k == 0 && input.double_support;
      const double half = spanning ? input.support_half_size[r] : (r == 0 ? a : b);
      problem_.l[row] = -half - offset[r];
      problem_.u[row] = half - offset[r];
    }
  }
}

void WalkingMpc::buildReachability(const WalkingMpcInput& input) {
  // Edge k of the pentagon, mirrored for a right foot: nᵀ Rᵀ (F - f_previous) <= nᵀ v_k.
  const auto addSteps = [&](int first_row, int step, const Eigen::Vector2d& fixed_previous,
                            double yaw_previous) {
    const double mirror = sides_[step] == Side::kLeft ? 1.0 : -1.0;
    const Eigen::Matrix2d R = rotation(yaw_previous);
    for (int e = 0; e < kReachabilityRows; ++e) {
      Eigen::Vector2d v0 = settings_.reachable[e];
      Eigen::Vector2d v1 = settings_.reachable[(e + 1) % kReachabilityRows];
      v0.y() *= mirror;
      v1.y() *= mirror;
      // Outward normal of a counter-clockwise edge; mirroring reverses the orientation.
      const Eigen::Vector2d edge = v1 - v0;
      const Eigen::Vector2d normal = mirror * Eigen::Vector2d(edge.y(), -edge.x()).normalized();
      const Eigen::Vector2d m = R * normal;
      const int row = first_row + e;
      problem_.C.row(row).setZero();
      problem_.C(row, n_ + step) = m.x();
      problem_.C(row, 2 * n_ + 2 + step) = m.y();
      double bound = normal.dot(v0);
      if (step == 0) {
        bound += m.dot(fixed_previous);
      } else {
        problem_.C(row, n_) = -m.x();
        problem_.C(row, 2 * n_ + 2) = -m.y();
      }
      problem_.l[row] = -kInf;
      problem_.u[row] = bound;
    }
  };
  addSteps(2 * n_, 0, input.support.position, input.support.yaw);
  if (input.double_support) {
    problem_.l.segment<kReachabilityRows>(Eigen::Index{2} * n_).setConstant(-kInf);
    problem_.u.segment<kReachabilityRows>(Eigen::Index{2} * n_).setConstant(kInf);
  }
  addSteps(2 * n_ + kReachabilityRows, 1, Eigen::Vector2d::Zero(), yaws_[0]);
}

void WalkingMpc::buildBounds(const WalkingMpcInput& input) {
  problem_.x_lower.setConstant(-kInf);
  problem_.x_upper.setConstant(kInf);
  if (input.frozen_next != nullptr) {
    const Eigen::Vector2d& p = input.frozen_next->position;
    problem_.x_lower[n_] = problem_.x_upper[n_] = p.x();
    problem_.x_lower[2 * n_ + 2] = problem_.x_upper[2 * n_ + 2] = p.y();
  }
}

Eigen::Ref<const Eigen::VectorXd> WalkingMpc::jerkX() const {
  return solver_.result().x.head(n_);
}

Eigen::Ref<const Eigen::VectorXd> WalkingMpc::jerkY() const {
  return solver_.result().x.segment(n_ + 2, n_);
}

Footstep WalkingMpc::footstep(int k) const {
  const Eigen::VectorXd& x = solver_.result().x;
  return {Eigen::Vector2d(x[n_ + k], x[2 * n_ + 2 + k]), yaws_[k], sides_[k]};
}

}  // namespace servowalk::walking
