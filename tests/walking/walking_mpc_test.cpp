// The Herdt MPC on the cart-table model it plans for: prediction matrices against exact
// integration, then closed-loop walking of the model itself (the MPC's first jerk applied
// every sample) checked for velocity tracking, ZMP inside the soles and footstep placement.
#include "servowalk/walking/walking_mpc.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <random>

#include "allocation_counter.hpp"
#include "servowalk/walking/step_yaw_planner.hpp"

namespace servowalk::walking {
namespace {

// One sample of piecewise-constant jerk: (c, ċ, c̈) after T.
Eigen::Vector3d integrate(const Eigen::Vector3d& c, double jerk, double T) {
  return {c[0] + c[1] * T + c[2] * T * T / 2 + jerk * T * T * T / 6,
          c[1] + c[2] * T + jerk * T * T / 2, c[2] + jerk * T};
}

TEST(LipmPrediction, MatchesSampleBySampleIntegration) {
  const double T = 0.1;
  const double h = 0.78;
  const double g = 9.81;
  const LipmPrediction P(16, T, h, g);
  std::mt19937 rng(71);
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d c0(gauss(rng), gauss(rng), gauss(rng));
    Eigen::VectorXd jerk(16);
    for (int i = 0; i < 16; ++i) {
      jerk[i] = gauss(rng);
    }
    const Eigen::VectorXd C = P.Pps * c0 + P.Ppu * jerk;
    const Eigen::VectorXd V = P.Pvs * c0 + P.Pvu * jerk;
    const Eigen::VectorXd Z = P.Pzs * c0 + P.Pzu * jerk;
    Eigen::Vector3d c = c0;
    for (int i = 0; i < 16; ++i) {
      c = integrate(c, jerk[i], T);
      EXPECT_NEAR(C[i], c[0], 1e-12);
      EXPECT_NEAR(V[i], c[1], 1e-12);
      EXPECT_NEAR(Z[i], c[0] - h / g * c[2], 1e-12);
    }
  }
}

// The cart-table model walking under the MPC, with the footstep bookkeeping of a walking
// state machine: the support switches to the planned footstep at the end of each step.
class ModelWalk {
 public:
  explicit ModelWalk(const WalkingMpcSettings& settings) : mpc_(settings) {
    input_.support = {Eigen::Vector2d(0.0, -0.09), 0.0, Side::kRight};
    input_.com_y = Eigen::Vector3d(-0.05, 0.0, 0.0);
  }

  // Runs `seconds` at the reference velocity (walking frame), checking every sample.
  void run(double seconds, const Eigen::Vector3d& velocity) {
    const WalkingMpcSettings& s = mpc_.settings();
    const int samples = static_cast<int>(std::lround(seconds / s.period));
    for (int k = 0; k < samples; ++k) {
      input_.velocity = velocity;
      planYaws();
      const bool frozen =
          (s.step_samples - input_.samples_in_step) * s.period <= s.freeze_time + 1e-9;
      input_.frozen_next = frozen ? &next_ : nullptr;
      ASSERT_EQ(mpc_.solve(input_), qp::Status::kOptimal) << "t " << time_;
      next_ = mpc_.footstep(0);
      advance();
    }
  }

  double time() const { return time_; }
  Eigen::Vector2d com() const { return {input_.com_x[0], input_.com_y[0]}; }
  double heading() const { return input_.heading; }
  const std::vector<Footstep>& steps() const { return steps_; }
  double worstZmpExcess() const { return worst_zmp_excess_; }
  WalkingMpc& mpc() { return mpc_; }
  WalkingMpcInput& input() { return input_; }

 private:
  void planYaws() {
    const WalkingMpcSettings& s = mpc_.settings();
    const double to_touchdown = (s.step_samples - input_.samples_in_step) * s.period;
    input_.step_yaws = planStepYaws(input_.heading, input_.velocity.z(), input_.support.yaw,
                                    to_touchdown, s.step_samples * s.period, 0.4);
  }

