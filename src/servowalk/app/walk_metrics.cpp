#include "servowalk/app/walk_metrics.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace servowalk::app {

WalkMetrics::WalkMetrics(const Walk& walk, const std::vector<double>& segment_starts,
                         int max_stances) {
  for (std::size_t i = 0; i < walk.segments.size(); ++i) {
    WalkSegmentResult segment;
    segment.reference = walk.segments[i].velocity;
    segment.window_end_s = segment_starts[i] + walk.segments[i].duration;
    segment.window_start_s = segment.window_end_s - walk.segments[i].measure;
    segments_.push_back(segment);
  }
  sums_.assign(segments_.size(), Eigen::Vector3d::Zero());
  slips_.reserve(static_cast<std::size_t>(max_stances));
}

void WalkMetrics::closeStance(int side) {
  if (stance_[side] && slips_.size() < slips_.capacity()) {
    slips_.push_back(stance_slip_[side]);
  }
  stance_[side] = false;
}

void WalkMetrics::addTick(double time, double heading, const Eigen::Vector3d& p_world_com,
                          const std::array<Eigen::Vector2d, 2>& p_world_sole,
                          const std::array<bool, 2>& planned_contact) {
  for (int side = 0; side < 2; ++side) {
    if (planned_contact[side] && !stance_[side]) {
      stance_[side] = true;
      stance_start_[side] = p_world_sole[side];
      stance_slip_[side] = 0.0;
    } else if (!planned_contact[side]) {
      closeStance(side);
    }
    if (stance_[side]) {
      stance_slip_[side] =
          std::max(stance_slip_[side], (p_world_sole[side] - stance_start_[side]).norm());
    }
  }
  last_sole_ = p_world_sole;
  last_com_ = p_world_com;
  if (has_previous_) {
    // The displacement over one tick in the walking frame of the mean heading over it.
    const double dyaw = std::remainder(heading - previous_yaw_, 2.0 * std::numbers::pi);
    const Eigen::Vector2d d_local =
        Eigen::Rotation2Dd(-(previous_yaw_ + 0.5 * dyaw)) * (p_world_com - previous_com_).head<2>();
    for (std::size_t i = 0; i < segments_.size(); ++i) {
      WalkSegmentResult& segment = segments_[i];
      if (previous_time_ >= segment.window_start_s - 1e-9 && time <= segment.window_end_s + 1e-9) {
        sums_[i] += Eigen::Vector3d(d_local.x(), d_local.y(), dyaw);
        if (time >= segment.window_end_s - 1e-6) {
          segment.measured = true;
        }
      }
    }
  }
  has_previous_ = true;
  previous_time_ = time;
  previous_yaw_ = heading;
  previous_com_ = p_world_com;
}

WalkResult WalkMetrics::result(int steps, int mpc_failures) const {
  WalkResult out;
  out.steps = steps;
  out.mpc_failures = mpc_failures;
  out.segments = segments_;
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    const double window = segments_[i].window_end_s - segments_[i].window_start_s;
    out.segments[i].mean_velocity =
        window > 0.0 ? Eigen::Vector3d(sums_[i] / window) : Eigen::Vector3d::Zero();
  }
  out.foot_slip_m = slips_;
  for (int side = 0; side < 2; ++side) {
    if (stance_[side]) {
      out.foot_slip_m.push_back(stance_slip_[side]);
    }
  }
  for (const double slip : out.foot_slip_m) {
    out.max_foot_slip_m = std::max(out.max_foot_slip_m, slip);
  }
  if (has_previous_) {
    out.final_com_offset_m = (last_com_.head<2>() - 0.5 * (last_sole_[0] + last_sole_[1])).norm();
  }
  return out;
}

}  // namespace servowalk::app
