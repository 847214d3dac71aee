#pragma once

#include <Eigen/Core>
#include <algorithm>

#include "servowalk/model/model.hpp"
#include "servowalk/sim/simulation.hpp"

namespace servowalk::sim {

// Outcome of holding joint targets over the physics steps of one control period.
struct HoldResult {
  StepStatus status = StepStatus::kOk;
  double max_torque_ratio = 0.0;  // largest demanded |τ| / τ_max over the steps
};

// What a robot's drives do between two control ticks, in either mode: before every physics
// step they read the fresh MuJoCo state and compute their joint torques from it (their inner
// loop runs faster than the controller), then the physics steps. Owns its buffers, so running
// allocates nothing. MuJoCo's sensors are computed in the last step only (the readings of the
// control tick that follows).
class DriveLoop {
 public:
  explicit DriveLoop(const model::Model& model)
      : tau_max_(model.tau_max),
        q_(model.nq),
        v_(model.nv),
        tau_demanded_(model.njoints()),
        tau_applied_(Eigen::VectorXd::Zero(model.njoints())),
        tau_first_(Eigen::VectorXd::Zero(model.njoints())) {}

  // Runs `steps` physics steps; stops at the first step that diverges. At each,
  // drive(q_joints, v_joints, tau_demanded, tau_applied) writes the drives' demanded and applied
  // (saturated) torques from the joints' positions and velocities, per actuated joint.
  template <typename Drive>
  HoldResult run(Simulation& simulation, int steps, const Drive& drive) {
    const auto n = static_cast<Eigen::Index>(tau_applied_.size());
    HoldResult result;
    for (int step = 0; step < steps && result.status == StepStatus::kOk; ++step) {
      simulation.state(q_, v_);
      drive(q_.tail(n), v_.tail(n), tau_demanded_, tau_applied_);
      result.max_torque_ratio = std::max(
          result.max_torque_ratio, tau_demanded_.cwiseAbs().cwiseQuotient(tau_max_).maxCoeff());
      if (step == 0) {
        tau_first_ = tau_applied_;
      }
      result.status = simulation.step(tau_applied_, step == steps - 1);
    }
    return result;
  }

  // The drives' torque limits (N m, or N), from the model.
  [[nodiscard]] const Eigen::VectorXd& tauMax() const { return tau_max_; }
  // Joint torques (N m) applied at the first step of the last run.
  [[nodiscard]] const Eigen::VectorXd& firstStepTorque() const { return tau_first_; }

 private:
  Eigen::VectorXd tau_max_;
  Eigen::VectorXd q_;  // nq, our convention
  Eigen::VectorXd v_;  // nv
  Eigen::VectorXd tau_demanded_;
  Eigen::VectorXd tau_applied_;
  Eigen::VectorXd tau_first_;
};

}  // namespace servowalk::sim
