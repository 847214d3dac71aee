#include "servowalk/control/gait_average.hpp"

#include <algorithm>

namespace servowalk::control {

GaitAverage::GaitAverage(int samples)
    : window_(static_cast<std::size_t>(std::max(samples, 1)), Eigen::Vector2d::Zero()) {}

void GaitAverage::reset(const Eigen::Vector2d& p) {
  std::fill(window_.begin(), window_.end(), p);
  sum_ = static_cast<double>(window_.size()) * p;
  position_ = p;
  next_ = 0;
}

void GaitAverage::add(const Eigen::Vector2d& p) {
  // The sample leaving the window is c(t − T) for the window (t − T, t] of the new one.
  const Eigen::Vector2d oldest = window_[next_];
  sum_ += p - oldest;
  window_[next_] = p;
  next_ = (next_ + 1) % window_.size();
  position_ = sum_ / static_cast<double>(window_.size()) + 0.5 * (p - oldest);
}

}  // namespace servowalk::control
