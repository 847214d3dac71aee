#include "servowalk/app/replay_footsteps.hpp"

#include <algorithm>
#include <string>

namespace servowalk::app {

namespace {

void addFootsteps(const LogTable& log, int side, const std::vector<Eigen::Vector3d>& soles,
                  std::vector<Footstep>& out) {
  const std::string name = side == 0 ? "left" : "right";
  const std::vector<double>& time = log.column("time");
  const std::vector<double>& force = log.column("qp_" + name + "_fz");
  const std::vector<double>& x = log.column(name + "_foot_ref_x");
  const std::vector<double>& y = log.column(name + "_foot_ref_y");
  const std::vector<double>& yaw = log.column(name + "_foot_ref_yaw");
  const std::size_t rows = std::min(time.size(), soles.size());
  for (std::size_t start = 0; start < rows;) {
    if (!(force[start] > kPlannedContactForce)) {
      ++start;
      continue;
    }
    std::size_t end = start;
    while (end + 1 < rows && force[end + 1] > kPlannedContactForce) {
      ++end;
    }
    const std::size_t middle = (start + end) / 2;
    Footstep step;
    step.side = side;
    step.start_s = time[start];
    step.end_s = time[end];
    step.planned = Eigen::Vector3d(x[middle], y[middle], yaw[middle]);
    step.actual = soles[middle];
    out.push_back(step);
    start = end + 1;
  }
}

}  // namespace

std::vector<Footstep> findFootsteps(const LogTable& log,
                                    const std::array<std::vector<Eigen::Vector3d>, 2>& soles) {
  std::vector<Footstep> out;
  for (int side = 0; side < 2; ++side) {
    addFootsteps(log, side, soles[side], out);
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const Footstep& a, const Footstep& b) { return a.start_s < b.start_s; });
  return out;
}

}  // namespace servowalk::app
