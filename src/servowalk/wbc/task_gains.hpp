#pragma once

#include <Eigen/Core>
#include <cmath>

namespace servowalk::wbc {

// How a task enters the QP cost: the desired task acceleration ë* = -K e - D ė + ë_ref and
// the weight of each row in w ‖J q̈ + J̇q̇ - ë*‖² (Vaillant et al. 2016, eq. 8). A row of
// weight 0 is not controlled (per-axis selection).
struct TaskGains {
  Eigen::VectorXd stiffness;  // K per row, 1/s^2
  Eigen::VectorXd damping;    // D per row, 1/s
  Eigen::VectorXd weights;    // per row, dimensionless

  // The same stiffness and weight on every row, critically damped (D = 2 √K).
  static TaskGains uniform(int dimension, double stiffness, double weight) {
    return {Eigen::VectorXd::Constant(dimension, stiffness),
            Eigen::VectorXd::Constant(dimension, 2.0 * std::sqrt(stiffness)),
            Eigen::VectorXd::Constant(dimension, weight)};
  }
};

}  // namespace servowalk::wbc
