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
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "firmware/sensing/counter.hpp"
#include "firmware/siz/overwriting_ring.hpp"
#include "firmware/siz/upflow_shift.hpp"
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
      DetectionPeak& newest = ring_.at(ring_.size() - 1);  // the run's slot
      if (sample.concentration > newest.concentration) newest = sample;
      return;
    }
    in_run_ = true;
    (void)ring_.push(sample);  // an overwrite is counted by the ring
  }

  // A sample the application could not place (no fresh navigation): the plume may have been
  // left meanwhile, so the current run ends.
  void end_run() { in_run_ = false; }

  // The strongest held peak within radius_m of point_m (ties: the older); false when none.
  bool strongest_within(hal::Vec2 point_m, double radius_m, DetectionPeak& out) const {
    // Written so that a NaN point or radius finds nothing rather than everything.
    return strongest_where(
        [&](const DetectionPeak& p) { return hal::norm(p.position_m - point_m) <= radius_m; },
        out);
  }

  // The strongest held peak (ties: the older); false when none is held.
  bool strongest(DetectionPeak& out) const {
    return strongest_where([](const DetectionPeak&) { return true; }, out);
  }

  std::size_t size() const { return ring_.size(); }
  std::uint32_t overwritten() const { return ring_.overwritten(); }
  std::uint32_t rejected_non_finite() const { return rejected_non_finite_; }

 private:
  // The strongest held peak that `eligible` accepts (ties: the older); false when none.
  template <typename Eligible>
  bool strongest_where(Eligible eligible, DetectionPeak& out) const {
    bool found = false;
    for (std::size_t i = 0; i < ring_.size(); ++i) {
      const DetectionPeak& p = ring_.at(i);
      if (!eligible(p)) continue;
      if (!found || p.concentration > out.concentration) out = p;
      found = true;
    }
    return found;
  }

  OverwritingRing<DetectionPeak, Capacity> ring_;
  bool in_run_ = false;
  std::uint32_t rejected_non_finite_ = 0;
};

// Where a peak puts the source: its position moved shift_m along the up-flow direction of its
// time (not moved when it had none). The peak anchor's and the deadline rule's rule.
inline hal::Vec2 moved_upflow(const DetectionPeak& peak, double shift_m) {
  return moved_upflow(peak.position_m, peak.upflow_known, peak.upflow_rad, shift_m);
}

// SIZ_F's declared point anchored to the strongest detection within radius_m of it, moved
// shift_m along that detection's up-flow direction (not moved when it had none). The point
// itself when no detection lies that close. Returns whether it was anchored.
template <std::size_t Capacity>
bool anchor_to_peak(const DetectionPeaks<Capacity>& peaks, double radius_m, double shift_m,
                    hal::Vec2& point_m) {
  DetectionPeak peak{};
  if (!peaks.strongest_within(point_m, radius_m, peak)) return false;
  point_m = moved_upflow(peak, shift_m);
  return true;
}

}  // namespace cpt::siz
