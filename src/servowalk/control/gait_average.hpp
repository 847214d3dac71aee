#pragma once

#include <Eigen/Core>
#include <vector>

namespace servowalk::control {

// A walking CoM's position without its sway. Over one gait cycle T (two steps) the CoM of a
// walk at a steady velocity v moves as c(t) = c₀ + v t + s(t), its sway s periodic in T. The
// window's mean m(t) = (1/T) ∫ c over [t − T, t] = c₀ + v (t − T/2) + s̄, and
// c(t) − c(t − T) = v T, so p(t) = m(t) + (c(t) − c(t − T)) / 2 = c₀ + v t + s̄: the position
// now, sway removed, without the delay a low-pass filter would put in a feedback loop. The
// window holds the last `samples` positions (x-y, m), one per call; before it is full the
// missing samples count as the first one. Allocates only when built.
class GaitAverage {
 public:
  // `samples`: the gait cycle over the sampling period (at least 1).
  explicit GaitAverage(int samples);

  // Forgets the past: the window is filled with `p`.
  void reset(const Eigen::Vector2d& p);
  // Adds the position sampled now.
  void add(const Eigen::Vector2d& p);
  // The swayless position after the last add (reset's position before any).
  [[nodiscard]] const Eigen::Vector2d& position() const { return position_; }

 private:
  std::vector<Eigen::Vector2d> window_;  // ring buffer; next_ is the oldest sample
  Eigen::Vector2d sum_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d position_ = Eigen::Vector2d::Zero();
  std::size_t next_ = 0;
};

}  // namespace servowalk::control
