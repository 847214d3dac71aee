#pragma once

#include <cstdint>
#include <vector>

#include "servowalk/vision/target_observation.hpp"

namespace servowalk::perception {

// When a perception backend captures and when its results reach the controller: captures at
// t0 + k / rate_hz (t0 the first call; a capture happens at the first call at or after each
// such instant, so a 5 ms control tick and 30 Hz give captures 30 or 35 ms apart, 30 Hz on
// average), each result delivered latency_s after its capture stamp. A fixed ring holds the
// results in flight; nothing allocates after construction.
class ObservationSchedule {
 public:
  // Throws std::invalid_argument for rate_hz ≤ 0 or latency_s < 0 (or not finite).
  ObservationSchedule(double rate_hz, double latency_s);

  // True when a capture is due at time t (s); counts it.
  [[nodiscard]] bool captureDue(double t);
  // Queues a captured observation (delivered at observation.stamp + latency).
  void push(const vision::TargetObservation& observation);
  // True when a result captured at `stamp` (s) is delivered by time t.
  [[nodiscard]] bool deliveredBy(double stamp, double t) const;
  // The newest observation delivered by time t; one with visible = false before the first.
  [[nodiscard]] const vision::TargetObservation& delivered(double t);
  // The last result of delivered(), without advancing time.
  [[nodiscard]] const vision::TargetObservation& current() const { return current_; }
  // True once delivered() has delivered a capture (current() is then a result, not the
  // placeholder).
  [[nodiscard]] bool hasDelivered() const { return has_delivered_; }

  [[nodiscard]] double rateHz() const { return rate_hz_; }
  [[nodiscard]] double latency() const { return latency_s_; }  // s
  [[nodiscard]] std::int64_t captures() const { return captures_; }

 private:
  double rate_hz_;
  double latency_s_;
  bool started_ = false;
  double t0_ = 0.0;              // time of the first capture, s
  std::int64_t next_index_ = 0;  // the next capture is due at t0 + next_index / rate_hz
  std::int64_t captures_ = 0;    // captures so far
  std::vector<vision::TargetObservation> ring_;  // results in flight, oldest at head_
  std::size_t head_ = 0;
  std::size_t count_ = 0;
  vision::TargetObservation current_;
  bool has_delivered_ = false;
};

}  // namespace servowalk::perception
