#include "servowalk/control/wrench_distribution.hpp"

#include <cmath>
#include <limits>

namespace servowalk::control {

namespace {

constexpr int kVariables = 12;   // [f_L; τ_L; f_R; τ_R]
constexpr int kRowsPerFoot = 9;  // normal force, friction (4), CoP (4)
constexpr double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace

WrenchDistribution::WrenchDistribution(const model::RobotModule& robot,
                                       const WrenchDistributionSettings& settings)
    : settings_(settings),
      friction_(robot.friction / std::sqrt(2.0)),
      problem_({kVariables, 0, 2 * kRowsPerFoot}),
      solver_({kVariables, 0, 2 * kRowsPerFoot}) {
  const std::array<const model::Foot*, 2> feet{&robot.left_foot, &robot.right_foot};
  for (int side = 0; side < 2; ++side) {
    half_sole_[side] = Eigen::Vector2d(feet[side]->length, feet[side]->width) / 2.0 -
                       Eigen::Vector2d::Constant(settings.cop_margin);
    half_sole_[side] = half_sole_[side].cwiseMax(0.0);
  }
  // The net wrench's map: forces and torques sum; each force's moment (the skew blocks) is set
  // by distribute().
  A_net_.setZero();
  for (int side = 0; side < 2; ++side) {
    A_net_.block<3, 3>(0, 6 * side).setIdentity();
    A_net_.block<3, 3>(3, 6 * side + 3).setIdentity();
  }
  problem_.l.setConstant(-kInfinity);
  problem_.u.setZero();
}

bool WrenchDistribution::distribute(const Eigen::Vector3d& force, const Eigen::Vector3d& moment,
                                    const std::array<model::SE3, 2>& X_world_sole,
                                    const std::array<bool, 2>& in_contact, double left_share) {
  // Moments about the soles' midpoint, not the world origin: far from it (a long walk) the
  // moment rows would grow with the distance and the QP's conditioning with them.
  const Eigen::Vector3d middle = 0.5 * (X_world_sole[0].p + X_world_sole[1].p);
  model::Vector6d desired;
  desired << force, moment - middle.cross(force);
  for (int side = 0; side < 2; ++side) {
    A_net_.block<3, 3>(3, 6 * side) = model::skew(X_world_sole[side].p - middle);
  }
  Eigen::MatrixXd& H = problem_.H;
  H = 2.0 * settings_.net_wrench_weight * A_net_.transpose() * A_net_;
  problem_.g = -2.0 * settings_.net_wrench_weight * A_net_.transpose() * desired;
  qp::RowMajorMatrix& C = problem_.C;
  C.setZero();
  for (int side = 0; side < 2; ++side) {
    const int k = 6 * side;
    const Eigen::Matrix3d Rt = X_world_sole[side].R.transpose();  // world to sole axes
    // The ankle torque about the sole's x and y.
    const Eigen::Matrix<double, 2, 3> P = Rt.topRows<2>();
    H.block<3, 3>(k + 3, k + 3) += 2.0 * settings_.ankle_torque_weight * P.transpose() * P;
    // Rows in sole axes: f_s = Rᵀ f, τ_s = Rᵀ τ; every row reads "· ≤ 0".
    const int r = kRowsPerFoot * side;
    const auto fz = Rt.row(2);
    C.block<1, 3>(r, k) = -fz;                              // f_z ≥ 0
    C.block<1, 3>(r + 1, k) = Rt.row(0) - friction_ * fz;   // f_x ≤ μ f_z
    C.block<1, 3>(r + 2, k) = -Rt.row(0) - friction_ * fz;  // −f_x ≤ μ f_z
    C.block<1, 3>(r + 3, k) = Rt.row(1) - friction_ * fz;   // f_y ≤ μ f_z
    C.block<1, 3>(r + 4, k) = -Rt.row(1) - friction_ * fz;  // −f_y ≤ μ f_z
    // The CoP (x, y) = (−τ_y, τ_x) / f_z inside the sole: |τ_x| ≤ w f_z, |τ_y| ≤ l f_z.
    const double l = half_sole_[side].x();
    const double w = half_sole_[side].y();
    C.block<1, 3>(r + 5, k + 3) = Rt.row(0);
    C.block<1, 3>(r + 5, k) = -w * fz;
    C.block<1, 3>(r + 6, k + 3) = -Rt.row(0);
    C.block<1, 3>(r + 6, k) = -w * fz;
    C.block<1, 3>(r + 7, k + 3) = Rt.row(1);
    C.block<1, 3>(r + 7, k) = -l * fz;
    C.block<1, 3>(r + 8, k + 3) = -Rt.row(1);
    C.block<1, 3>(r + 8, k) = -l * fz;
    const double bound = in_contact[side] ? kInfinity : 0.0;
    problem_.x_lower.segment<6>(k).setConstant(-bound);
    problem_.x_upper.segment<6>(k).setConstant(bound);
  }
  // (1 − ρ) f_L,z − ρ f_R,z, world z as the normal.
  if (in_contact[0] && in_contact[1]) {
    Eigen::Matrix<double, 1, kVariables> split = Eigen::Matrix<double, 1, kVariables>::Zero();
    split(2) = 1.0 - left_share;
    split(8) = -left_share;
    H += 2.0 * settings_.pressure_weight * split.transpose() * split;
  }
  H.diagonal().array() += 1e-6;
  const qp::Result& result = solver_.solve(problem_);
  if (result.status != qp::Status::kOptimal) {
    return false;
  }
  wrenches_[0] = result.x.head<6>();
  wrenches_[1] = result.x.tail<6>();
  return true;
}

}  // namespace servowalk::control
