#pragma once

#include <array>
#include <vector>

#include "servowalk/qp/dual_active_set_solver.hpp"
#include "servowalk/walking/footstep.hpp"
#include "servowalk/walking/lipm_prediction.hpp"

namespace servowalk::walking {

// Settings of the walking MPC; defaults for an HRP-4-class robot (its sole and walking CoM
// height).
struct WalkingMpcSettings {
  int horizon = 16;          // N samples
  double period = 0.1;       // T, s
  double com_height = 0.78;  // h, m
  double gravity = 9.81;     // m/s^2
  int step_samples = 8;      // a step lasts step_samples T (0.7 s single + 0.1 s double support)
  double velocity_weight = 1.0;  // α
  // Samples over which the tracked CoM velocity is averaged: 1 tracks every sample's velocity
  // (Herdt et al. 2010's cost); step_samples tracks the mean velocity over the last step (our
  // variant: a moving average of the velocity rows), which lets the CoM sway within a step.
  int velocity_window = 1;
  double zmp_weight = 1e-6;   // β (ZMP centring on the footsteps)
  double jerk_weight = 1e-5;  // γ
  // δ, a term on the footsteps while the reference moves sideways (ours; 0 is Herdt et al.
  // 2010's cost, whose per-sample velocity tracking penalises the CoM sway that wide sideways
  // steps need, so that alone it plans a small fraction of a sideways reference): each step's
  // lateral displacement from the foot before it toward vy times the step time, at
  // feet_distance (m, the nearest lateral distance of the sole centres) from it.
  double lateral_step_weight = 0.0;
  double feet_distance = 0.16;
  double foot_length = 0.224;  // m, sole along the foot's x
  double foot_width = 0.13;    // m
  double zmp_margin_x = 0.02;  // m, security margin inside the sole
  double zmp_margin_y = 0.02;  // m
  // Reachable region of the next sole centre in the support foot's frame, for a left foot
  // placed from a right support (mirrored in y for a right foot): a convex pentagon, vertices
  // counter-clockwise (m).
  std::array<Eigen::Vector2d, 5> reachable = {
      Eigen::Vector2d(-0.20, 0.16), Eigen::Vector2d(0.25, 0.16), Eigen::Vector2d(0.25, 0.26),
      Eigen::Vector2d(0.05, 0.32), Eigen::Vector2d(-0.20, 0.28)};
  double freeze_time = 0.2;  // s: the next footstep no longer moves this close to touchdown
};

// The state the MPC starts from at a sample instant.
struct WalkingMpcInput {
  Eigen::Vector3d com_x = Eigen::Vector3d::Zero();  // (c, ċ, c̈) along world x
  Eigen::Vector3d com_y = Eigen::Vector3d::Zero();  // along world y
  Footstep support;                                 // the current support foot
  int samples_in_step = 0;  // samples elapsed in the current step, 0 .. step_samples - 1
  double heading = 0.0;     // yaw of the walking frame now, rad
  // Reference velocity in the walking frame: vx, vy (m/s) and yaw rate (rad/s).
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  std::array<double, 2> step_yaws = {0.0, 0.0};  // yaws of the next two footsteps (planned first)
  // Starting or ending in double support: the current support is the rectangle spanning
  // both soles (support.position its centre, support.yaw its yaw, support_half_size its
  // half-extents in m, margins included), and the next footstep is the standing foot that
  // becomes the first support, so it must be frozen and has no reachability constraint.
  bool double_support = false;
  Eigen::Vector2d support_half_size = Eigen::Vector2d::Zero();
  const Footstep* frozen_next = nullptr;  // the next footstep, when it is frozen
};

// The linear MPC of Herdt et al. 2010 ("Online walking motion generation with automatic
// footstep placement"): CoM jerks over N samples and the positions of the next two
// footsteps, minimising velocity tracking, ZMP centring and jerk under ZMP-in-sole and
// footstep-reachability constraints. Variables [X⃛x (N); Fx (2); X⃛y (N); Fy (2)]. Sized once;
// solve() does not allocate.
class WalkingMpc {
 public:
  explicit WalkingMpc(const WalkingMpcSettings& settings);

  qp::Status solve(const WalkingMpcInput& input);

  [[nodiscard]] const WalkingMpcSettings& settings() const { return settings_; }
  [[nodiscard]] const LipmPrediction& prediction() const { return prediction_; }
  // The solution: jerks (N) per axis and the next two footsteps.
  [[nodiscard]] Eigen::Ref<const Eigen::VectorXd> jerkX() const;
  [[nodiscard]] Eigen::Ref<const Eigen::VectorXd> jerkY() const;
  [[nodiscard]] Footstep footstep(int k) const;  // k = 0: the next step, 1: the one after
  // The index (0 current support, 1 next, 2 after) of the foot supporting sample i (1..N).
  [[nodiscard]] int supportIndex(const WalkingMpcInput& input, int sample) const;
  [[nodiscard]] const qp::Result& result() const { return solver_.result(); }

 private:
  void buildCost(const WalkingMpcInput& input);
  void addLateralStepTerm(const WalkingMpcInput& input);
  void buildZmpConstraints(const WalkingMpcInput& input);
  void buildReachability(const WalkingMpcInput& input);
  void buildBounds(const WalkingMpcInput& input);

  WalkingMpcSettings settings_;
  LipmPrediction prediction_;
  int n_;  // horizon
  // The velocity term's rows: W Pvu and W Pvs, W the moving average over velocity_window
  // (applied to the reference too).
  Eigen::MatrixXd W_;
  Eigen::MatrixXd Pvu_tracked_;
  Eigen::MatrixXd Pvs_tracked_;
  qp::Problem problem_;
  qp::DualActiveSetSolver solver_;
  Eigen::MatrixXd U_;          // N x 2 selection: sample on footstep k
  Eigen::VectorXd U_current_;  // N: sample on the current support foot
  Eigen::VectorXd ref_x_;      // N, reference velocity in the world
  Eigen::VectorXd ref_y_;
  Eigen::MatrixXd A_;  // N x (N + 2) scratch
  Eigen::VectorXd b_;  // N scratch
  std::array<Side, 2> sides_{Side::kLeft, Side::kRight};
  std::array<double, 2> yaws_{0.0, 0.0};
};

}  // namespace servowalk::walking
