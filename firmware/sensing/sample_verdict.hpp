#pragma once
// What became of one sensor sample handed to the sensing layer. Every sample gets exactly one
// verdict, and SensorHealth counts each verdict in exactly one counter, so the counters add up
// to the number of samples examined.
#include <cstdint>

namespace cpt::sensing {

enum class [[nodiscard]] SampleVerdict : std::uint8_t {
  kAccepted = 0,        // new, fresh and plausible: used
  kDuplicate,           // the sample examined last time, read again: not new, not an error
  kRejectedInvalid,     // the device's own validity flag(s) said no
  kRejectedNonFinite,   // a NaN or an infinity in a value
  kRejectedOutOfRange,  // finite but physically implausible (negative concentration, ...)
  kRejectedStale,       // older than its validity window at the time it was examined
  kRejectedOutOfOrder,  // older than a sample already examined: time went backwards
  kRejectedFuture,      // stamped later than the caller's now_us: the clocks disagree
};

constexpr bool accepted(SampleVerdict v) { return v == SampleVerdict::kAccepted; }

// A short, stable name for logs and telemetry.
constexpr const char* to_string(SampleVerdict v) {
  switch (v) {
    case SampleVerdict::kAccepted: return "accepted";
    case SampleVerdict::kDuplicate: return "duplicate";
    case SampleVerdict::kRejectedInvalid: return "rejected_invalid";
    case SampleVerdict::kRejectedNonFinite: return "rejected_non_finite";
    case SampleVerdict::kRejectedOutOfRange: return "rejected_out_of_range";
    case SampleVerdict::kRejectedStale: return "rejected_stale";
    case SampleVerdict::kRejectedOutOfOrder: return "rejected_out_of_order";
    case SampleVerdict::kRejectedFuture: return "rejected_future";
  }
  return "unknown";
}

// The result of a sensor-specific check of a sample's values (its time is SensorHealth's
// business). Separate from SampleVerdict so that a content check cannot claim a time verdict.
enum class [[nodiscard]] ContentCheck : std::uint8_t {
  kOk = 0,
  kInvalid,     // device validity flag false
  kNonFinite,   // NaN or infinity
  kOutOfRange,  // implausible value
};

}  // namespace cpt::sensing
