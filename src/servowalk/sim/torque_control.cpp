#include "servowalk/sim/torque_control.hpp"

#include <algorithm>

namespace servowalk::sim {

TorqueControl::TorqueControl(const model::RobotModule& module)
    : tau_max_(module.model.tau_max),
      q_(module.model.nq),
      v_(module.model.nv),
      tau_demanded_(module.model.njoints()),
      tau_applied_(Eigen::VectorXd::Zero(module.model.njoints())),
      tau_first_(Eigen::VectorXd::Zero(module.model.njoints())) {}

HoldResult TorqueControl::hold(Simulation& simulation, const Targets& targets, int steps) {
  const auto n = static_cast<Eigen::Index>(tau_applied_.size());
  HoldResult result;
  for (int step = 0; step < steps && result.status == StepStatus::kOk; ++step) {
    simulation.state(q_, v_);
    tau_demanded_ = targets.tau + targets.stiffness.cwiseProduct(targets.q_ref - q_.tail(n)) +
                    targets.damping.cwiseProduct(targets.v_ref - v_.tail(n));
    result.max_torque_ratio = std::max(result.max_torque_ratio,
                                       tau_demanded_.cwiseAbs().cwiseQuotient(tau_max_).maxCoeff());
    tau_applied_ = tau_demanded_.cwiseMax(-tau_max_).cwiseMin(tau_max_);
    if (step == 0) {
      tau_first_ = tau_applied_;
    }
    result.status = simulation.step(tau_applied_, step == steps - 1);
  }
  return result;
}

}  // namespace servowalk::sim
