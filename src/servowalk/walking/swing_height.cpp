#include "servowalk/walking/swing_height.hpp"

#include <Eigen/LU>
#include <algorithm>

#include "servowalk/walking/quintic.hpp"

namespace servowalk::walking {

SwingHeight::SwingHeight(double apex, double duration, double landing_height, double landing_speed)
    : apex_(apex), duration_(duration), landing_height_(landing_height) {
  if (!landing()) {
    return;
  }
  landing_start_ = duration - 2.0 * landing_height / landing_speed;
  landing_deceleration_ = landing_speed * landing_speed / (2.0 * landing_height);
  // p(σ) = Σ a_k σ^(k+3): p(1) = z_l, p'(1) = −v_l t_l, p''(1) = a_l t_l², p(1/2) = h.
  Eigen::Matrix4d M;
  M << 1, 1, 1, 1,    //
      3, 4, 5, 6,     //
      6, 12, 20, 30,  //
      1.0 / 8, 1.0 / 16, 1.0 / 32, 1.0 / 64;
  const Eigen::Vector4d b(landing_height, -landing_speed * landing_start_,
                          landing_deceleration_ * landing_start_ * landing_start_, apex);
  a_ = M.partialPivLu().solve(b);
}

double SwingHeight::clamp(double t) const {
  return std::clamp(t, 0.0, duration_);
}

double SwingHeight::position(double t) const {
  t = clamp(t);
  if (!landing()) {
    return swingHeight(t / duration_, apex_);
  }
  if (t >= landing_start_) {
    const double to_rest = duration_ - t;
    return 0.5 * landing_deceleration_ * to_rest * to_rest;
  }
  const double s = t / landing_start_;
  return s * s * s * (a_[0] + s * (a_[1] + s * (a_[2] + s * a_[3])));
}

double SwingHeight::velocity(double t) const {
  t = clamp(t);
  if (!landing()) {
    return swingHeightRate(t / duration_, apex_) / duration_;
  }
  if (t >= landing_start_) {
    return -landing_deceleration_ * (duration_ - t);
  }
  const double s = t / landing_start_;
  return s * s * (3 * a_[0] + s * (4 * a_[1] + s * (5 * a_[2] + s * 6 * a_[3]))) / landing_start_;
}

double SwingHeight::acceleration(double t) const {
  t = clamp(t);
  if (!landing()) {
    return swingHeightSecondRate(t / duration_, apex_) / (duration_ * duration_);
  }
  if (t >= landing_start_) {
    return landing_deceleration_;
  }
  const double s = t / landing_start_;
  return s * (6 * a_[0] + s * (12 * a_[1] + s * (20 * a_[2] + s * 30 * a_[3]))) /
         (landing_start_ * landing_start_);
}

}  // namespace servowalk::walking
