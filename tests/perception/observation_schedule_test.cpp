#include "servowalk/perception/observation_schedule.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace servowalk::perception {
namespace {

constexpr double kTick_s = 0.005;

vision::TargetObservation stamped(double t) {
  vision::TargetObservation observation;
  observation.visible = true;
  observation.stamp = t;
  return observation;
}

TEST(ObservationScheduleTest, CapturesAtThirtyHertzOnAFiveMillisecondTick) {
  ObservationSchedule schedule(30.0, 0.0);
  std::vector<double> captures;
  for (int tick = 0; tick < 2000; ++tick) {  // 10 s
    const double t = tick * kTick_s;
    if (schedule.captureDue(t)) {
      captures.push_back(t);
    }
  }
  EXPECT_EQ(captures.size(), 300u);
  for (std::size_t i = 1; i < captures.size(); ++i) {
    const double interval_ms = 1000.0 * (captures[i] - captures[i - 1]);
    // The first tick at or after each 33.3 ms instant: 30 or 35 ms apart.
    EXPECT_TRUE(std::abs(interval_ms - 30.0) < 1e-6 || std::abs(interval_ms - 35.0) < 1e-6)
        << "capture " << i << " interval " << interval_ms << " ms";
  }
}

TEST(ObservationScheduleTest, DeliversEachResultLatencyAfterItsCapture) {
  const double latency_s = 0.1;
  ObservationSchedule schedule(30.0, latency_s);
  double last_delivered_stamp = -1.0;
  for (int tick = 0; tick < 400; ++tick) {
    const double t = tick * kTick_s;
    if (schedule.captureDue(t)) {
      schedule.push(stamped(t));
    }
    const vision::TargetObservation& out = schedule.delivered(t);
    if (t < latency_s - 1e-9) {
      EXPECT_FALSE(out.visible) << "t = " << t;
      EXPECT_FALSE(schedule.hasDelivered()) << "t = " << t;
      continue;
    }
    ASSERT_TRUE(out.visible) << "t = " << t;
    EXPECT_TRUE(schedule.hasDelivered()) << "t = " << t;
    // The newest capture at least `latency` old: age in [latency, latency + one capture gap].
    const double age = t - out.stamp;
    EXPECT_GE(age, latency_s - 1e-9) << "t = " << t;
    EXPECT_LE(age, latency_s + 0.035 + 1e-9) << "t = " << t;
    EXPECT_GE(out.stamp, last_delivered_stamp);
    last_delivered_stamp = out.stamp;
  }
}

TEST(ObservationScheduleTest, ZeroLatencyDeliversTheCaptureAtOnce) {
  ObservationSchedule schedule(30.0, 0.0);
  ASSERT_TRUE(schedule.captureDue(0.25));
  schedule.push(stamped(0.25));
  EXPECT_TRUE(schedule.delivered(0.25).visible);
  EXPECT_EQ(schedule.delivered(0.25).stamp, 0.25);
}

TEST(ObservationScheduleTest, SkipsMissedInstantsAfterATimeJump) {
  ObservationSchedule schedule(10.0, 0.0);
  EXPECT_TRUE(schedule.captureDue(0.0));
  EXPECT_TRUE(schedule.captureDue(5.0));
  EXPECT_FALSE(schedule.captureDue(5.05));
  EXPECT_TRUE(schedule.captureDue(5.1));
  EXPECT_EQ(schedule.captures(), 3);
}

TEST(ObservationScheduleTest, RejectsBadRateAndLatency) {
  EXPECT_THROW(ObservationSchedule(0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(ObservationSchedule(30.0, -0.1), std::invalid_argument);
  EXPECT_THROW(ObservationSchedule(std::nan(""), 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace servowalk::perception
