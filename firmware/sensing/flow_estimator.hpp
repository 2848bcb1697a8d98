#pragma once
// The flow over ground from the DVL, and a filtered up-flow direction.
//
// One sample gives the flow as bottom velocity minus water velocity (the vehicle's velocity
// over ground is its velocity through the water plus the current). A sample is used only when
// both tracks are valid, every component is finite, both velocities and their difference are
// below their plausible maxima, and SensorHealth finds it new, in order and fresh.
//
// The filtered direction is the direction of the VECTOR MEAN of the flows in the window, not
// the mean of their unit vectors. Why: the DVL's noise is additive on the velocity, so a
// sample's direction error grows as noise/speed. The vector mean weights each sample's
// direction by its speed, which is what that error model asks for: a slack-water ping whose
// direction is mostly noise counts little, while the unit-vector mean would give it a full
// vote. The vector mean is also the unbiased estimate of the mean flow itself, and it handles
// the +-pi wrap without special cases (the angle is taken once, of the summed vector). Its
// weakness, one implausibly fast ping dominating, is closed off by max_flow_speed_mps.
//
// The window: the newest window_samples accepted samples stamped no later than now_us, less
// those older than window_max_age_us at now_us. The estimate is valid when the window holds
// at least min_samples, the flows agree (resultant ratio >= min_resultant_ratio) and the mean
// flow is at least min_mean_flow_mps. Every accepted sample evaluates the window once and
// counts the windows that gave no direction, by reason.
#include <array>
#include <cstddef>
#include <cstdint>

#include "firmware/sensing/flow_estimator_params.hpp"
#include "firmware/sensing/sample_verdict.hpp"
#include "firmware/sensing/sensor_health.hpp"
#include "hal/flow_sensor.hpp"
#include "hal/status.hpp"
#include "hal/vec2.hpp"

namespace cpt::sensing {

enum class FlowEstimateStatus : std::uint8_t {
  kValid = 0,
  kTooFewSamples,  // fewer than min_samples in the window
  kCancelled,      // the flows disagree: resultant ratio below min_resultant_ratio
  kTooSlow,        // the mean flow is below min_mean_flow_mps (including all flows zero)
};

constexpr const char* to_string(FlowEstimateStatus s) {
  switch (s) {
    case FlowEstimateStatus::kValid: return "valid";
    case FlowEstimateStatus::kTooFewSamples: return "too_few_samples";
    case FlowEstimateStatus::kCancelled: return "cancelled";
    case FlowEstimateStatus::kTooSlow: return "too_slow";
  }
  return "unknown";
}

struct FlowEstimate {
  FlowEstimateStatus status = FlowEstimateStatus::kTooFewSamples;
  bool valid = false;               // status == kValid; the two directions are meaningful
  double flow_direction_rad = 0.0;  // where the water moves toward, (-pi, pi]
  double upflow_rad = 0.0;          // flow direction + pi, (-pi, pi]: where the source lies
  hal::Vec2 mean_flow_mps;          // vector mean of the window's flows (whatever the status)
  double mean_speed_mps = 0.0;      // mean of the window's flow speeds
  double resultant_ratio = 0.0;     // |sum v| / sum |v| in [0, 1]; 0 when every flow is zero
  std::uint16_t samples = 0;        // samples in the window
};

class FlowEstimator {
 public:
  FlowEstimator() = default;

  // Replaces the parameters when they are valid; kInvalidArgument (parameters unchanged)
  // otherwise. The stored samples are kept (the ring always holds the newest
  // kFlowWindowCapacity), so a new window length applies at once.
  hal::Status configure(const FlowEstimatorParams& params);
  const FlowEstimatorParams& params() const { return params_; }

  // Examines one DVL sample at the caller's time now_us (read after the sensor). Only
  // kAccepted stores it.
  SampleVerdict update(const hal::DvlSample& sample, std::uint64_t now_us);

  // The filtered flow over the window at now_us. Pure: same state and now_us, same result,
  // bit for bit. O(window_samples).
  FlowEstimate estimate(std::uint64_t now_us) const;

  // The newest accepted flow, unfiltered (check health().has_accepted()).
  hal::Vec2 latest_flow_mps() const;
  // Accepted samples currently stored, at most kFlowWindowCapacity.
  std::size_t stored() const { return count_; }

  const SensorHealth& health() const { return health_; }
  // Windows (evaluated once per accepted sample) that gave no direction, by reason.
  std::uint32_t windows_too_few() const { return windows_too_few_; }
  std::uint32_t windows_cancelled() const { return windows_cancelled_; }
  std::uint32_t windows_too_slow() const { return windows_too_slow_; }

  // A new mission: forgets every sample and zeroes the counters; keeps the parameters.
  void reset();

 private:
  struct Entry {
    std::uint64_t time_us = 0;
    hal::Vec2 flow_mps;
    double speed_mps = 0.0;  // |flow_mps|, computed once when stored
  };

  ContentCheck check_content(const hal::DvlSample& sample) const;
  // The i-th newest stored entry, 0 = newest. Precondition: i < count_.
  const Entry& newest(std::size_t i) const;

  FlowEstimatorParams params_{};
  SensorHealth health_{};
  std::array<Entry, kFlowWindowCapacity> ring_{};
  std::size_t next_ = 0;   // slot the next accepted sample goes to
  std::size_t count_ = 0;  // entries stored
  std::uint32_t windows_too_few_ = 0;
  std::uint32_t windows_cancelled_ = 0;
  std::uint32_t windows_too_slow_ = 0;
};

}  // namespace cpt::sensing
