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

  static constexpr double kMaxEpsF_m = 1000.0;  // larger than any operation area we fly

  // kInvalidArgument unless eps_F is finite, 0 < eps_F <= kMaxEpsF_m and 1 <= N_min <= N_ini.
  hal::Status validate() const {
    if (!std::isfinite(eps_f_m) || eps_f_m <= 0.0 || eps_f_m > kMaxEpsF_m) {
      return hal::Status::kInvalidArgument;
    }
    if (n_min < 1 || n_min > n_ini) return hal::Status::kInvalidArgument;
    return hal::Status::kOk;
  }
};

}  // namespace cpt::siz
