#pragma once
// All LCDPs of a mission, in recording order, in a ring of compile-time capacity.
//
// Full-queue policy: the oldest LCDP is overwritten, and the event is counted. Why the oldest:
// SIZ_F looks for the cluster of LCDPs the vehicle leaves around the source as it repeatedly
// overshoots it; that cluster forms late in a mission, while the early LCDPs lie far down the
// plume and are the first ones SIZ_F would discard. Refusing the newest instead would freeze
// the estimate just when it becomes informative. The queue stays full after an overwrite, so
// N_all >= N_ini still holds for SizF.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "firmware/sensing/angle.hpp"
#include "firmware/sensing/counter.hpp"
#include "firmware/siz/lcdp.hpp"
#include "firmware/siz/overwriting_ring.hpp"
#include "hal/status.hpp"
#include "hal/vec2.hpp"

namespace cpt::siz {

enum class [[nodiscard]] PushResult : std::uint8_t {
  kStored,                // appended
  kStoredOverwroteOldest, // appended; the queue was full, its oldest entry is gone
  kRejectedNonFinite,     // a NaN or infinite coordinate or direction: not stored
};

template <std::size_t Capacity = 128>
class LcdpQueue {
 public:
  static constexpr std::size_t kCapacity = Capacity;

  // Records an LCDP; the queue assigns its sequence number.
  PushResult push(hal::Vec2 position_m, std::uint64_t time_us, double upflow_rad) {
    if (!hal::is_finite(position_m) || !std::isfinite(upflow_rad)) {
      sensing::saturating_increment(rejected_non_finite_);
      return PushResult::kRejectedNonFinite;
    }
    const bool overwrote = ring_.push(Lcdp{position_m, time_us, upflow_rad, next_sequence_++});
    return overwrote ? PushResult::kStoredOverwroteOldest : PushResult::kStored;
  }

  // The i-th held LCDP, 0 = oldest. Precondition: i < size() (checked: an out-of-range index
  // returns the newest entry rather than reading outside the ring).
  const Lcdp& at(std::size_t i) const { return ring_.at(i); }

  std::size_t size() const { return ring_.size(); }
  bool empty() const { return ring_.empty(); }
  bool full() const { return ring_.full(); }
  std::uint32_t recorded() const { return next_sequence_; }  // ever stored, since clear()
  std::uint32_t overwritten() const { return ring_.overwritten(); }
  std::uint32_t rejected_non_finite() const { return rejected_non_finite_; }

  // The circular mean of the up-flow directions recorded with the held LCDPs, in (-pi, pi]:
  // the flow's axis over the time they span. kNoData when the queue is empty or when the
  // directions nearly cancel (their mean resultant shorter than kMinMeanResultant), where no
  // axis is meaningful; `out` is then untouched.
  static constexpr double kMinMeanResultant = 0.1;
  hal::Status mean_upflow_rad(double& out) const {
    double sx = 0.0;
    double sy = 0.0;
    const std::size_t count = size();
    for (std::size_t i = 0; i < count; ++i) {
      const double a = at(i).upflow_rad;
      sx += std::cos(a);
      sy += std::sin(a);
    }
    const double n = static_cast<double>(count);
    // hal::norm, not std::hypot: the same bits on every target (sensing/flow_estimator.cpp).
    if (count == 0 || hal::norm({sx, sy}) < kMinMeanResultant * n) return hal::Status::kNoData;
    out = sensing::direction_rad(sx, sy);  // folds atan2's -pi onto +pi
    return hal::Status::kOk;
  }

  // A new mission: forgets every LCDP and resets the counters.
  void clear() { *this = LcdpQueue{}; }

 private:
  OverwritingRing<Lcdp, Capacity> ring_;
  std::uint32_t next_sequence_ = 0;
  std::uint32_t rejected_non_finite_ = 0;
};

}  // namespace cpt::siz
