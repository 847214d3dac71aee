// The coupling's state machine inside the whole controller, in closed loop on the controller's
// own integrated state with a synthetic 30 Hz camera (no simulator): when it walks and stops,
// how fast its velocity reference may change, how it searches, what a lost target does.
#include "servowalk/control/coupling_supervisor.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "closed_loop.hpp"
#include "servowalk/model/frames.hpp"

namespace servowalk::control {
namespace {

using testing::ClosedLoop;
using testing::hrp4like;
using testing::missionSettings;
using testing::targetFacingTheOrigin;

// scenarios/mission.yaml's target: 2 m away, 24° to the right, at hand height.
const model::SE3 kMissionTarget = targetFacingTheOrigin({1.8, -0.8, 0.95});
const auto kNeverHidden = [](double) { return false; };

// The hand's PBVS error on the controller's model (m): its translation part.
double handError(VisualWalkingController& controller) {
  return controller.visualServo()->hand().error().head<3>().norm();
}

// The decision walks only after the errors left the start zone and stops only once both are
// inside the stop zone; the walk then stands, the hand task takes over and reaches.
TEST(CouplingSupervisor, WalksOutOfTheStartZoneAndStopsInsideTheStopZone) {
  const VisualWalkingSettings settings = missionSettings();
  const coupling::CouplingSettings& law = settings.coupling->law;
  ClosedLoop loop(hrp4like(), settings);
  const CouplingSupervisor& coupling = *loop.controller().coupling();
  bool was_walking = false;
  int starts = 0;
  int stops = 0;
  double walked = 0.0;  // s of ticks that asked to walk
  loop.runUntil(25.0, kMissionTarget, kNeverHidden, [&](double t) {
    walked += t > 0.0 && coupling.walking() ? loop.dt() : 0.0;
    const coupling::VisualErrors& e = coupling.errors();
    if (coupling.walking() && !was_walking) {
      ++starts;
      EXPECT_TRUE(std::abs(e.t_x) > law.start_t_x || std::abs(e.theta_gaze) > law.start_theta)
          << "t = " << t;
    }
    if (!coupling.walking() && was_walking) {
      ++stops;
      EXPECT_TRUE(std::abs(e.t_x) < law.stop_t_x && std::abs(e.theta_gaze) < law.stop_theta)
          << "t = " << t;
    }
    // The hand servoes only while the walk stands and the decision is to stand.
    if (loop.controller().visualServo()->handEnabled()) {
      EXPECT_EQ(loop.controller().walking()->generator().phase(),
                walking::WalkingPatternGenerator::Phase::kStanding)
          << "t = " << t;
    }
    was_walking = coupling.walking();
  });
  ASSERT_TRUE(loop.healthy());
  EXPECT_GE(starts, 1);
  EXPECT_EQ(starts, stops);
  EXPECT_FALSE(coupling.walking());
  EXPECT_GE(loop.controller().walking()->generator().steps(), 8);  // 2 m in steps of < 0.2 m
  EXPECT_TRUE(loop.controller().visualServo()->handEnabled());
  EXPECT_LT(handError(loop.controller()), 0.01);
  EXPECT_NEAR(coupling.walkingTime(), walked, 1e-9);
  EXPECT_GT(walked, 5.0);
  EXPECT_DOUBLE_EQ(coupling.searchTurn(), 0.0);
}

// A target within reach from the start: the robot never walks and the hand reaches standing.
TEST(CouplingSupervisor, ATargetWithinReachNeedsNoStep) {
  ClosedLoop loop(hrp4like(), missionSettings());
  const CouplingSupervisor& coupling = *loop.controller().coupling();
  loop.runUntil(6.0, targetFacingTheOrigin({0.45, 0.0, 1.05}), kNeverHidden,
                [&](double t) { EXPECT_FALSE(coupling.walking()) << "t = " << t; });
  ASSERT_TRUE(loop.healthy());
  EXPECT_EQ(loop.controller().walking()->generator().steps(), 0);
  EXPECT_TRUE(loop.controller().visualServo()->handEnabled());
  EXPECT_LT(handError(loop.controller()), 0.01);
}

// The velocity reference sent to the walk changes by at most the rate limits per tick, while
// the law's own output jumps when walking starts and stops.
TEST(CouplingSupervisor, TheWalksVelocityReferenceIsRateLimited) {
  const VisualWalkingSettings settings = missionSettings();
  ClosedLoop loop(hrp4like(), settings);
  const CouplingSupervisor& coupling = *loop.controller().coupling();
  const double dv = settings.coupling->max_acceleration * loop.dt();
  const double dw = settings.coupling->max_yaw_acceleration * loop.dt();
  Eigen::Vector3d previous = Eigen::Vector3d::Zero();
  double largest_jump = 0.0;
  double previous_requested = 0.0;
  loop.runUntil(12.0, kMissionTarget, kNeverHidden, [&](double t) {
    const Eigen::Vector3d& now = coupling.commanded();
    EXPECT_LE(std::abs(now.x() - previous.x()), dv + 1e-12) << "t = " << t;
    EXPECT_LE(std::abs(now.y() - previous.y()), dv + 1e-12) << "t = " << t;
    EXPECT_LE(std::abs(now.z() - previous.z()), dw + 1e-12) << "t = " << t;
    EXPECT_EQ(loop.controller().walking()->velocity(), now);
    largest_jump = std::max(largest_jump, std::abs(coupling.requested().vx - previous_requested));
    previous_requested = coupling.requested().vx;
    previous = now;
  });
  ASSERT_TRUE(loop.healthy());
  EXPECT_GT(largest_jump, 10.0 * dv);  // the limit did something
}

// A target never seen: the robot turns in place at the search rate (reached at the yaw rate
// limit) up to the search angle, then stands; it never walks forward.
TEST(CouplingSupervisor, SearchesByTurningInPlaceUpToTheSearchAngle) {
  VisualWalkingSettings settings = missionSettings();
  settings.coupling->search_angle = 1.5;
  ClosedLoop loop(hrp4like(), settings);
  const CouplingSupervisor& coupling = *loop.controller().coupling();
  double peak_yaw_rate = 0.0;
  loop.runUntil(
      14.0, kMissionTarget, [](double) { return true; },
      [&](double t) {
        EXPECT_EQ(coupling.commanded().x(), 0.0) << "t = " << t;
        peak_yaw_rate = std::max(peak_yaw_rate, coupling.commanded().z());
      });
  ASSERT_TRUE(loop.healthy());
  EXPECT_NEAR(peak_yaw_rate, settings.coupling->search_yaw_rate, 1e-12);
  EXPECT_FALSE(coupling.searching());
  // The turn stops once search_angle is reached: within the ramp down from the search rate.
  const double ramp_down = 0.5 * std::pow(settings.coupling->search_yaw_rate, 2) /
                           settings.coupling->max_yaw_acceleration;
  EXPECT_GE(coupling.searchTurn(), 1.5);
  EXPECT_LE(coupling.searchTurn(), 1.5 + ramp_down + 0.01);
  EXPECT_EQ(coupling.commanded().z(), 0.0);
  // The plan turned the body as much, and more by the look-ahead of the footsteps' yaws: each
  // is placed at the heading it will have at touchdown (walking::planStepYaws), at most a step
  // ahead of the reference.
  const double heading = loop.controller().walking()->generator().references().heading;
  const double look_ahead = settings.coupling->search_yaw_rate * settings.walking->step_time;
  EXPECT_GE(heading, coupling.searchTurn() - 0.01);
  EXPECT_LE(heading, coupling.searchTurn() + look_ahead);
  EXPECT_FALSE(loop.controller().visualServo()->tracker().hasEstimate());
}

// A target out of view on the left is found by the search, which then hands over to the
// coupling: the robot turns toward it, walks and reaches it.
TEST(CouplingSupervisor, ATargetFoundBySearchingIsReached) {
  ClosedLoop loop(hrp4like(), missionSettings());
  const model::SE3 target = targetFacingTheOrigin({0.9, 1.2, 0.9});  // 53° left: out of view
  loop.runUntil(30.0, target, kNeverHidden);
  const CouplingSupervisor& coupling = *loop.controller().coupling();
  ASSERT_TRUE(loop.healthy());
  EXPECT_GT(coupling.searchTurn(), 0.2);
  EXPECT_LT(coupling.searchTurn(), 1.5);
  EXPECT_TRUE(loop.controller().visualServo()->handEnabled());
  EXPECT_LT(handError(loop.controller()), 0.01);
}

// A target lost while walking stops the walk: after lost_after the decision is to stand, the
// reference falls to zero at the rate limit, the walk ends standing and the tracker holds its
// last estimate; once the target is seen again the robot walks on and reaches it.
TEST(CouplingSupervisor, ALostTargetStopsTheWalkUntilItIsSeenAgain) {
  const VisualWalkingSettings settings = missionSettings();
  ClosedLoop loop(hrp4like(), settings);
  VisualWalkingController& controller = loop.controller();
  const CouplingSupervisor& coupling = *controller.coupling();
  const auto hidden = [](double t) { return t >= 4.0 && t < 12.0; };
  loop.runUntil(4.0, kMissionTarget, hidden);
  ASSERT_TRUE(coupling.walking());
  const Eigen::Vector3d estimate = controller.visualServo()->tracker().pose(4.0).p;
  const double lost_after = settings.visual->tracker.lost_after;
  loop.runUntil(11.9, kMissionTarget, hidden, [&](double t) {
    if (t > 4.0 + lost_after + 0.01) {
      EXPECT_TRUE(controller.visualServo()->targetLost(t)) << "t = " << t;
      EXPECT_FALSE(coupling.walking()) << "t = " << t;
    }
    EXPECT_TRUE(controller.visualServo()->tracker().pose(t).p.allFinite());
  });
  ASSERT_TRUE(loop.healthy());
  EXPECT_EQ(coupling.commanded(), Eigen::Vector3d::Zero());
  EXPECT_EQ(controller.walking()->generator().phase(),
            walking::WalkingPatternGenerator::Phase::kStanding);
  const int steps_when_lost = controller.walking()->generator().steps();
  // Held, not extrapolated beyond extrapolate_for (the target stands still).
  EXPECT_LT((controller.visualServo()->tracker().pose(11.9).p - estimate).norm(), 0.02);
  loop.runUntil(35.0, kMissionTarget, hidden);
  ASSERT_TRUE(loop.healthy());
  EXPECT_GT(controller.walking()->generator().steps(), steps_when_lost);
  EXPECT_FALSE(controller.visualServo()->targetLost(35.0));
  EXPECT_LT(handError(controller), 0.01);
}

}  // namespace
}  // namespace servowalk::control
