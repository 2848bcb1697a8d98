#include "firmware/siz/near_source_rule.hpp"

#include <cmath>

#include "firmware/sensing/counter.hpp"
#include "firmware/siz/upflow_shift.hpp"

namespace cpt::siz {

hal::Status NearSourceParams::validate() const {
  if (!std::isfinite(concentration) || concentration < 0.0) return hal::Status::kInvalidArgument;
  if (!std::isfinite(upflow_shift_m) || upflow_shift_m < 0.0 || upflow_shift_m > kMaxShift_m) {
    return hal::Status::kInvalidArgument;
  }
  if (confirm_samples < 1 || confirm_samples > kMaxConfirmSamples) {
    return hal::Status::kInvalidArgument;
  }
  return hal::Status::kOk;
}

hal::Status NearSourceRule::configure(const NearSourceParams& params) {
  if (!hal::ok(params.validate())) return hal::Status::kInvalidArgument;
  params_ = params;
  above_in_a_row_ = 0;
  return hal::Status::kOk;
}

bool NearSourceRule::evaluate(double concentration, hal::Vec2 position_m, bool upflow_known,
                              double upflow_rad, hal::Vec2& source_m) {
  if (!params_.enabled()) return false;
  const bool direction_ok = !upflow_known || std::isfinite(upflow_rad);
  if (!std::isfinite(concentration) || !hal::is_finite(position_m) || !direction_ok) {
    above_in_a_row_ = 0;
    sensing::saturating_increment(rejected_non_finite_);
    return false;
  }
  if (!(concentration > params_.concentration)) {
    above_in_a_row_ = 0;
    return false;
  }
  if (above_in_a_row_ < params_.confirm_samples) ++above_in_a_row_;
  if (above_in_a_row_ < params_.confirm_samples) return false;
  source_m = moved_upflow(position_m, upflow_known, upflow_rad, params_.upflow_shift_m);
  return true;
}

}  // namespace cpt::siz
