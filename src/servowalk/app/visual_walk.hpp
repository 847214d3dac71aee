#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "servowalk/app/visual_scenario.hpp"
#include "servowalk/app/visual_servo.hpp"
#include "servowalk/app/walk_plan.hpp"
#include "servowalk/coupling/visual_walking_coupling.hpp"
#include "servowalk/model/data.hpp"

namespace servowalk::app {

// What the coupled walk did over a run.
struct MissionResult {
  double path_length_m = 0.0;    // the measured CoM's path on the floor (x-y)
  double walking_time_s = 0.0;   // time the coupling asked to walk (or to turn, searching)
  double search_turn_rad = 0.0;  // yaw turned in place looking for a target not seen yet
};

// The seed's coupling of visual servoing and walking, run every control tick before the
// walk's references are set: the visual errors (the forward distance t_x of the tracker's
// desired hand pose from the walking frame's origin, the planned CoM on the floor, less the
// scenario's reach distance; and the gaze yaw, both in the walking frame: the generator's
// heading; all in the controller's world, as the tracker's estimate) go
// through coupling::couplingLaw (bounded, direction kept) into the walk's velocity reference,
// gated by coupling::WalkDecision and rate-limited. The hand task is on only while the generator
// stands and the decision is not to walk. A target lost stops the walk (the robot then stands,
// gazing at the last estimate); one never seen yet makes the robot turn in place at
// search_yaw_rate, up to search_angle, then stand (search_yaw_rate 0: it stands at once).
class VisualWalk {
 public:
  [[nodiscard]] static std::vector<std::string> logColumns();

  explicit VisualWalk(const VisualCoupling& coupling);

  // After servo.update(t): the walk's reference and the hand's gate. `p_world_com_measured`:
  // the simulator's CoM (for the path length).
  void update(double t, const Eigen::Vector3d& p_world_com_measured, VisualServo& servo,
              WalkPlan& walk);

  [[nodiscard]] const Eigen::VectorXd& logRow() const { return row_; }
  [[nodiscard]] const MissionResult& result() const { return result_; }

 private:
  VisualCoupling coupling_;
  coupling::CouplingSettings unbounded_law_;  // the law without its bounds, for the log
  coupling::WalkDecision decision_;
  Eigen::VectorXd row_;
  Eigen::Vector3d commanded_ = Eigen::Vector3d::Zero();  // the rate-limited reference
  Eigen::Vector2d previous_com_ = Eigen::Vector2d::Zero();
  bool has_previous_com_ = false;
  double last_t_ = 0.0;
  MissionResult result_;
};

}  // namespace servowalk::app
