#pragma once

#include <Eigen/Core>
#include <optional>

#include "servowalk/model/robot_module.hpp"

namespace servowalk::sim {

// The joint position servos of a position-controlled robot (its motor drivers), run before
// every physics step: τ = kp (q_ref - q) + kd (q̇_ref - q̇), saturated at ±tau_max. Vectors are
// per actuated joint, in joint order (rad or m, rad/s or m/s, N m or N).
class PositionServo {
 public:
  // Gains from the module's drives, limits from its model.
  explicit PositionServo(const model::RobotModule& module);

  // Writes the demanded (unsaturated) and the applied (saturated) torques. Allocation-free.
  void torque(const Eigen::Ref<const Eigen::VectorXd>& q_joints,
              const Eigen::Ref<const Eigen::VectorXd>& v_joints,
              const Eigen::Ref<const Eigen::VectorXd>& q_ref,
              const Eigen::Ref<const Eigen::VectorXd>& v_ref,
              Eigen::Ref<Eigen::VectorXd> tau_demanded,
              Eigen::Ref<Eigen::VectorXd> tau_applied) const;

  // The first joint for which explicit integration of the PD at step `timestep` (s) is
  // unstable: its inertia (`joint_inertia`, the joint's diagonal entry of M with armature, kg m²)
  // must exceed h·kd/2 + h²·kp/4, the stability bound of semi-implicit Euler (MuJoCo's Euler
  // integrator) for a PD recomputed at every step. nullopt when every joint is stable.
  [[nodiscard]] std::optional<int> firstUnstableJoint(
      const Eigen::Ref<const Eigen::VectorXd>& joint_inertia, double timestep) const;

  [[nodiscard]] const Eigen::VectorXd& kp() const { return kp_; }
  [[nodiscard]] const Eigen::VectorXd& kd() const { return kd_; }
  [[nodiscard]] const Eigen::VectorXd& tauMax() const { return tau_max_; }

 private:
  Eigen::VectorXd kp_;       // N m / rad
  Eigen::VectorXd kd_;       // N m s / rad
  Eigen::VectorXd tau_max_;  // N m
};

}  // namespace servowalk::sim
