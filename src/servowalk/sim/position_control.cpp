#include "servowalk/sim/position_control.hpp"

namespace servowalk::sim {

PositionControl::PositionControl(const model::RobotModule& module)
    : servo_(module),
      loop_(module.model),
      q_offset_ref_(Eigen::VectorXd::Zero(module.model.njoints())) {}

HoldResult PositionControl::hold(Simulation& simulation,
                                 const Eigen::Ref<const Eigen::VectorXd>& q_ref,
                                 const Eigen::Ref<const Eigen::VectorXd>& v_ref,
                                 const Eigen::Ref<const Eigen::VectorXd>& tau_feedforward,
                                 int steps) {
  for (Eigen::Index j = 0; j < q_offset_ref_.size(); ++j) {
    const double kp = servo_.kp()[j];
    q_offset_ref_[j] = q_ref[j] + (kp > 0.0 ? tau_feedforward[j] / kp : 0.0);
  }
  return hold(simulation, q_offset_ref_, v_ref, steps);
}

HoldResult PositionControl::hold(Simulation& simulation,
                                 const Eigen::Ref<const Eigen::VectorXd>& q_ref,
                                 const Eigen::Ref<const Eigen::VectorXd>& v_ref, int steps) {
  return loop_.run(simulation, steps,
                   [&](const auto& q, const auto& v, Eigen::VectorXd& tau_demanded,
                       Eigen::VectorXd& tau_applied) {
                     servo_.torque(q, v, q_ref, v_ref, tau_demanded, tau_applied);
                   });
}

}  // namespace servowalk::sim
