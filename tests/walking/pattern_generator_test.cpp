// The walking state machine on the cart-table model it plans: start, walk, stop, with the
// ZMP implied by its CoM reference checked against the feet actually in contact.
#include "servowalk/walking/pattern_generator.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace servowalk::walking {
namespace {

constexpr double kDt = 0.005;

class PatternRun {
 public:
  explicit PatternRun(const PatternSettings& settings = {})
      : settings_(settings),
        generator_(settings_, {Eigen::Vector2d(0.0, 0.09), 0.0, Side::kLeft},
                   {Eigen::Vector2d(0.0, -0.09), 0.0, Side::kRight},
                   Eigen::Vector3d(0.0, 0.0, 0.78)) {}

  void run(double seconds, const Eigen::Vector3d& velocity) {
    generator_.setVelocity(velocity);
    const int ticks = static_cast<int>(std::lround(seconds / kDt));
    for (int k = 0; k < ticks; ++k) {
      ASSERT_EQ(generator_.tick(kDt), qp::Status::kOptimal) << "t " << time_;
      time_ += kDt;
      check();
    }
  }

  WalkingPatternGenerator& generator() { return generator_; }
  double worstZmpExcess() const { return worst_zmp_excess_; }
  double maxSwingHeight() const { return max_swing_height_; }
  int liftOffs() const { return lift_offs_; }

 private:
  // Signed distance (m) by which the ZMP leaves the soles in contact (negative inside).
  void check() {
    const WalkingReferences& r = generator_.references();
    const double h_over_g = settings_.mpc.com_height / settings_.mpc.gravity;
    const Eigen::Vector2d zmp = r.com_position.head<2>() - h_over_g * r.com_acceleration.head<2>();
    Eigen::Vector2d lower = Eigen::Vector2d::Constant(1e9);
    Eigen::Vector2d upper = Eigen::Vector2d::Constant(-1e9);
    double excess = 1e9;
    int contacts = 0;
    for (int side = 0; side < 2; ++side) {
      const FootReference& foot = r.feet[side];
      if (!foot.in_contact) {
        max_swing_height_ = std::max(max_swing_height_, foot.position.z());
        EXPECT_GE(foot.position.z(), -1e-12);
        continue;
      }
      EXPECT_EQ(foot.position.z(), 0.0);
      ++contacts;
      const Eigen::Vector2d local = Eigen::Rotation2Dd(-foot.yaw) * (zmp - foot.position.head<2>());
      excess = std::min(excess, std::max(std::abs(local.x()) - settings_.mpc.foot_length / 2,
                                         std::abs(local.y()) - settings_.mpc.foot_width / 2));
      lower = lower.cwiseMin(foot.position.head<2>());
      upper = upper.cwiseMax(foot.position.head<2>());
    }
    if (contacts == 2) {  // double support: within the box spanning both (straight) soles
      const Eigen::Vector2d half(settings_.mpc.foot_length / 2, settings_.mpc.foot_width / 2);
      excess = std::max((lower - half - zmp).maxCoeff(), (zmp - upper - half).maxCoeff());
    }
    if (contacts < previous_contacts_) {
      ++lift_offs_;
    }
    previous_contacts_ = contacts;
    ASSERT_GE(contacts, 1) << "t " << time_;
    worst_zmp_excess_ = std::max(worst_zmp_excess_, excess);
  }

