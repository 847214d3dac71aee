#include "servowalk/walking/step_yaw_planner.hpp"

#include <algorithm>

namespace servowalk::walking {

std::array<double, 2> planStepYaws(double heading, double yaw_rate, double support_yaw,
                                   double time_to_touchdown, double step_duration,
                                   double max_relative_yaw) {
  const auto limited = [&](double target, double previous) {
    return previous + std::clamp(target - previous, -max_relative_yaw, max_relative_yaw);
  };
  const double first = limited(heading + yaw_rate * time_to_touchdown, support_yaw);
  const double second = limited(heading + yaw_rate * (time_to_touchdown + step_duration), first);
  return {first, second};
}

}  // namespace servowalk::walking
