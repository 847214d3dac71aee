#include "servowalk/perception/observation_schedule.hpp"

#include <cmath>
#include <stdexcept>

namespace servowalk::perception {

namespace {
// Control times are sums of steps such as 0.005 s: a capture due "at" t must not slip one tick
// because of round-off.
constexpr double kTimeTolerance_s = 1e-9;
}  // namespace

ObservationSchedule::ObservationSchedule(double rate_hz, double latency_s)
    : rate_hz_(rate_hz), latency_s_(latency_s) {
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz)) {
    throw std::invalid_argument("perception rate_hz must be positive");
  }
  if (!(latency_s >= 0.0) || !std::isfinite(latency_s)) {
    throw std::invalid_argument("perception latency_s must be non-negative");
  }
  // Results captured during one latency, plus the one being delivered and one spare.
  ring_.resize(static_cast<std::size_t>(std::ceil(latency_s * rate_hz)) + 2);
}

bool ObservationSchedule::captureDue(double t) {
  if (!started_) {
    started_ = true;
    t0_ = t;
  }
  if (t + kTimeTolerance_s < t0_ + static_cast<double>(next_index_) / rate_hz_) {
    return false;
  }
  // After a gap (time jumped more than one period) skip the missed instants instead of
  // capturing a burst.
  const double periods = std::floor((t - t0_) * rate_hz_ + kTimeTolerance_s * rate_hz_);
  next_index_ = static_cast<std::int64_t>(periods) + 1;
  ++captures_;
  return true;
}

void ObservationSchedule::push(const vision::TargetObservation& observation) {
  if (count_ == ring_.size()) {  // cannot happen with the sizing above; drop the oldest
    head_ = (head_ + 1) % ring_.size();
    --count_;
  }
  ring_[(head_ + count_) % ring_.size()] = observation;
  ++count_;
}

bool ObservationSchedule::deliveredBy(double stamp, double t) const {
  return stamp + latency_s_ <= t + kTimeTolerance_s;
}

const vision::TargetObservation& ObservationSchedule::delivered(double t) {
  while (count_ > 0 && deliveredBy(ring_[head_].stamp, t)) {
    current_ = ring_[head_];
    has_delivered_ = true;
    head_ = (head_ + 1) % ring_.size();
    --count_;
  }
  return current_;
}

}  // namespace servowalk::perception
