#pragma once

#include <Eigen/Core>

namespace servowalk::vision {

using Matrix26d = Eigen::Matrix<double, 2, 6>;

// Interaction matrix of an image point s = (x, y) at depth Z (m) for the camera's spatial
// velocity [v; ω] in its own frame: ṡ = L v_c (Chaumette & Hutchinson 2006, eq. 11).
[[nodiscard]] Matrix26d pointInteractionMatrix(double x, double y, double Z);

// Its time derivative along (ẋ, ẏ, Ż): every entry of L differentiated.
[[nodiscard]] Matrix26d pointInteractionMatrixRate(double x, double y, double Z, double x_dot,
                                                   double y_dot, double Z_dot);

// θu = log(R) (rad): axis times angle, angle in [0, π].
[[nodiscard]] Eigen::Vector3d thetaU(const Eigen::Matrix3d& R);

// L_θu = I - (θ/2)[u]x + (1 - sinc θ / sinc²(θ/2)) [u]x² (Chaumette & Hutchinson 2006, §4),
// such that d(θu)/dt = L_θu ω for R = exp([θu]x) turning at ω expressed in the frame R maps
// into (d R / dt = [ω]x R). Series expansions keep it exact near θ = 0.
[[nodiscard]] Eigen::Matrix3d thetaUInteractionMatrix(const Eigen::Vector3d& theta_u);

// d(L_θu)/dt along d(θu)/dt.
[[nodiscard]] Eigen::Matrix3d thetaUInteractionMatrixRate(const Eigen::Vector3d& theta_u,
                                                          const Eigen::Vector3d& theta_u_dot);

}  // namespace servowalk::vision