  PatternSettings settings_;
  WalkingPatternGenerator generator_;
  double time_ = 0.0;
  double worst_zmp_excess_ = -1.0;
  double max_swing_height_ = 0.0;
  int previous_contacts_ = 2;
  int lift_offs_ = 0;
};

TEST(WalkingPatternGenerator, StandsUntilTheReferenceLeavesZero) {
  PatternRun run;
  run.run(1.0, Eigen::Vector3d::Zero());
  EXPECT_EQ(run.generator().phase(), WalkingPatternGenerator::Phase::kStanding);
  EXPECT_EQ(run.liftOffs(), 0);
}

TEST(WalkingPatternGenerator, StartsWalksAndStopsCentredBetweenTheFeet) {
  PatternRun run;
  run.run(10.0, {0.2, 0.0, 0.0});
  EXPECT_EQ(run.generator().phase(), WalkingPatternGenerator::Phase::kWalking);
  EXPECT_GE(run.generator().steps(), 10);
  run.run(5.0, Eigen::Vector3d::Zero());
  EXPECT_EQ(run.generator().phase(), WalkingPatternGenerator::Phase::kStanding);
  const WalkingReferences& r = run.generator().references();
  const Eigen::Vector2d centre = 0.5 * (r.feet[0].position + r.feet[1].position).head<2>();
  EXPECT_LT((r.com_position.head<2>() - centre).norm(), 0.01);
  EXPECT_LT(r.com_velocity.norm(), 1e-9);
  EXPECT_GT(centre.x(), 1.5);  // it went somewhere
  EXPECT_LE(run.worstZmpExcess(), 0.0);
  EXPECT_NEAR(run.maxSwingHeight(), 0.05, 1e-3);
  EXPECT_EQ(run.liftOffs(), run.generator().steps());
}

TEST(WalkingPatternGenerator, TurnsAndWalksSideways) {
  for (const Eigen::Vector3d& velocity :
       {Eigen::Vector3d(0.0, 0.0, 0.3), Eigen::Vector3d(0.0, -0.1, 0.0),
        Eigen::Vector3d(0.15, 0.0, 0.2)}) {
    PatternRun run;
    run.run(6.0, velocity);
    EXPECT_LE(run.worstZmpExcess(), 0.0) << velocity.transpose();
    run.run(4.0, Eigen::Vector3d::Zero());
    EXPECT_EQ(run.generator().phase(), WalkingPatternGenerator::Phase::kStanding)
        << velocity.transpose();
  }
}

// Sideways at 0.1 m/s: tracking every sample's velocity (Herdt et al. 2010) trades the mean
// velocity against the CoM's sway within each step and plans 0.030 m/s; tracking the mean over
// a step (velocity_window = step_samples) plans 0.081 m/s, near
// the reachable region's limit (0.14 m of stride per two 0.8 s steps, 0.0875 m/s), the ZMP
// still inside the soles.
TEST(WalkingPatternGenerator, StepAveragedVelocityWalksSidewaysCloserToTheReference) {
  std::array<double, 2> planned{};
  for (const int window : {1, 8}) {
    PatternSettings settings;
    settings.mpc.velocity_window = window;
    PatternRun run(settings);
    run.run(2.8, {0.0, 0.1, 0.0});
    const double y0 = run.generator().references().com_position.y();
    run.run(3.2, {0.0, 0.1, 0.0});  // four steps
    planned[window == 1 ? 0 : 1] = (run.generator().references().com_position.y() - y0) / 3.2;
    EXPECT_LE(run.worstZmpExcess(), 0.0) << "window " << window;
  }
  EXPECT_LT(planned[0], 0.05);
  EXPECT_GT(planned[1], 0.07);
  EXPECT_LT(planned[1], 0.0875);
}

// The swing feet's references are smooth across the MPC samples where they are re-planned:
// their second differences stay at the quintics' accelerations (a few m/s^2 for a 0.32 m swing
// in 0.7 s). Re-planning from the previous tick's reference instead of the current state
// stepped the foot back by one tick's motion at every sample (30-200 m/s^2 here).
TEST(WalkingPatternGenerator, SwingFeetStayContinuousAcrossReplanning) {
  PatternSettings settings;
  WalkingPatternGenerator generator(settings, {Eigen::Vector2d(0.0, 0.09), 0.0, Side::kLeft},
                                    {Eigen::Vector2d(0.0, -0.09), 0.0, Side::kRight},
                                    Eigen::Vector3d(0.0, 0.0, 0.78));
  generator.setVelocity({0.2, 0.0, 0.1});
  std::array<Eigen::Vector3d, 2> previous, before;
  double worst = 0.0;
  for (int k = 0; k < 1200; ++k) {
    ASSERT_EQ(generator.tick(kDt), qp::Status::kOptimal);
    for (int side = 0; side < 2; ++side) {
      const Eigen::Vector3d p = generator.references().feet[side].position;
      if (k >= 2) {
        worst = std::max(worst, ((p - 2.0 * previous[side] + before[side]) / (kDt * kDt)).norm());
      }
      before[side] = previous[side];
      previous[side] = p;
    }
  }
  EXPECT_GT(generator.steps(), 5);
  EXPECT_LT(worst, 15.0);
}

}  // namespace
}  // namespace servowalk::walking
