#pragma once

#include <Eigen/Core>

namespace servowalk::walking {

// The height of a swing sole above the floor over a swing of duration T (s) with apex h (m).
// Without a landing phase it is 64 h s³ (1 − s)³, s = t / T: at rest at lift-off and at
// touchdown, but descending its last millimetre at a few cm/s, so a real sole a millimetre off
// the plan meets the floor that fast. With one (landing_height > 0), the last landing_height is
// descended at the constant landing_speed: a degree-6 polynomial in σ = t / t_l lifts off at
// rest, passes h at mid-phase and reaches landing_height at t_l = T − landing_height /
// landing_speed with that speed and no acceleration, then the sole descends linearly to the
// floor at T.
class SwingHeight {
 public:
  SwingHeight() = default;
  // landing_height / landing_speed must be under T / 2 (checked by the caller's settings).
  SwingHeight(double apex, double duration, double landing_height, double landing_speed);

  // Height (m), vertical velocity (m/s) and acceleration (m/s²) at t (s) into the swing,
  // clamped to [0, T].
  [[nodiscard]] double position(double t) const;
  [[nodiscard]] double velocity(double t) const;
  [[nodiscard]] double acceleration(double t) const;

 private:
  [[nodiscard]] bool landing() const { return landing_height_ > 0.0; }
  [[nodiscard]] double clamp(double t) const;

  double apex_ = 0.0;
  double duration_ = 1.0;
  double landing_height_ = 0.0;
  double landing_speed_ = 0.0;
  double landing_start_ = 1.0;                   // t_l, s
  Eigen::Vector4d a_ = Eigen::Vector4d::Zero();  // coefficients of σ³ … σ⁶, m
};

}  // namespace servowalk::walking
