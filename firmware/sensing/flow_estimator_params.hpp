#pragma once
// Parameters of the flow estimator: which DVL samples are believed, and how many recent ones
// the filtered up-flow direction averages.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "hal/status.hpp"

namespace cpt::sensing {

// The most DVL samples the estimator keeps; the averaging window is at most this long. 64
// pings are 25 s at 2.5 Hz, far longer than a useful window (the plume's meander turns the
// flow on a time scale of tens of seconds), and cost 2 KiB.
inline constexpr std::size_t kFlowWindowCapacity = 64;

struct FlowEstimatorParams {
  // A DVL sample older than this when it is examined is stale and not used.
  // Range: [kMinAge_us, kMaxSampleAge_us].
  std::uint64_t max_sample_age_us = 2'000'000;
  // Largest believable flow over ground (bottom minus water velocity). The paper scenario's
  // mean flow is 1 m/s; tidal currents rarely pass 3 m/s. Range: (0, kMaxSpeedLimit_mps].
  double max_flow_speed_mps = 5.0;
  // Largest believable magnitude of each of the two measured velocities (over ground,
  // through water). Bounds the inputs as well as their difference: two huge, nearly equal
  // velocities would give a plausible-looking flow out of garbage. Range: (0, kMaxSpeedLimit_mps].
  double max_dvl_speed_mps = 10.0;
  // The filtered direction averages the newest window_samples accepted samples (about 4 s at
  // 2.5 Hz by default). Range: [1, kFlowWindowCapacity].
  std::uint16_t window_samples = 10;
  // ... of which those older than window_max_age_us are left out, so a DVL that drops out
  // does not keep an old direction alive. Default: twice the default window's span.
  // Range: [kMinAge_us, kMaxWindowAge_us].
  std::uint64_t window_max_age_us = 8'000'000;
  // A direction is given only when at least this many samples are in the window.
  // Range: [1, window_samples].
  std::uint16_t min_samples = 3;
  // A direction is given only when the window's flow vectors agree: the resultant ratio
  // |sum of v| / sum of |v| (1 = all parallel, 0 = they cancel) must reach this.
  // Range: (0, 1].
  double min_resultant_ratio = 0.25;
  // ... and the mean flow vector must be at least this fast: slack water has no direction,
  // only DVL noise. Range: (0, max_flow_speed_mps].
  double min_mean_flow_mps = 0.02;

  static constexpr std::uint64_t kMinAge_us = 1'000;
  static constexpr std::uint64_t kMaxSampleAge_us = 60'000'000;
  static constexpr std::uint64_t kMaxWindowAge_us = 600'000'000;
  static constexpr double kMaxSpeedLimit_mps = 50.0;

  // kInvalidArgument unless every field is inside its documented range.
  hal::Status validate() const {
    if (max_sample_age_us < kMinAge_us || max_sample_age_us > kMaxSampleAge_us) {
      return hal::Status::kInvalidArgument;
    }
    if (!in_speed_range(max_flow_speed_mps) || !in_speed_range(max_dvl_speed_mps)) {
      return hal::Status::kInvalidArgument;
    }
    if (window_samples < 1 || window_samples > kFlowWindowCapacity) {
      return hal::Status::kInvalidArgument;
    }
    if (window_max_age_us < kMinAge_us || window_max_age_us > kMaxWindowAge_us) {
      return hal::Status::kInvalidArgument;
    }
    if (min_samples < 1 || min_samples > window_samples) return hal::Status::kInvalidArgument;
    // Written so that NaN fails every comparison and is rejected.
    if (!(min_resultant_ratio > 0.0 && min_resultant_ratio <= 1.0)) {
      return hal::Status::kInvalidArgument;
    }
    if (!(min_mean_flow_mps > 0.0 && min_mean_flow_mps <= max_flow_speed_mps)) {
      return hal::Status::kInvalidArgument;
    }
    return hal::Status::kOk;
  }

 private:
  static bool in_speed_range(double v) {
    return std::isfinite(v) && v > 0.0 && v <= kMaxSpeedLimit_mps;
  }
};

}  // namespace cpt::sensing
