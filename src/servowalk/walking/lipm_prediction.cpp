#include "servowalk/walking/lipm_prediction.hpp"

namespace servowalk::walking {

LipmPrediction::LipmPrediction(int horizon, double period, double com_height, double gravity)
    : Pps(horizon, 3),
      Pvs(horizon, 3),
      Pzs(horizon, 3),
      Ppu(Eigen::MatrixXd::Zero(horizon, horizon)),
      Pvu(Eigen::MatrixXd::Zero(horizon, horizon)),
      Pzu(Eigen::MatrixXd::Zero(horizon, horizon)) {
  const double T = period;
  const double h_over_g = com_height / gravity;
  for (int i = 1; i <= horizon; ++i) {
    const double t = i * T;
    Pps.row(i - 1) << 1.0, t, t * t / 2.0;
    Pvs.row(i - 1) << 0.0, 1.0, t;
    Pzs.row(i - 1) << 1.0, t, t * t / 2.0 - h_over_g;
    for (int j = 1; j <= i; ++j) {
      const double k = i - j;
      Ppu(i - 1, j - 1) = (1.0 + 3.0 * k + 3.0 * k * k) * T * T * T / 6.0;
      Pvu(i - 1, j - 1) = (1.0 + 2.0 * k) * T * T / 2.0;
      Pzu(i - 1, j - 1) = Ppu(i - 1, j - 1) - T * h_over_g;
    }
  }
}

}  // namespace servowalk::walking
