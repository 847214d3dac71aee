#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "servowalk/app/log_columns.hpp"
#include "servowalk/app/visual_result.hpp"
#include "servowalk/app/visual_world.hpp"
#include "servowalk/control/visual_servo.hpp"
#include "servowalk/model/data.hpp"
#include "servowalk/model/robot_module.hpp"
#include "servowalk/sim/simulation.hpp"

namespace servowalk::app {

// Grades a run's visual servoing against the simulator's ground truth, tick by tick: the
// target centre in the true image of the simulated head camera, the hand's pose on the
// simulated state against the true target composed with the grasp offset, and what the
// controller's tracker made of perception's observations (docs/scenario.md, criteria).
class VisualGrader {
 public:
  VisualGrader(const Visual& visual, const model::RobotModule& module,
               const control::VisualServo& servo, double control_period);

  // After the controller's tick at t (s), on the simulated state (whose kinematics `measured`
  // holds): `observation` is what perception delivered at this tick.
  void measure(double t, const VisualWorld& world, const sim::Simulation& simulation,
               const model::Data& measured, const vision::TargetObservation& observation);

  // The visual columns of log.csv: truth and the controller's view of the target.
  void addColumns(LogColumns& columns) const;
  [[nodiscard]] VisualResult result(const VisualWorld& world) const;
  // The failed criteria, one line each.
  void failures(const VisualResult& result, std::vector<std::string>& out) const;

 private:
  struct Truth {
    std::optional<Eigen::Vector2d> gaze_pixel;  // the target centre in the true image
    double hand_position_error = 0.0;
    double hand_orientation_error = 0.0;
  };
  [[nodiscard]] Truth truth(double t, const VisualWorld& world, const sim::Simulation& simulation,
                            const model::Data& measured) const;
  [[nodiscard]] bool withinCriteria(const Truth& truth) const;

  const Visual& visual_;
  const model::RobotModule& module_;
  const control::VisualServo& servo_;
  const control::VisualServoSettings& settings_;
  Eigen::Vector2d px_desired_;  // the gaze's desired pixel
  double period_;
  // The last tick's figures, for the log.
  double t_ = 0.0;
  Truth now_;
  bool observation_visible_ = false;
  // Running figures.
  int ticks_ = 0;
  int visible_ticks_ = 0;
  bool was_lost_ = false;
  int lost_ticks_ = 0;
  int lost_events_ = 0;
  std::optional<double> last_violation_;
  std::optional<double> first_within_;
  std::optional<bool> visible_at_start_;
  bool violated_at_end_ = true;
  bool measured_ = false;
  std::optional<double> max_position_error_;
  std::optional<double> max_orientation_error_;
  std::optional<double> max_gaze_error_;
};

}  // namespace servowalk::app
