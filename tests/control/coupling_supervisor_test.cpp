// The coupling's state machine inside the whole controller, in closed loop on the controller's
// own integrated state with a synthetic 30 Hz camera (no simulator): when it walks and stops,
// how fast its velocity reference may change, how it searches, what a lost target does.
#include "servowalk/control/coupling_supervisor.hpp"

#include <gtest/gtest.h>

#include <algorithm>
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
    // The hand servoes while the walk stands and the decision is to stand, or, walking, once
    // the goal is within reach_while_walking.
    if (loop.controller().visualServo()->handEnabled() &&
        loop.controller().walking()->generator().phase() !=
            walking::WalkingPatternGenerator::Phase::kStanding) {
      EXPECT_LT(std::abs(e.t_x), settings.coupling->reach_while_walking) << "t = " << t;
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

// Near the goal the body's sway turns the head by a tenth of a radian at each step; the paper's
// θ_gaze (the optical axis's yaw) feeds that into the yaw loop, which then swings the yaw-rate
// reference from side to side until the walk stops. The bearing from the swayless walking frame
// leaves it out: the reference turns toward the target and settles without changing sign.
TEST(CouplingSupervisor, TheYawRateReferenceSettlesWithoutSwingingNearTheGoal) {
  const auto sign_changes = [](HeadingError heading_error) {
    VisualWalkingSettings settings = missionSettings();
    settings.coupling->heading_error = heading_error;
    ClosedLoop loop(hrp4like(), settings);
    const CouplingSupervisor& coupling = *loop.controller().coupling();
    int changes = 0;
    double sign = 0.0;
    loop.runUntil(16.0, kMissionTarget, kNeverHidden, [&](double) {
      const double yaw_rate = coupling.commanded().z();
      if (std::abs(yaw_rate) > 0.01) {
        changes += sign != 0.0 && sign * yaw_rate < 0.0 ? 1 : 0;
        sign = std::copysign(1.0, yaw_rate);
      }
    });
    EXPECT_TRUE(loop.healthy());
    EXPECT_LT(handError(loop.controller()), 0.01);
    return changes;
  };
  EXPECT_LE(sign_changes(HeadingError::kBearing), 2);
  EXPECT_GE(sign_changes(HeadingError::kGaze), 4);
}

// The walk brakes toward the goal rather than creeping, and the hand starts reaching during the
// last steps: the mission's target is reached well before it is with the paper's constant k_v
// and the hand held until the walk stands.
TEST(CouplingSupervisor, BrakingAndReachingWhileWalkingReachSooner) {
  const auto reached_at = [](double braking, double reach_while_walking) {
    VisualWalkingSettings settings = missionSettings();
    settings.coupling->braking_deceleration = braking;
    settings.coupling->reach_while_walking = reach_while_walking;
    ClosedLoop loop(hrp4like(), settings);
    double reached = -1.0;
    loop.runUntil(25.0, kMissionTarget, kNeverHidden, [&](double t) {
      const bool within = handError(loop.controller()) < 0.02;
      reached = within ? (reached < 0.0 ? t : reached) : -1.0;
    });
    EXPECT_TRUE(loop.healthy());
    return reached;
  };
  const double paper = reached_at(0.0, 0.0);
  const double braking = reached_at(0.05, 0.0);
  const double both = reached_at(0.05, 0.15);
  ASSERT_GT(paper, 0.0);
  ASSERT_GT(braking, 0.0);
  ASSERT_GT(both, 0.0);
  EXPECT_LT(braking, paper - 1.0);
  EXPECT_LT(both, braking - 2.0);
  EXPECT_LT(both, 13.0);
}

// A target 1.8 m ahead whose face is turned 0.6 rad to the robot's left: with the face
// alignment the walk moves sideways onto the face's normal and the robot ends in front of the
// face, within the alignment's tolerance, the palm placed; without it (the paper's vy = 0) it
// walks straight at the target and ends 0.4 rad off the normal.
TEST(CouplingSupervisor, TheWalkEndsInFrontOfATurnedFace) {
  const auto final_offset = [](double gain) {
    VisualWalkingSettings settings = missionSettings();
    settings.coupling->face_alignment.gain = gain;
    ClosedLoop loop(hrp4like(), settings);
    model::SE3 target = targetFacingTheOrigin({1.8, 0.0, 0.95});
    target.R = Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitZ()).toRotationMatrix() * target.R;
    loop.runUntil(25.0, target, kNeverHidden);
    EXPECT_TRUE(loop.healthy());
    const CouplingSupervisor& coupling = *loop.controller().coupling();
    EXPECT_FALSE(coupling.walking());
    if (gain > 0.0) {
      EXPECT_LT(handError(loop.controller()), 0.01);
    }
    // The angle of the robot's CoM about the target from the face's normal.
    const Eigen::Vector2d from_target = coupling.origin() - target.p.head<2>();
    const Eigen::Vector2d normal = target.R.col(2).head<2>().normalized();
    return std::abs(std::atan2(normal.x() * from_target.y() - normal.y() * from_target.x(),
                               normal.dot(from_target)));
  };
  const double aligned = final_offset(0.5);
  const double straight = final_offset(0.0);
  // Within the tolerance's 4 cm at the ~0.5 m the robot stands from the tag.
  EXPECT_LT(aligned, 0.1);
  EXPECT_GT(straight, 0.4);
}

