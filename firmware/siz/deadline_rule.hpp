#pragma once
// The deadline rule (not in the paper): a mission about to run out of time reports its best
// estimate of the source instead of nothing.
//
// Why: at T_max the paper's vehicle gives up and goes home as an "over-time" run, even when
// it has been circling the source for minutes and holds four or five LCDPs around it, one
// short of SIZ_F's N_ini. In simulation about half the over-time runs are such near misses.
// `lead_s` seconds before T_max the rule declares from what the mission has, provided one of
// its detections was stronger than `min_concentration` (it came near the source at least once):
//   1. SIZ_F on every LCDP held, with N_ini = N_min = 1 and no hold: the same clustering
//      (drop the farthest from the mean while it is beyond eps_F) and the same point, but
//      from however few LCDPs there are; then SIZ_F's peak anchor as usual;
//   2. with no LCDP (or no valid flow direction to rank them in), the strongest detection
//      peak held, moved the peak anchor's shift up-flow (as the anchor moves its peak);
//   3. with no detection above min_concentration, nothing: the run ends over-time as before.
// The declaration says which rule made it (DeclaredBy::kDeadline), so a user can weigh it: it
// is a last estimate, less sure than SIZ_F's or the near-source rule's. lead_s = 0 (the
// default) turns the rule off, as in the paper. The application tries it at every control
// step from T_max - lead_s until something is declared or the search ends.
#include <cmath>
#include <cstddef>

#include "firmware/siz/detection_peaks.hpp"
#include "firmware/siz/lcdp_queue.hpp"
#include "firmware/siz/siz_f.hpp"
#include "firmware/siz/upflow_shift.hpp"
#include "hal/status.hpp"
#include "hal/vec2.hpp"

namespace cpt::siz {

struct DeadlineParams {
  double lead_s = 0.0;  // declare this long before T_max; 0 turns the rule off
  // Declare only when the strongest detection held is above this (detector units): a mission
  // whose every contact was faint never came near the source's young plume, and its LCDPs
  // lie wherever it lost an old one. 0: no such condition.
  double min_concentration = 0.0;

  static constexpr double kMaxLead_s = 3600.0;

  bool enabled() const { return lead_s > 0.0; }
  // kInvalidArgument unless 0 <= lead_s <= kMaxLead_s (NaN too). That the lead is shorter
  // than T_max is PayloadParams' check: it ties two modules' parameters.
  hal::Status validate() const {
    const bool lead_ok = lead_s >= 0.0 && lead_s <= kMaxLead_s;
    const bool concentration_ok = min_concentration >= 0.0 && std::isfinite(min_concentration);
    return lead_ok && concentration_ok ? hal::Status::kOk : hal::Status::kInvalidArgument;
  }
};

// How the deadline estimate was made.
enum class DeadlineBasis : unsigned char {
  kNone,       // no detection peak (or none above min_concentration): nothing to declare
  kLcdps,      // SIZ_F on the LCDPs held, relaxed to N_ini = N_min = 1
  kPeakOnly,   // no LCDP: the strongest detection peak, moved up-flow
};

// The deadline estimate (steps 1-3 above) from the mission's SIZ_F (whose eps_F, endpoint
// shift, cross-flow mean and peak anchor it keeps), its LCDPs and detection peaks.
// flow_dir_rad: the direction SIZ_F ranks in (the one its own evaluations use). source_m is
// written only when the basis is not kNone. Bounded: one SIZ_F evaluation and two passes
// over the peaks.
template <std::size_t QueueCapacity, std::size_t PeakCapacity>
DeadlineBasis deadline_estimate(const DeadlineParams& params, SizF<QueueCapacity>& siz,
                                const LcdpQueue<QueueCapacity>& lcdps,
                                const DetectionPeaks<PeakCapacity>& peaks, double flow_dir_rad,
                                hal::Vec2& source_m) {
  DetectionPeak strongest{};
  if (!peaks.strongest(strongest) || !(strongest.concentration > params.min_concentration)) {
    return DeadlineBasis::kNone;
  }
  const SizParams& p = siz.params();
  const SizResult r = siz.evaluate_relaxed(lcdps, flow_dir_rad);
  if (r.declared) {
    source_m = r.source_m;
    if (p.anchor_radius_m > 0.0) {
      // Not anchored (no peak that close): SIZ_F's point stands.
      (void)anchor_to_peak(peaks, p.anchor_radius_m, p.anchor_shift_m, source_m);
    }
    return DeadlineBasis::kLcdps;
  }
  source_m = moved_upflow(strongest.position_m, strongest.upflow_known, strongest.upflow_rad,
                          p.anchor_shift_m);
  return DeadlineBasis::kPeakOnly;
}

}  // namespace cpt::siz
