#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "servowalk/app/scenario.hpp"
#include "servowalk/model/model.hpp"

namespace servowalk::app {

// Median, 99th percentile and maximum of the control tick's duration, µs.
struct TickTimes {
  double median = 0.0;
  double p99 = 0.0;
  double max = 0.0;
};

// The figures of a run that the summary reports, accumulated tick by tick and step by step.
class RunMetrics {
 public:
  // Reserves room for `expected_ticks` tick durations, so that recording never allocates.
  RunMetrics(const model::Model& model, const Criteria& criteria, int expected_ticks);

  // Per control period: the largest demanded |τ| / τ_max over its physics steps.
  void addTorqueRatio(double torque_ratio);
  // Per control tick: time (s), configuration, CoM (world, m), the ZMP's margin inside the
  // support polygon (m; nullopt when the floor carries nothing) and the tick's duration (µs).
  void addTick(double time, const Eigen::Ref<const Eigen::VectorXd>& q,
               const Eigen::Vector3d& p_world_com, std::optional<double> zmp_margin,
               double tick_us);

  [[nodiscard]] double maxTorqueRatio() const { return max_torque_ratio_; }  // max |τ| / τ_max
  [[nodiscard]] double maxJointLimitViolation() const { return max_limit_violation_; }  // rad
  [[nodiscard]] std::optional<double> minZmpMargin() const { return min_zmp_margin_; }  // m
  // Largest CoM distance from where it stood at criteria.settle_time, m.
  [[nodiscard]] double comDrift() const { return com_drift_; }
  [[nodiscard]] TickTimes tickTimes() const;

 private:
  const model::Model& model_;
  Criteria criteria_;
  double max_torque_ratio_ = 0.0;
  double max_limit_violation_ = 0.0;
  std::optional<double> min_zmp_margin_;
  std::optional<Eigen::Vector3d> p_world_com_settled_;
  double com_drift_ = 0.0;
  std::vector<double> tick_us_;
};

}  // namespace servowalk::app
