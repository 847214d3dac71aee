#pragma once

#include <optional>
#include <string>

#include "servowalk/control/walking_bridge.hpp"
#include "servowalk/wbc/controller.hpp"

namespace servowalk::control {

// Why a walk's timing does not fit, and the WalkingSettings key at fault.
struct WalkingTimingError {
  std::string key;   // "mpc_period", "step_time", "horizon" or "landing_height"
  std::string what;  // one line
};

// The walk's timing against the controller's: the pattern generator steps by whole MPC
// samples, the controller by whole ticks, and a step's double support (one MPC period) holds the
// contact ramp. nullopt when it fits.
[[nodiscard]] std::optional<WalkingTimingError> walkingTimingError(
    const WalkingSettings& walk, const wbc::ControllerSettings& whole_body);

}  // namespace servowalk::control
