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
// depends on the source's strength and must be calibrated for it. A declaration is final, so
// one spurious sample that passes the detector's checks would end the search at the wrong
// place: `confirm_samples` consecutive samples above the threshold can be required (in
// simulation a genuine peak is often one 10 Hz sample, so 2 costs declarations; see the
// scenario's default). With concentration = 0 (the default) the rule is off and SIZ_F alone
// declares, as in the paper.
#include <cstdint>

#include "hal/status.hpp"
#include "hal/vec2.hpp"

namespace cpt::siz {

struct NearSourceParams {
  double concentration = 0.0;  // detector units; 0 turns the rule off
  double upflow_shift_m = 0.0;
  std::uint8_t confirm_samples = 1;  // consecutive samples above the threshold that declare

  static constexpr double kMaxShift_m = 100.0;
  static constexpr std::uint8_t kMaxConfirmSamples = 20;

  bool enabled() const { return concentration > 0.0; }
  // kInvalidArgument unless both numbers are finite, concentration >= 0,
  // 0 <= upflow_shift_m <= kMaxShift_m and 1 <= confirm_samples <= kMaxConfirmSamples.
  hal::Status validate() const;
};

class NearSourceRule {
 public:
  // kInvalidArgument (parameters unchanged) for invalid parameters.
  hal::Status configure(const NearSourceParams& params);
  const NearSourceParams& params() const { return params_; }

  // One accepted sample, taken at position_m. True when the rule is on and this sample
  // completes a run of confirm_samples consecutive samples above the threshold; source_m is
  // then the declared point: this sample's position moved upflow_shift_m toward upflow_rad,
  // or the position itself when upflow_known is false (no direction to shift along).
  // A non-finite concentration, position or direction declares nothing, breaks the run and
  // is counted.
  bool evaluate(double concentration, hal::Vec2 position_m, bool upflow_known, double upflow_rad,
                hal::Vec2& source_m);
  std::uint32_t rejected_non_finite() const { return rejected_non_finite_; }
  // A sample the rule was not given (refused by the detector, taken without a position, or
  // outside a search): the count starts again at the next sample above the threshold.
  void break_run() { above_in_a_row_ = 0; }

 private:
  NearSourceParams params_{};
  std::uint8_t above_in_a_row_ = 0;
  std::uint32_t rejected_non_finite_ = 0;
};

}  // namespace cpt::siz
