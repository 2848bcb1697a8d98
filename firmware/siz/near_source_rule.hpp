#pragma once
// The near-source rule (not in the paper): one sample so concentrated that its filament can
// only be seconds old declares the source, without waiting for SIZ_F's LCDPs.
//
// Why it is sound: a filament dilutes as it ages (in the filament model its size grows
// linearly with age, R^2 = R0^2 + g t; in real turbulent dispersion it grows faster still),
// so a concentration above `concentration` can only come from a filament released a few
// seconds ago, which the current has carried at most a few metres from the source. The
// declared point is the sample's position moved `upflow_shift_m` up-flow: about the distance
// the current carried such a filament.
//
// What it costs: the threshold is in the fluorometer's units, so, like the detector's, it
// depends on the source's strength and must be calibrated for it. With concentration = 0
// (the default) the rule is off and SIZ_F alone declares, as in the paper.
#include <cstdint>

#include "hal/status.hpp"
#include "hal/vec2.hpp"

namespace cpt::siz {

struct NearSourceParams {
  double concentration = 0.0;  // detector units; 0 turns the rule off
  double upflow_shift_m = 0.0;

  static constexpr double kMaxShift_m = 100.0;

  bool enabled() const { return concentration > 0.0; }
  // kInvalidArgument unless both are finite, concentration >= 0 and
  // 0 <= upflow_shift_m <= kMaxShift_m.
  hal::Status validate() const;
};

class NearSourceRule {
 public:
  // kInvalidArgument (parameters unchanged) for invalid parameters.
  hal::Status configure(const NearSourceParams& params);
  const NearSourceParams& params() const { return params_; }

  // One accepted sample, taken at position_m while the flow came from upflow_rad. True when
  // the rule is on and the sample is above its threshold; source_m is then the declared point.
  // A non-finite position or direction declares nothing and is counted.
  bool evaluate(double concentration, hal::Vec2 position_m, double upflow_rad,
                hal::Vec2& source_m);

  std::uint32_t rejected_non_finite() const { return rejected_non_finite_; }

 private:
  NearSourceParams params_{};
  std::uint32_t rejected_non_finite_ = 0;
};

}  // namespace cpt::siz
