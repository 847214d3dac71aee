#include "servowalk/sim/position_control.hpp"

#include <algorithm>

namespace servowalk::sim {

PositionControl::PositionControl(const model::RobotModule& module)
    : servo_(module),
      q_(module.model.nq),
      v_(module.model.nv),
      tau_demanded_(module.model.njoints()),
      tau_applied_(module.model.njoints()),
      tau_first_(Eigen::VectorXd::Zero(module.model.njoints())),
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
  const auto n = static_cast<Eigen::Index>(tau_applied_.size());
  HoldResult result;
  for (int step = 0; step < steps && result.status == StepStatus::kOk; ++step) {
    simulation.state(q_, v_);
    servo_.torque(q_.tail(n), v_.tail(n), q_ref, v_ref, tau_demanded_, tau_applied_);
    result.max_torque_ratio =
        std::max(result.max_torque_ratio,
                 tau_demanded_.cwiseAbs().cwiseQuotient(servo_.tauMax()).maxCoeff());
    if (step == 0) {
      tau_first_ = tau_applied_;
    }
    result.status = simulation.step(tau_applied_, step == steps - 1);
  }
  return result;
}

}  // namespace servowalk::sim
