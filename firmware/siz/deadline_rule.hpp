#pragma once
// The deadline rule (not in the paper): a mission about to run out of time reports its best
// estimate of the source instead of nothing.
//
// Why: at T_max the paper's vehicle gives up and goes home as an "over-time" run, even when
// it has been circling the source for minutes and holds four or five LCDPs around it, one
// short of SIZ_F's N_ini. In simulation about half the over-time runs are such near misses.
// `lead_s` seconds before T_max the rule declares from what the mission has, provided one of
// its detections was stronger than `min_concentration` (it came near the source's young
// plume at least once):
//   1. SIZ_F on every LCDP held, with N_ini = N_min = 1 and no hold: the same clustering
//      (drop the farthest from the mean while it is beyond eps_F) and the same point, but
//      from however few LCDPs there are; then SIZ_F's peak anchor as usual. This point
//      counts only if a detection above min_concentration lies near it (within the anchor's
//      radius): a cluster of LCDPs where the vehicle only ever lost faint contacts is not
//      evidence of the source;
//   2. otherwise (no LCDP, none supported, or no valid flow direction to rank them in), the
//      strongest detection, moved the peak anchor's shift up-flow (as the anchor moves its
//      peak);
//   3. with no detection above min_concentration, nothing: the run ends over-time as before.
// "Detection" here means the detection peaks held (DetectionPeaks: the strongest sample of
// each of the last 64 runs of detections). The declaration says which rule made it
// (DeclaredBy::kDeadline), so a user can weigh it: it is a last estimate, less sure than
// SIZ_F's or the near-source rule's. lead_s = 0 (the default) turns the rule off, as in the
// paper; a lead shorter than the control period (0.1 s) fires on the last control step within
// T_max (the T_max step itself when T_max is on the control grid), which the behaviour machine
// still takes (a declaration outranks T_max). The application tries the rule at every control
// step from T_max - lead_s, or that last step if it comes first, until something is declared
// or the search ends.
#include <cstddef>
#include <cstdint>

#include "firmware/siz/detection_peaks.hpp"
#include "firmware/siz/lcdp_queue.hpp"
#include "firmware/siz/siz_f.hpp"
#include "hal/status.hpp"
#include "hal/vec2.hpp"

namespace cpt::siz {

struct DeadlineParams {
  double lead_s = 0.0;  // declare this long before T_max; 0 turns the rule off
  // Declare only on a detection above this (detector units): near SIZ_F's point, or else the
  // strongest held. A mission whose every contact was faint never came near the source's
  // young plume, and its LCDPs lie wherever it lost an old one. 0: any detection.
  double min_concentration = 0.0;

  static constexpr double kMaxLead_s = 3600.0;
  static constexpr double kMaxConcentration = 1e30;  // the params file's bound for thresholds

  bool enabled() const { return lead_s > 0.0; }
  // kInvalidArgument unless 0 <= lead_s <= kMaxLead_s and 0 <= min_concentration <=
  // kMaxConcentration (NaN neither). That the lead is shorter than T_max is PayloadParams'
  // check: it ties two modules' parameters.
  hal::Status validate() const {
    const bool lead_ok = lead_s >= 0.0 && lead_s <= kMaxLead_s;
    const bool concentration_ok =
        min_concentration >= 0.0 && min_concentration <= kMaxConcentration;
    return lead_ok && concentration_ok ? hal::Status::kOk : hal::Status::kInvalidArgument;
  }
};

// How the deadline estimate was made.
enum class DeadlineBasis : std::uint8_t {
  kNone,      // no detection above min_concentration: nothing to declare
  kLcdps,     // SIZ_F on the LCDPs held, relaxed to N_ini = N_min = 1
  kPeakOnly,  // the strongest detection, moved up-flow
};

constexpr const char* to_string(DeadlineBasis b) {
  switch (b) {
    case DeadlineBasis::kNone: return "none";
    case DeadlineBasis::kLcdps: return "lcdps";
    case DeadlineBasis::kPeakOnly: return "peak_only";
  }
  return "unknown";
}

struct DeadlineEstimate {
  DeadlineBasis basis = DeadlineBasis::kNone;
  hal::Vec2 source_m{};   // the point to declare; valid unless basis is kNone
  bool anchored = false;  // kLcdps: SIZ_F's point was moved by the peak anchor
};

// The deadline estimate (steps 1-3 above) from the mission's SIZ_F (whose eps_F, endpoint
// shift, cross-flow mean and peak anchor it keeps), its LCDPs and detection peaks.
// flow_dir_rad: the direction SIZ_F ranks in (the one its own evaluations use). SIZ_F's
// point counts only where a detection above min_concentration supports it: the strongest
// within the peak anchor's radius of it (within eps_F with the anchor off); otherwise the
// strongest detection of all, moved up-flow, is the estimate. Bounded: one SIZ_F evaluation
// and three passes over the peaks.
template <std::size_t QueueCapacity, std::size_t PeakCapacity>
DeadlineEstimate deadline_estimate(const DeadlineParams& params, SizF<QueueCapacity>& siz,
                                   const LcdpQueue<QueueCapacity>& lcdps,
                                   const DetectionPeaks<PeakCapacity>& peaks,
                                   double flow_dir_rad) {
  DeadlineEstimate e;
  DetectionPeak strongest{};
  if (!peaks.strongest(strongest) || !(strongest.concentration > params.min_concentration)) {
    return e;
  }
  const SizParams& p = siz.params();
  const SizResult r = siz.evaluate_relaxed(lcdps, flow_dir_rad);
  const bool anchor_on = p.anchor_radius_m > 0.0;
  DetectionPeak support{};
  if (r.declared &&
      peaks.strongest_within(r.source_m, anchor_on ? p.anchor_radius_m : p.eps_f_m, support) &&
      support.concentration > params.min_concentration) {
    e.basis = DeadlineBasis::kLcdps;
    e.source_m = r.source_m;
    if (anchor_on) {
      // The anchor's own rule: the strongest detection within its radius, moved up-flow.
      e.source_m = moved_upflow(support, p.anchor_shift_m);
      e.anchored = true;
    }
    return e;
  }
  e.basis = DeadlineBasis::kPeakOnly;
  e.source_m = moved_upflow(strongest, p.anchor_shift_m);
  return e;
}

}  // namespace cpt::siz
