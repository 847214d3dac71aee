#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "servowalk/app/log_table.hpp"

namespace servowalk::app {

// A foot's stance on the floor as the controller planned it and as the simulated robot made it.
struct Footstep {
  int side = 0;          // 0 left, 1 right
  double start_s = 0.0;  // the planned contact: the QP puts weight on the foot
  double end_s = 0.0;
  // x, y (m, world) and yaw (rad) of the foot task's reference (the planned footstep) and of
  // the simulated sole, at the stance's middle tick.
  Eigen::Vector3d planned = Eigen::Vector3d::Zero();
  Eigen::Vector3d actual = Eigen::Vector3d::Zero();
};

// The QP's normal force (N) above which a foot counts as in its planned contact.
inline constexpr double kPlannedContactForce = 1.0;

// The footsteps of a run, in the order they start: each run of ticks where the log's
// qp_<side>_fz exceeds kPlannedContactForce, the planned pose from <side>_foot_ref_x, _y and
// _yaw, the actual one from `soles[side][tick]` (x, y, yaw of the simulated sole). A column the
// log lacks is a config::LoadError naming the file and the column.
[[nodiscard]] std::vector<Footstep> findFootsteps(
    const LogTable& log, const std::array<std::vector<Eigen::Vector3d>, 2>& soles);

}  // namespace servowalk::app
