#include "servowalk/app/run_metrics.hpp"

#include <algorithm>
#include <cmath>

namespace servowalk::app {

RunMetrics::RunMetrics(const model::Model& model, const Criteria& criteria, int expected_ticks)
    : model_(model), criteria_(criteria) {
  tick_us_.reserve(expected_ticks);
}

void RunMetrics::addTorqueRatio(double torque_ratio) {
  max_torque_ratio_ = std::max(max_torque_ratio_, torque_ratio);
}

void RunMetrics::addTick(double time, const Eigen::Ref<const Eigen::VectorXd>& q,
                         const Eigen::Vector3d& p_world_com, std::optional<double> zmp_margin,
                         double tick_us) {
  const auto joints = q.tail(model_.njoints());
  const double violation =
      std::max((model_.q_lower - joints).maxCoeff(), (joints - model_.q_upper).maxCoeff());
  max_limit_violation_ = std::max(max_limit_violation_, violation);
  if (zmp_margin) {
    min_zmp_margin_ = std::min(min_zmp_margin_.value_or(*zmp_margin), *zmp_margin);
  }
  if (time >= criteria_.settle_time - 1e-9) {
    if (!p_world_com_settled_) {
      p_world_com_settled_ = p_world_com;
    }
    com_drift_ = std::max(com_drift_, (p_world_com - *p_world_com_settled_).norm());
  }
  if (tick_us_.size() < tick_us_.capacity()) {
    tick_us_.push_back(tick_us);
  }
}

TickTimes RunMetrics::tickTimes() const {
  if (tick_us_.empty()) {
    return {};
  }
  std::vector<double> sorted = tick_us_;
  std::sort(sorted.begin(), sorted.end());
  const auto at = [&](double share) {
    return sorted[static_cast<std::size_t>(std::floor(share * (sorted.size() - 1)))];
  };
  return {at(0.5), at(0.99), sorted.back()};
}

}  // namespace servowalk::app
