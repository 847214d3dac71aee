#pragma once

#include <Eigen/Core>

#include "servowalk/model/robot_module.hpp"
#include "servowalk/sim/position_control.hpp"
#include "servowalk/sim/simulation.hpp"

namespace servowalk::sim {

// A robot in torque mode: the control tick's joint torques (N m, per actuated joint) are held
// constant over the physics steps of one control period, saturated at ±tau_max as the motors
// would. Owns its buffers, so holding allocates nothing. MuJoCo's sensors are computed in the last
// step of a hold only (the readings of the control tick that follows).
class TorqueControl {
 public:
  explicit TorqueControl(const model::RobotModule& module);

  // Runs `steps` physics steps with torques `tau`; stops at the first step that diverges.
  HoldResult hold(Simulation& simulation, const Eigen::Ref<const Eigen::VectorXd>& tau, int steps);

  // The saturated torques of the last hold (N m).
  [[nodiscard]] const Eigen::VectorXd& appliedTorque() const { return tau_applied_; }

 private:
  Eigen::VectorXd tau_max_;
  Eigen::VectorXd tau_applied_;
};

}  // namespace servowalk::sim
