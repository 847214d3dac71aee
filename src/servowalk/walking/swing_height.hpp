#pragma once

#include <Eigen/Core>

namespace servowalk::walking {

// The height of a swing sole above the floor over a swing of duration T (s) with apex h (m).
// Without a landing phase it is 64 h s³ (1 − s)³, s = t / T: at rest at lift-off and at
// touchdown, but descending its last millimetre at a few cm/s, so a real sole a millimetre off
// the plan meets the floor that fast. With one (landing_height > 0), the last landing_height is
// entered at landing_speed and descended at the constant deceleration a_l = v_l² / (2 z_l), so
// that the sole comes to rest on the floor at T: a degree-6 polynomial in σ = t / t_l lifts off
// at rest, passes h at mid-phase and reaches landing_height at t_l = T − 2 landing_height /
// landing_speed with that speed and acceleration a_l, then z = a_l (T − t)² / 2. A sole a
// fraction z of landing_height off the plan then meets the floor at v_l √(z / z_l).
class SwingHeight {
 public:
  SwingHeight() = default;
  // 2 landing_height / landing_speed must be under T / 2 (checked by the caller's settings).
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
  double landing_start_ = 1.0;                   // t_l, s
  double landing_deceleration_ = 0.0;            // a_l, m/s²
  Eigen::Vector4d a_ = Eigen::Vector4d::Zero();  // coefficients of σ³ … σ⁶, m
};

}  // namespace servowalk::walking
