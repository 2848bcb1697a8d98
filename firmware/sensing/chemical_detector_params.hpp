#pragma once
// Parameters of the binary chemical detector.
#include <cmath>
#include <cstdint>

#include "hal/status.hpp"

namespace cpt::sensing {

struct ChemicalDetectorParams {
  // A sample is a detection when its concentration is strictly above this, in the sensor's
  // units (the simulator's filament model: molecules/cm^3). The scenario sets it: 100.0 is a
  // placeholder of the right kind, not a calibrated value. Range: finite, > 0 (a threshold of
  // 0 or below would call clean water a detection).
  double threshold = 100.0;
  // A sample older than this when it is examined is stale and not used; the detector also
  // stops reporting a detection once its newest accepted sample is older than this.
  // Range: [kMinMaxAge_us, kMaxMaxAge_us].
  std::uint64_t max_age_us = 1'000'000;

  // The sensor's first-order response time, in seconds, which ResponseCompensator undoes
  // before anything thresholds a sample (response_compensator.hpp); 0 uses each reading as it
  // is. Take it from the instrument's datasheet or a step test; too large a value overshoots
  // every rise and amplifies noise. Range: [0, kMaxResponseTime_s].
  double response_time_s = 0.0;

  // The instrument's upper range, in the sensor's units: a reading above it is not a
  // measurement (a glitch on the line, a failed channel) and is rejected as out of range, as a
  // negative one is, instead of becoming a detection, or with the near-source rule a
  // declaration. Take it from the datasheet (a saturated instrument reads its full scale,
  // which is accepted). The default, kMaxFullScale, refuses only what no concentration key
  // could tell apart from it anyway. Range: finite, > threshold (or nothing could be
  // detected), <= kMaxFullScale.
  double full_scale = kMaxFullScale;

  static constexpr std::uint64_t kMinMaxAge_us = 1'000;       // below a tick of any task
  static constexpr std::uint64_t kMaxMaxAge_us = 60'000'000;  // a minute-old odour hit is history
  static constexpr double kMaxResponseTime_s = 10.0;          // slower is not a plume sensor
  static constexpr double kMaxFullScale = 1e30;  // the top of every concentration key's range

  // The full scale is finite, at most kMaxFullScale and above the threshold (the params
  // reader's rule between the two keys).
  bool full_scale_fits() const {
    return std::isfinite(full_scale) && full_scale > threshold && full_scale <= kMaxFullScale;
  }

  // kInvalidArgument unless every field is inside its documented range.
  hal::Status validate() const {
    if (!std::isfinite(threshold) || threshold <= 0.0) return hal::Status::kInvalidArgument;
    if (max_age_us < kMinMaxAge_us || max_age_us > kMaxMaxAge_us) {
      return hal::Status::kInvalidArgument;
    }
    if (!std::isfinite(response_time_s) || response_time_s < 0.0 ||
        response_time_s > kMaxResponseTime_s) {
      return hal::Status::kInvalidArgument;
    }
    if (!full_scale_fits()) return hal::Status::kInvalidArgument;
    return hal::Status::kOk;
  }
};

}  // namespace cpt::sensing