// A target 2 m ahead that slides to the robot's left at 0.1 m/s from 2 s to 10 s, the face
// alignment off: with the feed-forward the walk is asked to move sideways at the target's speed
// while it moves; the paper's feedback alone (vy = 0) asks for none.
TEST(CouplingSupervisor, FeedsAMovingTargetsVelocityForward) {
  const auto mean_vy = [](double feedforward) {
    VisualWalkingSettings settings = missionSettings();
    settings.coupling->face_alignment.gain = 0.0;
    settings.coupling->target_velocity_feedforward = feedforward;
    ClosedLoop loop(hrp4like(), settings);
    const CouplingSupervisor& coupling = *loop.controller().coupling();
    double sum = 0.0;
    int ticks = 0;
    for (double t = 0.0; t < 10.0; t += loop.dt()) {
      const double moved = 0.1 * std::clamp(t - 2.0, 0.0, 8.0);
      loop.runUntil(t + loop.dt(), targetFacingTheOrigin({2.0, moved, 0.95}), kNeverHidden);
      if (t > 5.0 && coupling.walking()) {
        sum += coupling.commanded().y();
        ++ticks;
      }
    }
    EXPECT_TRUE(loop.healthy());
    EXPECT_GT(ticks, 500);
    return ticks > 0 ? sum / ticks : 0.0;
  };
  EXPECT_NEAR(mean_vy(1.0), 0.1, 0.02);
  EXPECT_NEAR(mean_vy(0.0), 0.0, 1e-12);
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

// The hand does not reach for a lost target's last estimate (it may have moved since): lost,
// the hand task is off; seen again, on.
TEST(CouplingSupervisor, TheHandLetsGoOfALostTarget) {
  const VisualWalkingSettings settings = missionSettings();
  ClosedLoop loop(hrp4like(), settings);
  const VisualServo& servo = *loop.controller().visualServo();
  const model::SE3 target = targetFacingTheOrigin({0.45, 0.0, 1.05});
  const auto hidden = [](double t) { return t >= 4.0 && t < 6.0; };
  loop.runUntil(4.0, target, hidden);
  ASSERT_TRUE(servo.handEnabled());
  const double lost_after = settings.visual->tracker.lost_after;
  loop.runUntil(6.0, target, hidden, [&](double t) {
    if (t > 4.0 + lost_after + 0.01) {
      EXPECT_FALSE(servo.handEnabled()) << "t = " << t;
    }
  });
  loop.runUntil(8.0, target, hidden);
  ASSERT_TRUE(loop.healthy());
  EXPECT_TRUE(servo.handEnabled());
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

// The optical axis's yaw relative to the plan's heading (rad, positive left) and its elevation.
struct View {
  double yaw;
  double elevation;
};
View view(const VisualWalkingController& controller) {
  const Eigen::Vector3d axis = controller.visualServo()->cameraPose().R.col(2);
  const double heading = controller.walking()->generator().references().heading;
  return {std::remainder(std::atan2(axis.y(), axis.x()) - heading, 2.0 * std::numbers::pi),
          std::asin(axis.z())};
}

// A target never seen: the head sweeps the neck's range at the standing view's elevation and
// looking up, the body still; then the robot turns in place at the search rate (reached at the
// yaw rate limit) up to the search angle, the head leading the turn, then stands. It never walks
// forward, and no joint leaves its limits.
TEST(CouplingSupervisor, SearchesWithTheHeadFirstThenByTurningUpToTheSearchAngle) {
  VisualWalkingSettings settings = missionSettings();
  settings.coupling->search_angle = 1.5;
  const HeadScanSettings& scan = settings.coupling->scan;
  const double sweep = HeadScan(scan, 1.0).sweepLength();
  ClosedLoop loop(hrp4like(), settings);
  const CouplingSupervisor& coupling = *loop.controller().coupling();
  const model::Model& model = loop.controller().wholeBody().model();
  double peak_yaw_rate = 0.0;
  double yaw_left = 0.0;
  double yaw_right = 0.0;
  double lowest = 1.0;
  double highest = -1.0;
  loop.runUntil(
      20.0, kMissionTarget, [](double) { return true; },
      [&](double t) {
        EXPECT_EQ(coupling.commanded().x(), 0.0) << "t = " << t;
        if (coupling.scanTravel() < sweep) {
          EXPECT_EQ(coupling.commanded().z(), 0.0) << "t = " << t;
          const View v = view(loop.controller());
          yaw_left = std::max(yaw_left, v.yaw);
          yaw_right = std::min(yaw_right, v.yaw);
          lowest = std::min(lowest, v.elevation);
          highest = std::max(highest, v.elevation);
        }
        peak_yaw_rate = std::max(peak_yaw_rate, coupling.commanded().z());
        const Eigen::VectorXd joints = loop.state().q.tail(model.njoints());
        EXPECT_TRUE((joints.array() >= model.q_lower.array() - 1e-9).all() &&
                    (joints.array() <= model.q_upper.array() + 1e-9).all())
            << "t = " << t;
      });
  ASSERT_TRUE(loop.healthy());
  // The gaze followed the sweep: either side to within 0.1 rad of its yaw, and up.
  EXPECT_GT(yaw_left, scan.yaw - 0.1);
  EXPECT_LT(yaw_right, -scan.yaw + 0.1);
  EXPECT_GT(highest - lowest, scan.look_up - 0.1);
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

// Where the search first saw a target: the scan's travel and the body's turn by then.
struct Found {
  double scan = -1.0;
  double turn = -1.0;
};

Found searchAndReach(ClosedLoop& loop, const model::SE3& target, double until) {
  const CouplingSupervisor& coupling = *loop.controller().coupling();
  Found found;
  loop.runUntil(until, target, kNeverHidden, [&](double) {
    if (found.scan < 0.0 && loop.controller().visualServo()->tracker().hasEstimate()) {
      found = {coupling.scanTravel(), coupling.searchTurn()};
    }
  });
  EXPECT_TRUE(loop.healthy());
  EXPECT_TRUE(loop.controller().visualServo()->handEnabled());
  EXPECT_LT(handError(loop.controller()), 0.01);
  return found;
}

// A target out of view 53° to the left is found by the head alone, in its first sweep, and the
// coupling then turns the robot toward it, walks and reaches it.
TEST(CouplingSupervisor, TheHeadFindsATargetBesideTheViewWithoutTurningTheBody) {
  ClosedLoop loop(hrp4like(), missionSettings());
  const Found found = searchAndReach(loop, targetFacingTheOrigin({0.9, 1.2, 0.9}), 30.0);
  EXPECT_GT(found.scan, 0.3);
  EXPECT_LT(found.scan, missionSettings().coupling->scan.yaw);
  EXPECT_EQ(found.turn, 0.0);
}

// A target straight ahead but far, its tag above the standing view (3.5 m away at 1.1 m, 6°
// below the camera, whose top ray is 10° down), is found looking up, in the scan's second sweep.
TEST(CouplingSupervisor, LookingUpFindsAFarTargetAboveTheView) {
  ClosedLoop loop(hrp4like(), missionSettings());
  const HeadScanSettings scan = missionSettings().coupling->scan;
  const Found found = searchAndReach(loop, targetFacingTheOrigin({3.5, 0.0, 1.1}), 35.0);
  EXPECT_GT(found.scan, 3.0 * scan.yaw);
  EXPECT_EQ(found.turn, 0.0);
}

// A target behind the robot, beyond the neck's reach, is found once the body turns, after the
// whole scan, and reached.
TEST(CouplingSupervisor, ATargetBehindIsFoundByTurningAfterTheScan) {
  ClosedLoop loop(hrp4like(), missionSettings());
  const Found found = searchAndReach(loop, targetFacingTheOrigin({-1.2, 0.9, 0.9}), 35.0);
  EXPECT_GE(found.scan, HeadScan(missionSettings().coupling->scan, 1.0).sweepLength());
  EXPECT_GT(found.turn, 0.2);
  EXPECT_LT(found.turn, std::numbers::pi - 1.5);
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
