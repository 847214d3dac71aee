#pragma once

#include <array>

namespace servowalk::walking {

// Yaws of the next two footsteps, planned before the position QP so that it stays linear
// (Herdt et al. 2010, §3.3): each foot takes the heading the walking frame will have at its
// touchdown (heading + yaw rate × time), within max_relative_yaw (rad) of the foot before it,
// the foot-to-foot angle that the hip yaw joints allow.
[[nodiscard]] std::array<double, 2> planStepYaws(double heading, double yaw_rate,
                                                 double support_yaw, double time_to_touchdown,
                                                 double step_duration, double max_relative_yaw);

}  // namespace servowalk::walking
