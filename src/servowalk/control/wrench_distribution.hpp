#pragma once

#include <Eigen/Core>
#include <array>

#include "servowalk/model/robot_module.hpp"
#include "servowalk/model/se3.hpp"
#include "servowalk/qp/dual_active_set_solver.hpp"

namespace servowalk::control {

// Weights of the distribution's cost (after mc_rtc's StabilizerTask, Caron et al. 2019).
struct WrenchDistributionSettings {
  double net_wrench_weight = 1e4;    // on the net wrench's error
  double ankle_torque_weight = 100;  // on each foot's torque about its sole's x and y
  double pressure_weight = 1;        // on the split of the normal forces from the one asked
  double cop_margin = 0.01;          // m, the CoPs stay this far inside the soles
};

// Distributes a desired net contact wrench between the feet on the floor (Caron, Kheddar,
// Tempier, "Stair climbing stabilization of the HRP-4 humanoid robot using whole-body
// admittance control", ICRA 2019, §IV-C), a small QP over each foot's wrench w_i = [f_i; τ_i]
// at its sole frame o_i (world axes):
//   min  W_net ‖Σ [f_i; τ_i + o_i × f_i] − [f_d; τ_d]‖² + W_ankle Σ ‖(R_iᵀ τ_i)_xy‖²
//        + W_pressure ((1 − ρ) f_L,z − ρ f_R,z)²
//   s.t. each foot's normal force ≥ 0, its CoP inside its sole less the margin, its
//        tangential force inside the friction pyramid; a foot off the floor carries nothing.
// ρ is the share of the normal force asked of the left foot in double support. Sized once;
// distribute() does not allocate.
class WrenchDistribution {
 public:
  WrenchDistribution(const model::RobotModule& robot, const WrenchDistributionSettings& settings);

  // `force` and `moment` (about the world origin): the net wrench wanted from the floor (N,
  // N m, world axes); `X_world_sole`: the soles' poses. False when the QP fails: the
  // previous distribution is then kept.
  bool distribute(const Eigen::Vector3d& force, const Eigen::Vector3d& moment,
                  const std::array<model::SE3, 2>& X_world_sole,
                  const std::array<bool, 2>& in_contact, double left_share);

  // The floor's wrench [f; τ] on foot `side` at its sole frame, world axes.
  [[nodiscard]] const model::Vector6d& wrench(int side) const { return wrenches_[side]; }

 private:
  WrenchDistributionSettings settings_;
  std::array<Eigen::Vector2d, 2> half_sole_;  // m, half length and width less the margin
  double friction_;                           // of the pyramid inscribed in the cone
  qp::Problem problem_;
  qp::DualActiveSetSolver solver_;
  Eigen::Matrix<double, 6, 12> A_net_;
  std::array<model::Vector6d, 2> wrenches_{model::Vector6d::Zero(), model::Vector6d::Zero()};
};

}  // namespace servowalk::control
