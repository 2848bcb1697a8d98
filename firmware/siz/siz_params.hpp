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
