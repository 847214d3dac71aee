#include "servowalk/sim/torque_control.hpp"

namespace servowalk::sim {

TorqueControl::TorqueControl(const model::RobotModule& module)
    : tau_max_(module.model.tau_max), tau_applied_(Eigen::VectorXd::Zero(module.model.njoints())) {}

HoldResult TorqueControl::hold(Simulation& simulation, const Eigen::Ref<const Eigen::VectorXd>& tau,
                               int steps) {
  HoldResult result;
  result.max_torque_ratio = tau.cwiseAbs().cwiseQuotient(tau_max_).maxCoeff();
  tau_applied_ = tau.cwiseMax(-tau_max_).cwiseMin(tau_max_);
  for (int step = 0; step < steps && result.status == StepStatus::kOk; ++step) {
    result.status = simulation.step(tau_applied_, step == steps - 1);
  }
  return result;
}

}  // namespace servowalk::sim
