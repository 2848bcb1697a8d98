#pragma once
// Parameters of the SIZ_F source-identification algorithm (Kang et al., Table I).
#include <cmath>
#include <cstdint>

#include "hal/status.hpp"

namespace cpt::siz {

struct SizParams {
  // eps_F: the SIZ_F size. LCDPs farther than this from the mean of the kept ones are
  // discarded one at a time. The paper's field runs failed once with eps_F "too small"; these
  // defaults are a starting point for the tuner, not the paper's (it does not publish them).
  double eps_f_m = 5.0;
  // N_ini: no identification is attempted before this many LCDPs were recorded.
  std::uint16_t n_ini = 5;
  // N_min: the cluster must keep at least this many LCDPs to declare a source.
  std::uint16_t n_min = 3;
  // The frame the LCDPs are ranked in to pick the most up-flow one. The paper ranks along the
  // current up-flow direction; in a meandering current that direction swings by tens of
  // degrees from one minute to the next, and a cluster a few metres across then yields
  // whichever LCDP lies on the side the flow happens to come from (5-8 m off the source in
  // simulation). With mean_flow_frame the application ranks along the circular mean of the
  // up-flow directions recorded with the LCDPs instead: the flow's axis over the time the
  // LCDPs span. false is the paper's current frame.
  bool mean_flow_frame = true;
  // Extrapolation of the declared point past the most up-flow kept LCDP (not in the paper,
  // whose rule is endpoint_gap_fraction = 0). Every LCDP is a last detection, and detections
  // exist only down-flow of the source, so the most up-flow of K kept LCDPs falls short of the
  // source on average: for K points spread uniformly over a stretch of plume ending at the
  // source, by one mean spacing, (first - last along the flow) / (K - 1). SIZ_F moves the
  // declared point up-flow (along the ranking frame) by endpoint_gap_fraction times that
  // spacing, at most endpoint_max_shift_m. The LCDPs crowd near the source rather than spread
  // uniformly, so the unbiased fraction for the uniform case, 1, overshoots; see the scenario's
  // default for the value chosen in simulation. The bound keeps a loose cluster (a spacing of
  // several metres) from carrying the point far from every LCDP.
  double endpoint_gap_fraction = 0.0;
  double endpoint_max_shift_m = 2.0;
  // Hold the declaration while the front advances (not in the paper, whose rule is false):
  // no source is declared while the newest LCDP is the most up-flow kept one. A tracer still
  // approaching the source records each LCDP ahead of the last; one circling the source
  // records them around it. So the front is declared only once a later LCDP has fallen
  // behind it (kFrontAdvancing until then). One LCDP alone is always the front.
  bool hold_while_front_advances = false;
  // The declared point's cross-flow coordinate (not in the paper, whose rule is 1): the mean
  // cross-flow coordinate of the first cross_flow_front_count kept LCDPs in the ranking (all
  // of them when fewer are kept). The front LCDP alone is one sample of where the vehicle
  // happened to lose the plume: its cross-flow position scatters by the width the tracer
  // zigzags over (a median 1.5 m off the source in simulation), while the next LCDPs behind
  // it lie within a few metres of the source too. Averaging a few of them cuts that scatter;
  // averaging many brings in LCDPs far down-flow, where the meander has carried the plume
  // sideways. The along-flow coordinate stays the front's (plus the endpoint shift).
  std::uint16_t cross_flow_front_count = 1;
  // The peak anchor (not in the paper, whose rule is anchor_radius_m = 0): the application
  // moves the declared point to the strongest detection made within anchor_radius_m of it,
  // plus anchor_shift_m up-flow (along the flow direction of that detection's time). See
  // DetectionPeaks for why. 0 turns it off; with no detection that close the point stays.
  double anchor_radius_m = 0.0;
  double anchor_shift_m = 0.0;

  static constexpr double kMaxEpsF_m = 1000.0;  // larger than any operation area we fly
  static constexpr double kMaxGapFraction = 2.0;
  static constexpr double kMaxShift_m = 100.0;  // endpoint_max_shift_m, anchor_shift_m
  static constexpr double kMaxAnchorRadius_m = 1000.0;

  // kInvalidArgument unless eps_F is finite, 0 < eps_F <= kMaxEpsF_m, 1 <= N_min <= N_ini,
  // 0 <= endpoint_gap_fraction <= kMaxGapFraction, 0 <= endpoint_max_shift_m <= kMaxShift_m
  // cross_flow_front_count >= 1, 0 <= anchor_radius_m <= kMaxAnchorRadius_m and
  // 0 <= anchor_shift_m <= kMaxShift_m.
  hal::Status validate() const {
    if (!std::isfinite(eps_f_m) || eps_f_m <= 0.0 || eps_f_m > kMaxEpsF_m) {
      return hal::Status::kInvalidArgument;
    }
    if (n_min < 1 || n_min > n_ini) return hal::Status::kInvalidArgument;
    if (!(endpoint_gap_fraction >= 0.0 && endpoint_gap_fraction <= kMaxGapFraction)) {
      return hal::Status::kInvalidArgument;  // also NaN
    }
    if (!(endpoint_max_shift_m >= 0.0 && endpoint_max_shift_m <= kMaxShift_m)) {
      return hal::Status::kInvalidArgument;
    }
    if (cross_flow_front_count < 1) return hal::Status::kInvalidArgument;
    if (!(anchor_radius_m >= 0.0 && anchor_radius_m <= kMaxAnchorRadius_m)) {
      return hal::Status::kInvalidArgument;
    }
    if (!(anchor_shift_m >= 0.0 && anchor_shift_m <= kMaxShift_m)) {
      return hal::Status::kInvalidArgument;
    }
    return hal::Status::kOk;
  }
};

}  // namespace cpt::siz
