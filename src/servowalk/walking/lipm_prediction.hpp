#pragma once

#include <Eigen/Core>

namespace servowalk::walking {

// Prediction matrices of the cart-table (linear inverted pendulum) model with piecewise
// constant CoM jerk over samples of period T (Herdt et al. 2010, §2.1, after Wieber 2006):
// for one axis with state ĉ = (c, ċ, c̈) and jerks X⃛ (N),
//   C = Pps ĉ + Ppu X⃛,  Ċ = Pvs ĉ + Pvu X⃛,  Z = Pzs ĉ + Pzu X⃛   (samples 1..N),
// Z the ZMP c - (h/g) c̈ at CoM height h (m) and gravity g (m/s^2).
struct LipmPrediction {
  Eigen::MatrixXd Pps, Pvs, Pzs;  // N x 3
  Eigen::MatrixXd Ppu, Pvu, Pzu;  // N x N, lower triangular

  LipmPrediction(int horizon, double period, double com_height, double gravity);
};

}  // namespace servowalk::walking