  void advance() {
    const WalkingMpcSettings& s = mpc_.settings();
    input_.com_x = integrate(input_.com_x, mpc_.jerkX()[0], s.period);
    input_.com_y = integrate(input_.com_y, mpc_.jerkY()[0], s.period);
    input_.heading += input_.velocity.z() * s.period;
    time_ += s.period;
    if (++input_.samples_in_step == s.step_samples) {
      input_.support = next_;
      input_.samples_in_step = 0;
      steps_.push_back(next_);
    }
    checkZmp();
  }

  // The model's ZMP now must lie in the sole supporting it (shrunk by the margins).
  void checkZmp() {
    const WalkingMpcSettings& s = mpc_.settings();
    const double h_over_g = s.com_height / s.gravity;
    const Eigen::Vector2d z(input_.com_x[0] - h_over_g * input_.com_x[2],
                            input_.com_y[0] - h_over_g * input_.com_y[2]);
    const Footstep& foot =
        input_.samples_in_step == 0 && !steps_.empty() ? steps_.back() : input_.support;
    const Eigen::Vector2d local = Eigen::Rotation2Dd(-foot.yaw) * (z - foot.position);
    const double excess = std::max(std::abs(local.x()) - (s.foot_length / 2 - s.zmp_margin_x),
                                   std::abs(local.y()) - (s.foot_width / 2 - s.zmp_margin_y));
    worst_zmp_excess_ = std::max(worst_zmp_excess_, excess);
  }

