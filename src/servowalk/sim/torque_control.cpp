#include "servowalk/sim/torque_control.hpp"

namespace servowalk::sim {

TorqueControl::TorqueControl(const model::RobotModule& module) : loop_(module.model) {}

HoldResult TorqueControl::hold(Simulation& simulation, const Targets& targets, int steps) {
  return loop_.run(simulation, steps,
                   [&](const auto& q, const auto& v, Eigen::VectorXd& tau_demanded,
                       Eigen::VectorXd& tau_applied) {
                     tau_demanded = targets.tau +
                                    targets.stiffness.cwiseProduct(targets.q_ref - q) +
                                    targets.damping.cwiseProduct(targets.v_ref - v);
                     tau_applied = tau_demanded.cwiseMax(-loop_.tauMax()).cwiseMin(loop_.tauMax());
                   });
}

}  // namespace servowalk::sim
