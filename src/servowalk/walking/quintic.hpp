#pragma once

namespace servowalk::walking {

// A 5th-order polynomial from (p0, v0, a0) at t = 0 to (p1, v1, a1) at t = T, the boundary
// value problem of a minimum-jerk segment. Re-planning one from the current state to a moved
// goal keeps position, velocity and acceleration continuous.
class Quintic {
 public:
  Quintic() = default;
  Quintic(double p0, double v0, double a0, double p1, double v1, double a1, double T);

  [[nodiscard]] double duration() const { return T_; }
  // Value, first and second derivative at time t, clamped to [0, T].
  [[nodiscard]] double position(double t) const;
  [[nodiscard]] double velocity(double t) const;
  [[nodiscard]] double acceleration(double t) const;

 private:
  double clampTime(double t) const;
  double c_[6] = {0, 0, 0, 0, 0, 0};
  double T_ = 0.0;
};

// Height of a swing foot above its start at phase s in [0, 1]: 64 h s³ (1 - s)³, apex h at
// mid-swing, zero velocity and acceleration at lift-off and touchdown.
[[nodiscard]] double swingHeight(double s, double apex);
[[nodiscard]] double swingHeightRate(double s, double apex);        // d/ds
[[nodiscard]] double swingHeightSecondRate(double s, double apex);  // d²/ds²

}  // namespace servowalk::walking
