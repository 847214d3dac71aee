#pragma once

#include <Eigen/Core>

#include "servowalk/model/robot_module.hpp"
#include "servowalk/sim/drive_loop.hpp"
#include "servowalk/sim/simulation.hpp"

namespace servowalk::sim {

// A robot in torque mode: its drives apply the control tick's joint torques plus a joint
// impedance around the tick's targets, recomputed from the fresh MuJoCo state before every
// physics step as a torque-controlled drive runs its inner loop faster than the controller:
// τ = τ_ff + K (q_ref − q) + D (q̇_ref − q̇), saturated at ±tau_max. Per actuated joint (N m,
// rad, rad/s; K in N m/rad, D in N m s/rad), run by a DriveLoop. Holding allocates nothing.
class TorqueControl {
 public:
  explicit TorqueControl(const model::RobotModule& module);

  // What a hold applies: the feed-forward torques, the targets and the impedance's gains.
  struct Targets {
    const Eigen::VectorXd& tau;
    const Eigen::VectorXd& q_ref;
    const Eigen::VectorXd& v_ref;
    const Eigen::VectorXd& stiffness;
    const Eigen::VectorXd& damping;
  };
  // Runs `steps` physics steps; stops at the first step that diverges.
  HoldResult hold(Simulation& simulation, const Targets& targets, int steps);

  // Joint torques (N m) applied at the first step of the last hold.
  [[nodiscard]] const Eigen::VectorXd& firstStepTorque() const { return loop_.firstStepTorque(); }

 private:
  DriveLoop loop_;
};

}  // namespace servowalk::sim
