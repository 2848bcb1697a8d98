#pragma once
// The binary chemical detector of the moth-inspired strategies: the fluorometer's
// concentration thresholded into "detection" or "no detection". The behaviours react to
// detections and their absence only; the concentration's size is used by the Find-Plume trace
// focus and the near-source rule, which read newest_concentration() (the trace focus can be
// set to read newest_reading() instead: FindPlumeParams::trace_on_sensor_reading).
//
//   detection  <=>  concentration > threshold      (equal to the threshold is NOT a detection)
//
// Each sample passes SensorHealth first (used once, in order, fresh), then its own checks:
// the device's valid flag, a finite concentration, and a concentration >= 0 (a fluorometer
// cannot measure less than nothing; a negative value is a fault, not clean water) and at most
// the instrument's full scale (above it, a glitch, not a plume). An accepted
// concentration then has the sensor's response undone (ResponseCompensator, with
// `response_time_s`; off at 0) before it is thresholded: newest_concentration() is that
// estimate, newest_reading() the sensor's own value.
//
// The caller may pass the vehicle's position at the sample, so that the last detection's
// position is at hand when the behaviour records an LCDP.
#include <cstdint>

#include "firmware/sensing/chemical_detector_params.hpp"
#include "firmware/sensing/response_compensator.hpp"
#include "firmware/sensing/sample_verdict.hpp"
#include "firmware/sensing/sensor_health.hpp"
#include "hal/chemical_sensor.hpp"
#include "hal/status.hpp"
#include "hal/vec2.hpp"

namespace cpt::sensing {

// One detection: when, and where when the caller said so.
struct Detection {
  std::uint64_t time_us = 0;
  hal::Vec2 position_m;       // world frame; meaningful only when has_position
  bool has_position = false;  // the caller passed a finite position with the sample
};

class ChemicalDetector {
 public:
  ChemicalDetector() = default;

  // Replaces the parameters when they are valid; kInvalidArgument (parameters unchanged)
  // otherwise. The state is kept: a new threshold applies from the next sample on.
  hal::Status configure(const ChemicalDetectorParams& params);
  const ChemicalDetectorParams& params() const { return params_; }

  // Examines one sample at the caller's time now_us (read after the sensor). Returns the
  // verdict; only kAccepted changes the detector's state.
  SampleVerdict update(const hal::ChemicalSample& sample, std::uint64_t now_us);
  // As above, with the vehicle's position at the sample, recorded with a detection. A
  // non-finite position does not reject the sample (the chemistry is fine): the detection is
  // recorded without a position and positions_rejected_non_finite() counts it.
  SampleVerdict update(const hal::ChemicalSample& sample, std::uint64_t now_us,
                       hal::Vec2 position_m);

  // Whether the newest accepted sample was a detection (false before the first one).
  bool newest_is_detection() const { return newest_is_detection_; }
  // The same, but only while that sample is fresh: false once it is older than max_age_us at
  // now_us, so a sensor that falls silent inside the plume does not read as "in the plume".
  bool detecting(std::uint64_t now_us) const {
    return newest_is_detection_ && health_.is_fresh(now_us, params_.max_age_us);
  }
  // The newest accepted concentration, compensated for the sensor's response: what the
  // threshold and the near-source rule see, and the trace focus unless
  // FindPlumeParams::trace_on_sensor_reading (0 before the first).
  double newest_concentration() const { return newest_concentration_; }
  // The newest accepted reading as the sensor gave it (0 before the first): what the trace
  // focus sees with FindPlumeParams::trace_on_sensor_reading.
  double newest_reading() const { return newest_reading_; }

  bool has_detection() const { return detections_ > 0; }
  // The newest detection (check has_detection()).
  const Detection& last_detection() const { return last_detection_; }
  // The newest detection that came with a position; has_position is false when none did.
  const Detection& last_located_detection() const { return last_located_detection_; }
  // now_us minus the newest detection's time. kNoData before the first detection;
  // kInvalidArgument (out untouched) when now_us is earlier than that detection.
  hal::Status time_since_last_detection_us(std::uint64_t now_us, std::uint64_t& out) const;

  const SensorHealth& health() const { return health_; }
  // Accepted samples above the threshold (saturating).
  std::uint32_t detections() const { return detections_; }
  std::uint32_t positions_rejected_non_finite() const { return positions_rejected_non_finite_; }

  // A new mission: forgets every sample and zeroes the counters; keeps the parameters.
  void reset();

 private:
  SampleVerdict ingest(const hal::ChemicalSample& sample, std::uint64_t now_us,
                       const hal::Vec2* position_m);

  ChemicalDetectorParams params_{};
  SensorHealth health_{};
  Detection last_detection_{};
  Detection last_located_detection_{};
  ResponseCompensator compensator_{};
  double newest_concentration_ = 0.0;
  double newest_reading_ = 0.0;
  std::uint32_t detections_ = 0;
  std::uint32_t positions_rejected_non_finite_ = 0;
  bool newest_is_detection_ = false;
};

}  // namespace cpt::sensing
