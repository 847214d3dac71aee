#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

#include "servowalk/app/scenario.hpp"

namespace servowalk::app {

// One velocity segment of a walk: its reference and the mean measured velocity over the
// window at its end (walking frame of the measured torso's yaw: vx, vy m/s; yaw rate rad/s).
struct WalkSegmentResult {
  Eigen::Vector3d reference = Eigen::Vector3d::Zero();
  double window_start_s = 0.0;
  double window_end_s = 0.0;
  Eigen::Vector3d mean_velocity = Eigen::Vector3d::Zero();
  bool measured = false;  // the run reached the window's end
};

// The walking figures of a run, from the simulator's state.
struct WalkResult {
  int steps = 0;  // footsteps the generator completed
  std::vector<WalkSegmentResult> segments;
  // Per stance (a foot planned on the ground, from touchdown to lift-off, in time order of
  // their ends): the largest horizontal displacement of the measured sole centre from where it
  // stood when the stance began, m.
  std::vector<double> foot_slip_m;
  double max_foot_slip_m = 0.0;
  double final_com_offset_m = 0.0;  // final CoM (x-y) from the centre of the two soles
  int mpc_failures = 0;
  int reanchorings = 0;  // times the model was re-anchored on the measured base
  // Ticks whose stabiliser wrench distribution failed (the previous kept); none without one.
  std::optional<int> stabilizer_failures;
};

// Accumulates the WalkResult tick by tick; allocation-free after construction.
class WalkMetrics {
 public:
  // `segment_starts` (s) as the walk plan times them; `max_stances` bounds the stances
  // recorded (room reserved once).
  WalkMetrics(const Walk& walk, const std::vector<double>& segment_starts, int max_stances);

  // Per control tick: time (s), the measured heading (torso yaw, rad), CoM (world, m), sole centres
  // (world x-y, m, left then right) and whether the plan has each foot on the ground.
  void addTick(double time, double heading, const Eigen::Vector3d& p_world_com,
               const std::array<Eigen::Vector2d, 2>& p_world_sole,
               const std::array<bool, 2>& planned_contact);
  // Closes the open stances; `steps` and `mpc_failures` come from the plan.
  [[nodiscard]] WalkResult result(int steps, int mpc_failures) const;

 private:
  void closeStance(int side);

  std::vector<WalkSegmentResult> segments_;
  std::vector<double> slips_;
  std::array<bool, 2> stance_{false, false};
  std::array<Eigen::Vector2d, 2> stance_start_;
  std::array<double, 2> stance_slip_{0.0, 0.0};
  std::array<Eigen::Vector2d, 2> last_sole_;
  bool has_previous_ = false;
  double previous_time_ = 0.0;
  double previous_yaw_ = 0.0;
  Eigen::Vector3d previous_com_ = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> sums_;  // per segment: local displacement x, y and yaw change
  Eigen::Vector3d last_com_ = Eigen::Vector3d::Zero();
};

}  // namespace servowalk::app
