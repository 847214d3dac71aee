#include "servowalk/control/walking_timing.hpp"

#include <cmath>

namespace servowalk::control {

namespace {

bool isWholeMultiple(double value, double period) {
  const double ratio = value / period;
  return ratio > 1.0 - 1e-9 && std::abs(ratio - std::round(ratio)) < 1e-6;
}

}  // namespace

std::optional<WalkingTimingError> walkingTimingError(const WalkingSettings& walk,
                                                     const wbc::ControllerSettings& whole_body) {
  if (!isWholeMultiple(walk.mpc_period, whole_body.dt)) {
    return WalkingTimingError{"mpc_period", "must be a whole multiple of the control period"};
  }
  if (!isWholeMultiple(walk.step_time, walk.mpc_period) ||
      std::lround(walk.step_time / walk.mpc_period) < 2) {
    return WalkingTimingError{"step_time", "must be a whole multiple (at least 2) of mpc_period"};
  }
  if (walk.horizon < 2 * std::lround(walk.step_time / walk.mpc_period)) {
    return WalkingTimingError{"horizon", "must cover two steps (2 step_time / mpc_period samples)"};
  }
  // The old support foot's contact ramps out during the step's double support; a longer ramp
  // would still hold the foot down when its swing starts.
  if (whole_body.contact_ramp_time > walk.mpc_period + 1e-9) {
    return WalkingTimingError{
        "mpc_period", "the double support (one mpc_period) must be at least the contact ramp time"};
  }
  if (2.0 * walk.landing_height / walk.landing_speed >=
      0.5 * (walk.step_time - walk.mpc_period)) {
    return WalkingTimingError{"landing_height",
                              "2 landing_height / landing_speed must be under half the swing"};
  }
  return std::nullopt;
}

}  // namespace servowalk::control