  WalkingMpc mpc_;
  WalkingMpcInput input_;
  Footstep next_;
  std::vector<Footstep> steps_;
  double time_ = 0.0;
  double worst_zmp_excess_ = -1.0;
};

TEST(WalkingMpc, WalksForwardAtTheReferenceVelocity) {
  ModelWalk walk({});
  walk.run(4.0, {0.2, 0.0, 0.0});
  const Eigen::Vector2d start = walk.com();
  walk.run(6.0, {0.2, 0.0, 0.0});
  const Eigen::Vector2d mean_velocity = (walk.com() - start) / 6.0;
  EXPECT_NEAR(mean_velocity.x(), 0.2, 0.02);
  EXPECT_NEAR(mean_velocity.y(), 0.0, 0.01);
  EXPECT_LE(walk.worstZmpExcess(), 1e-6);
  // Feet alternate and keep apart laterally; each step advances by about v times the step time.
  const std::vector<Footstep>& steps = walk.steps();
  ASSERT_GE(steps.size(), 10U);
  for (std::size_t k = 1; k < steps.size(); ++k) {
    EXPECT_NE(steps[k].side, steps[k - 1].side);
    EXPECT_GE(std::abs(steps[k].position.y() - steps[k - 1].position.y()), 0.16 - 1e-6);
  }
  const double stride = steps.back().position.x() - steps[steps.size() - 3].position.x();
  EXPECT_NEAR(stride, 2 * 0.2 * 0.8, 0.04);
}

TEST(WalkingMpc, TurnsInPlaceAtTheReferenceRate) {
  ModelWalk walk({});
  walk.run(1.6, {0.0, 0.0, 0.3});
  const double yaw0 = walk.steps().back().yaw;
  const double t0 = walk.time();
  walk.run(6.4, {0.0, 0.0, 0.3});
  const double rate = (walk.steps().back().yaw - yaw0) / (walk.time() - t0);
  EXPECT_NEAR(rate, 0.3, 0.03);
  EXPECT_LE(walk.worstZmpExcess(), 1e-6);
}

TEST(WalkingMpc, WalksSidewaysBackwardAndWhileTurning) {
  for (const Eigen::Vector3d& velocity :
       {Eigen::Vector3d(0.0, 0.1, 0.0), Eigen::Vector3d(-0.1, 0.0, 0.0),
        Eigen::Vector3d(0.15, 0.0, 0.2)}) {
    ModelWalk walk({});
    walk.run(8.0, velocity);
    EXPECT_LE(walk.worstZmpExcess(), 1e-6) << velocity.transpose();
  }
}

// Sideways at 0.1 m/s: Herdt et al. 2010's cost, tracking the velocity at every sample, avoids
// the CoM sway that wide sideways steps need and walks at a third of the reference; the
// lateral step term (lateral_step_weight 300, the shipped walks') within 10 %, the ZMP inside.
TEST(WalkingMpc, LateralStepTermWalksSidewaysAtTheReference) {
  std::array<double, 2> mean_vy{};
  for (const int term : {0, 1}) {
    WalkingMpcSettings settings;
    settings.lateral_step_weight = term == 1 ? 300.0 : 0.0;
    ModelWalk walk(settings);
    walk.run(3.2, {0.0, 0.1, 0.0});
    const double y0 = walk.com().y();
    walk.run(6.4, {0.0, 0.1, 0.0});  // eight steps
    mean_vy[term] = (walk.com().y() - y0) / 6.4;
    EXPECT_LE(walk.worstZmpExcess(), 1e-6) << "term " << term;
  }
  EXPECT_LT(mean_vy[0], 0.05);
  EXPECT_NEAR(mean_vy[1], 0.1, 0.01);
}

// With the term dominant, the next two steps land at its targets: from the right support, the
// left foot at feet_distance + 2 vy T_step to the left, the right one at feet_distance from it.
TEST(WalkingMpc, DominantLateralStepTermPlacesTheStepsAtItsTargets) {
  WalkingMpcSettings settings;
  settings.lateral_step_weight = 1e4;
  ModelWalk walk(settings);
  WalkingMpcInput input = walk.input();
  input.velocity = {0.0, 0.05, 0.0};
  ASSERT_EQ(walk.mpc().solve(input), qp::Status::kOptimal);
  const double vy_step = 0.05 * 0.8;
  const double tolerance = 1e-4;  // m: the other terms (β = 1e-6 on the steps) against δ = 1e4
  EXPECT_NEAR(walk.mpc().footstep(0).position.y() - input.support.position.y(),
              settings.feet_distance + 2.0 * vy_step, tolerance);
  EXPECT_NEAR(walk.mpc().footstep(1).position.y() - walk.mpc().footstep(0).position.y(),
              -settings.feet_distance, tolerance);
}

// The term only acts while the reference moves sideways: a forward walk plans the same steps.
TEST(WalkingMpc, LateralStepTermLeavesForwardWalkingAlone) {
  WalkingMpcSettings with_term;
  with_term.lateral_step_weight = 300.0;
  ModelWalk plain({});
  ModelWalk walk(with_term);
  plain.run(4.0, {0.2, 0.0, 0.1});
  walk.run(4.0, {0.2, 0.0, 0.1});
  ASSERT_EQ(plain.steps().size(), walk.steps().size());
  for (std::size_t k = 0; k < walk.steps().size(); ++k) {
    EXPECT_EQ(plain.steps()[k].position, walk.steps()[k].position) << "step " << k;
  }
}

TEST(WalkingMpc, FrozenFootstepDoesNotMove) {
  ModelWalk walk({});
  walk.run(2.0, {0.2, 0.0, 0.0});
  WalkingMpcInput input = walk.input();
  input.samples_in_step = walk.mpc().settings().step_samples - 1;
  const Footstep frozen{Eigen::Vector2d(0.55, 0.1), 0.0, other(input.support.side)};
  input.frozen_next = &frozen;
  input.velocity = {-0.3, 0.0, 0.0};  // a sudden change of mind
  ASSERT_EQ(walk.mpc().solve(input), qp::Status::kOptimal);
  EXPECT_NEAR((walk.mpc().footstep(0).position - frozen.position).norm(), 0.0, 1e-12);
}

TEST(WalkingMpc, SolveDoesNotAllocate) {
  ModelWalk walk({});
  walk.run(1.0, {0.2, 0.0, 0.1});
  const testing::AllocationCounter counter;
  const qp::Status status = walk.mpc().solve(walk.input());
  EXPECT_EQ(counter.count(), 0U);
  EXPECT_EQ(status, qp::Status::kOptimal);
}

}  // namespace
}  // namespace servowalk::walking
