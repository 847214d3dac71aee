#include "servowalk/walking/quintic.hpp"

#include <algorithm>

namespace servowalk::walking {

Quintic::Quintic(double p0, double v0, double a0, double p1, double v1, double a1, double T)
    : T_(T) {
  // p(t) = Σ c_k t^k with c0..c2 from the start and c3..c5 from the end conditions.
  const double T2 = T * T;
  const double T3 = T2 * T;
  const double h = p1 - p0;
  c_[0] = p0;
  c_[1] = v0;
  c_[2] = a0 / 2.0;
  c_[3] = (20.0 * h - (8.0 * v1 + 12.0 * v0) * T - (3.0 * a0 - a1) * T2) / (2.0 * T3);
  c_[4] = (-30.0 * h + (14.0 * v1 + 16.0 * v0) * T + (3.0 * a0 - 2.0 * a1) * T2) / (2.0 * T3 * T);
  c_[5] = (12.0 * h - 6.0 * (v1 + v0) * T + (a1 - a0) * T2) / (2.0 * T3 * T2);
}

double Quintic::clampTime(double t) const {
  return std::clamp(t, 0.0, T_);
}

double Quintic::position(double t) const {
  t = clampTime(t);
  return c_[0] + t * (c_[1] + t * (c_[2] + t * (c_[3] + t * (c_[4] + t * c_[5]))));
}

double Quintic::velocity(double t) const {
  t = clampTime(t);
  return c_[1] + t * (2 * c_[2] + t * (3 * c_[3] + t * (4 * c_[4] + t * 5 * c_[5])));
}

double Quintic::acceleration(double t) const {
  t = clampTime(t);
  return 2 * c_[2] + t * (6 * c_[3] + t * (12 * c_[4] + t * 20 * c_[5]));
}

double swingHeight(double s, double apex) {
  const double u = s * (1.0 - s);
  return 64.0 * apex * u * u * u;
}

double swingHeightRate(double s, double apex) {
  const double u = s * (1.0 - s);
  return 192.0 * apex * u * u * (1.0 - 2.0 * s);
}

double swingHeightSecondRate(double s, double apex) {
  const double u = s * (1.0 - s);
  const double du = 1.0 - 2.0 * s;
  return 192.0 * apex * (2.0 * u * du * du - 2.0 * u * u);
}

}  // namespace servowalk::walking
