#include "firmware/sensing/flow_estimator.hpp"

#include <cmath>

#include "firmware/sensing/angle.hpp"
#include "firmware/sensing/counter.hpp"

namespace cpt::sensing {

hal::Status FlowEstimator::configure(const FlowEstimatorParams& params) {
  if (!hal::ok(params.validate())) return hal::Status::kInvalidArgument;
  params_ = params;
  return hal::Status::kOk;
}

ContentCheck FlowEstimator::check_content(const hal::DvlSample& sample) const {
  if (!sample.bottom_valid || !sample.water_valid) return ContentCheck::kInvalid;
  if (!hal::is_finite(sample.bottom_velocity_mps) || !hal::is_finite(sample.water_velocity_mps)) {
    return ContentCheck::kNonFinite;
  }
  if (hal::norm(sample.bottom_velocity_mps) > params_.max_dvl_speed_mps ||
      hal::norm(sample.water_velocity_mps) > params_.max_dvl_speed_mps) {
    return ContentCheck::kOutOfRange;
  }
  // Both inputs are bounded, so the difference is finite; only its size can be implausible.
  if (hal::norm(sample.bottom_velocity_mps - sample.water_velocity_mps) >
      params_.max_flow_speed_mps) {
    return ContentCheck::kOutOfRange;
  }
  return ContentCheck::kOk;
}

SampleVerdict FlowEstimator::update(const hal::DvlSample& sample, std::uint64_t now_us) {
  const SampleVerdict verdict =
      health_.vet(sample.time_us, now_us, params_.max_sample_age_us, check_content(sample));
  if (!accepted(verdict)) return verdict;

  const hal::Vec2 flow = sample.bottom_velocity_mps - sample.water_velocity_mps;
  ring_[next_] = Entry{sample.time_us, flow, hal::norm(flow)};
  next_ = (next_ + 1) % kFlowWindowCapacity;
  if (count_ < kFlowWindowCapacity) ++count_;

  switch (estimate(now_us).status) {
    case FlowEstimateStatus::kValid: break;
    case FlowEstimateStatus::kTooFewSamples: saturating_increment(windows_too_few_); break;
    case FlowEstimateStatus::kCancelled: saturating_increment(windows_cancelled_); break;
    case FlowEstimateStatus::kTooSlow: saturating_increment(windows_too_slow_); break;
  }
  return verdict;
}

const FlowEstimator::Entry& FlowEstimator::newest(std::size_t i) const {
  // next_ - 1 - i, modulo the capacity, without going below zero.
  return ring_[(next_ + kFlowWindowCapacity - 1 - i) % kFlowWindowCapacity];
}

FlowEstimate FlowEstimator::estimate(std::uint64_t now_us) const {
  // Sums run newest to oldest, always in the same order: the result is reproducible bit for
  // bit. Stored times strictly increase with insertion (SensorHealth admits nothing older
  // than, or as old as, what it has seen), so the first entry too old ends the scan.
  double sum_x = 0.0;
  double sum_y = 0.0;
  double sum_speed = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < count_ && n < params_.window_samples; ++i) {
    const Entry& e = newest(i);
    if (e.time_us > now_us) continue;  // not yet known at now_us
    if (now_us - e.time_us > params_.window_max_age_us) break;
    sum_x += e.flow_mps.x;
    sum_y += e.flow_mps.y;
    sum_speed += e.speed_mps;
    ++n;
  }

  FlowEstimate out;
  out.samples = static_cast<std::uint16_t>(n);  // n <= window_samples, a uint16_t
  if (n == 0) return out;  // kTooFewSamples, everything zero

  const auto count = static_cast<double>(n);
  out.mean_flow_mps = {sum_x / count, sum_y / count};
  out.mean_speed_mps = sum_speed / count;
  // sqrt of the sum of squares, not std::hypot: each of those operations is rounded as IEEE 754
  // requires, so the result has the same bits on every target; hypot's are the library's
  // (aarch64's glibc differs from x86-64's in the last bit of 12 % of results, and this feeds
  // a threshold).
  const double resultant = hal::norm({sum_x, sum_y});
  // Triangle inequality: resultant <= sum_speed; the min() guards the last bit of rounding.
  out.resultant_ratio = sum_speed > 0.0 ? std::fmin(resultant / sum_speed, 1.0) : 0.0;

  if (n < params_.min_samples) {
    out.status = FlowEstimateStatus::kTooFewSamples;
  } else if (sum_speed <= 0.0) {
    out.status = FlowEstimateStatus::kTooSlow;  // nothing moves: no direction to speak of
  } else if (out.resultant_ratio < params_.min_resultant_ratio) {
    out.status = FlowEstimateStatus::kCancelled;
  } else if (hal::norm(out.mean_flow_mps) < params_.min_mean_flow_mps) {
    out.status = FlowEstimateStatus::kTooSlow;
  } else {
    out.status = FlowEstimateStatus::kValid;
    out.valid = true;
    out.flow_direction_rad = direction_rad(sum_x, sum_y);
    // Negating both components is exact, so up-flow is exactly opposite the flow direction
    // (no pi added and rounded, no second normalisation).
    out.upflow_rad = direction_rad(-sum_x, -sum_y);
  }
  return out;
}

hal::Vec2 FlowEstimator::latest_flow_mps() const {
  return count_ == 0 ? hal::Vec2{} : newest(0).flow_mps;
}

void FlowEstimator::reset() {
  const FlowEstimatorParams kept = params_;
  *this = FlowEstimator{};
  params_ = kept;
}

}  // namespace cpt::sensing
