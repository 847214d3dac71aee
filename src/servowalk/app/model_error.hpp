#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "servowalk/model/robot_module.hpp"

namespace servowalk::app {

// How the simulated robot differs from the controller's model (scenario key `model_error`):
// the controller keeps the robot module's nominal model, the simulator gets the changed one.
struct ModelError {
  double mass_scale = 1.0;  // every body's mass (and inertia) times this
  double mass_noise = 0.0;  // relative σ of a Gaussian factor per body, drawn from `seed`
  std::uint64_t seed = 1;
  Eigen::Vector3d com_offset = Eigen::Vector3d::Zero();  // m, added to the base body's CoM

  [[nodiscard]] bool any() const {
    return mass_scale != 1.0 || mass_noise != 0.0 || !com_offset.isZero(0.0);
  }
};

// The robot module with its bodies' masses and inertias scaled (a body's density changes, its
// shape does not: mass and rotational inertia by the same factor, at least 0.05) and the
// floating base's CoM moved, as `error` says.
[[nodiscard]] model::RobotModule withModelError(const model::RobotModule& module,
                                                const ModelError& error);

}  // namespace servowalk::app
