#pragma once
// The health of one sensor stream: the gate every sample passes before anything uses it, the
// count of what was turned away and why, and the time of the last sample let through.
//
// vet() decides, in this order (the first rule that applies wins, and is counted once):
//   1. time_us > now_us                      -> kRejectedFuture
//   2. time_us == the last examined time_us  -> kDuplicate      (not new, not an error)
//   3. time_us <  the last examined time_us  -> kRejectedOutOfOrder
//   4. now_us - time_us > max_age_us         -> kRejectedStale  (equal to max_age is fresh)
//   5. the caller's content check failed     -> kRejectedInvalid / NonFinite / OutOfRange
//   6. otherwise                             -> kAccepted
//
// Why duplicates are judged against the last *examined* sample and not the last accepted one:
// a HAL `latest()` returns the same sample again until a newer one arrives, and the
// acquisition task polls faster than most sensors sample. A sample that was rejected (say its
// valid flag was false) would otherwise be rejected and counted again on every poll, and the
// counters would measure the poll rate instead of the sensor. Every examined sample therefore
// advances the "last examined" time, except a future-stamped one: a single bogus timestamp far
// ahead must not make every later genuine sample look out of order.
//
// Why the time rules come first: they are what makes "a sample is used once" hold, and a
// sample seen before must not be counted again under a content rule.
//
// Callers should read now_us after the sensor's latest(): a sample stamped between a clock
// read and the sensor read would otherwise look like it came from the future (rule 1; it is
// then accepted on the next poll, so little is lost).
#include <cstdint>
#include <limits>

#include "firmware/sensing/counter.hpp"
#include "firmware/sensing/sample_verdict.hpp"

namespace cpt::sensing {

// One counter per verdict, each saturating (counter.hpp).
struct SensorCounters {
  std::uint32_t accepted = 0;
  std::uint32_t duplicates = 0;
  std::uint32_t rejected_invalid = 0;
  std::uint32_t rejected_non_finite = 0;
  std::uint32_t rejected_out_of_range = 0;
  std::uint32_t rejected_stale = 0;
  std::uint32_t rejected_out_of_order = 0;
  std::uint32_t rejected_future = 0;

  // Every rejection, whatever its kind (duplicates are not rejections). Saturates as well.
  std::uint32_t rejected() const {
    const std::uint64_t sum = std::uint64_t{rejected_invalid} + rejected_non_finite +
                              rejected_out_of_range + rejected_stale + rejected_out_of_order +
                              rejected_future;
    constexpr std::uint64_t kMax = std::numeric_limits<std::uint32_t>::max();
    return static_cast<std::uint32_t>(sum < kMax ? sum : kMax);
  }

  friend constexpr bool operator==(const SensorCounters&, const SensorCounters&) = default;
};

class SensorHealth {
 public:
  // Vets one sample: its time stamp against the stream's history and now_us, then the outcome
  // of the caller's sensor-specific content check. Counts the verdict; on kAccepted, records
  // time_us as the last accepted time. The caller uses the sample only when accepted().
  SampleVerdict vet(std::uint64_t time_us, std::uint64_t now_us, std::uint64_t max_age_us,
                    ContentCheck content) {
    if (time_us > now_us) return count(counters_.rejected_future, SampleVerdict::kRejectedFuture);
    if (examined_any_ && time_us == last_examined_us_) {
      return count(counters_.duplicates, SampleVerdict::kDuplicate);
    }
    if (examined_any_ && time_us < last_examined_us_) {
      return count(counters_.rejected_out_of_order, SampleVerdict::kRejectedOutOfOrder);
    }
    examined_any_ = true;
    last_examined_us_ = time_us;
    if (now_us - time_us > max_age_us) {  // no underflow: time_us <= now_us by rule 1
      return count(counters_.rejected_stale, SampleVerdict::kRejectedStale);
    }
    switch (content) {
      case ContentCheck::kOk: break;
      case ContentCheck::kInvalid:
        return count(counters_.rejected_invalid, SampleVerdict::kRejectedInvalid);
      case ContentCheck::kNonFinite:
        return count(counters_.rejected_non_finite, SampleVerdict::kRejectedNonFinite);
      case ContentCheck::kOutOfRange:
        return count(counters_.rejected_out_of_range, SampleVerdict::kRejectedOutOfRange);
    }
    accepted_any_ = true;
    last_accepted_us_ = time_us;
    return count(counters_.accepted, SampleVerdict::kAccepted);
  }

  // True when a sample was accepted no longer than timeout_us before now_us. False before the
  // first accepted sample, and false when now_us is earlier than the last accepted sample: a
  // clock behind the data is a fault, not a sign of fresh data.
  bool is_fresh(std::uint64_t now_us, std::uint64_t timeout_us) const {
    if (!accepted_any_ || now_us < last_accepted_us_) return false;
    return now_us - last_accepted_us_ <= timeout_us;
  }

  bool has_accepted() const { return accepted_any_; }
  // The time_us of the last accepted sample; 0 before the first (check has_accepted()).
  std::uint64_t last_accepted_us() const { return last_accepted_us_; }
  const SensorCounters& counters() const { return counters_; }

  // A new mission: forgets the history and zeroes the counters.
  void reset() { *this = SensorHealth{}; }

 private:
  static SampleVerdict count(std::uint32_t& counter, SampleVerdict verdict) {
    saturating_increment(counter);
    return verdict;
  }

  SensorCounters counters_{};
  std::uint64_t last_examined_us_ = 0;
  std::uint64_t last_accepted_us_ = 0;
  bool examined_any_ = false;
  bool accepted_any_ = false;
};

}  // namespace cpt::sensing
