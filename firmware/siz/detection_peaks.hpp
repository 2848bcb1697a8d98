#pragma once
// The strongest sample of each run of detections, with where it was taken and the up-flow
// direction then: what SIZ_F's peak anchor (SizParams::anchor_radius_m) looks among.
//
// Why the strongest detection: a filament dilutes as it ages, so of the detections made near
// a cluster of LCDPs the strongest came from the youngest filament, the one released nearest
// the source. SIZ_F's own point is an LCDP, where the vehicle *lost* the plume; in simulation
// it falls short of the source, down-flow, by 5-10 m in most of the declarations it gets
// wrong. The strongest detection nearby, moved up-flow by about the distance its filament had
// drifted, is closer on average: it rescues most of those, though in a straighter plume the
// same shift can move a good point a little farther off (see the scenario's default).
//
// One entry per run of consecutive detection samples (the run's strongest), so that one pass
// through the plume takes one slot. Capacity is a compile-time constant; when full, the
// oldest entry is overwritten and the event counted: the newest entries are the ones near
// where the search is now, and the anchor looks only near SIZ_F's point.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "firmware/sensing/counter.hpp"
#include "hal/vec2.hpp"

namespace cpt::siz {

struct DetectionPeak {
  hal::Vec2 position_m;
  double concentration = 0.0;
  bool upflow_known = false;  // a valid flow estimate existed when it was taken
  double upflow_rad = 0.0;    // the last valid up-flow direction then; valid if upflow_known
};

template <std::size_t Capacity = 64>
class DetectionPeaks {
  static_assert(Capacity > 0 && Capacity <= 65535, "capacity must fit a 16-bit count");

 public:
  static constexpr std::size_t kCapacity = Capacity;

  // One accepted, located sample. detection: the detector called it one. A sample that is
  // not a detection ends the current run. A non-finite concentration, position or (known)
  // direction is counted, not stored, and ends the run.
  void note(bool detection, const DetectionPeak& sample) {
    const bool direction_ok = !sample.upflow_known || std::isfinite(sample.upflow_rad);
    if (!std::isfinite(sample.concentration) || !hal::is_finite(sample.position_m) ||
        !direction_ok) {
      sensing::saturating_increment(rejected_non_finite_);
      in_run_ = false;
      return;
    }
    if (!detection) {
      in_run_ = false;
      return;
    }
    if (in_run_) {
      DetectionPeak& newest = ring_[(head_ + count_ - 1) % Capacity];
      if (sample.concentration > newest.concentration) newest = sample;
      return;
    }
    in_run_ = true;
    push(sample);
  }

  // A sample the application could not place (no fresh navigation): the plume may have been
  // left meanwhile, so the current run ends.
  void end_run() { in_run_ = false; }

  // The strongest held peak within radius_m of point_m (ties: the older); false when none.
  bool strongest_within(hal::Vec2 point_m, double radius_m, DetectionPeak& out) const {
    bool found = false;
    for (std::size_t i = 0; i < count_; ++i) {
      const DetectionPeak& p = ring_[(head_ + i) % Capacity];
      // Written so that a NaN point or radius finds nothing rather than everything.
      if (!(hal::norm(p.position_m - point_m) <= radius_m)) continue;
      if (!found || p.concentration > out.concentration) out = p;
      found = true;
    }
    return found;
  }

  std::size_t size() const { return count_; }
  std::uint32_t overwritten() const { return overwritten_; }
  std::uint32_t rejected_non_finite() const { return rejected_non_finite_; }

 private:
  void push(const DetectionPeak& p) {
    if (count_ < Capacity) {
      ring_[(head_ + count_) % Capacity] = p;
      ++count_;
      return;
    }
    ring_[head_] = p;  // the oldest slot becomes the newest
    head_ = (head_ + 1) % Capacity;
    sensing::saturating_increment(overwritten_);
  }

  std::array<DetectionPeak, Capacity> ring_{};
  std::size_t count_ = 0;
  std::size_t head_ = 0;
  bool in_run_ = false;
  std::uint32_t overwritten_ = 0;
  std::uint32_t rejected_non_finite_ = 0;
};

// SIZ_F's declared point anchored to the strongest detection within radius_m of it, moved
// shift_m along that detection's up-flow direction (not moved when it had none). The point
// itself when no detection lies that close. Returns whether it was anchored.
template <std::size_t Capacity>
bool anchor_to_peak(const DetectionPeaks<Capacity>& peaks, double radius_m, double shift_m,
                    hal::Vec2& point_m) {
  DetectionPeak peak{};
  if (!peaks.strongest_within(point_m, radius_m, peak)) return false;
  point_m = peak.position_m;
  if (peak.upflow_known) {
    point_m = point_m + shift_m * hal::Vec2{std::cos(peak.upflow_rad), std::sin(peak.upflow_rad)};
  }
  return true;
}

}  // namespace cpt::siz
