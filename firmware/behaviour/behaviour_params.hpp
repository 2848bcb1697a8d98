#pragma once
// Parameters of the behaviour state machine.
#include <cmath>
#include <cstdint>
#include <numbers>

#include "hal/status.hpp"

namespace cpt::behaviour {

struct BehaviourParams {
  // Track-In lasts this long after each detection, then Track-Out begins.
  double track_in_s = 1.0;
  // lambda: no detection for this long (since the last one) is an LCDP; > track_in_s.
  double lambda_s = 4.0;
  // beta: Track-In heads up-flow offset by this angle, alternating sides.
  double beta_rad = 20.0 * std::numbers::pi / 180.0;
  // Track-Out counter-turns to up-flow offset by this angle, on the other side.
  double cast_rad = 80.0 * std::numbers::pi / 180.0;
  // T_max: past this mission time the vehicle returns home as an over-time run.
  double t_max_s = 1000.0;
  // Abort when navigation has been invalid for this long.
  double navigation_timeout_s = 5.0;

  hal::Status validate() const {
    const bool finite = std::isfinite(track_in_s) && std::isfinite(lambda_s) &&
                        std::isfinite(beta_rad) && std::isfinite(cast_rad) &&
                        std::isfinite(t_max_s) && std::isfinite(navigation_timeout_s);
    if (!finite) return hal::Status::kInvalidArgument;
    if (track_in_s <= 0.0 || lambda_s <= track_in_s || lambda_s > 600.0) {
      return hal::Status::kInvalidArgument;
    }
    if (beta_rad < 0.0 || beta_rad >= std::numbers::pi / 2.0) return hal::Status::kInvalidArgument;
    if (cast_rad <= beta_rad || cast_rad > std::numbers::pi / 2.0) {
      return hal::Status::kInvalidArgument;
    }
    if (t_max_s <= 0.0 || t_max_s > 1.0e6) return hal::Status::kInvalidArgument;
    if (navigation_timeout_s <= 0.0) return hal::Status::kInvalidArgument;
    return hal::Status::kOk;
  }
};

}  // namespace cpt::behaviour
