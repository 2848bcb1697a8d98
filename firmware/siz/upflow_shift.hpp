#pragma once
// A point moved shift_m up-flow, along upflow_rad: how the near-source rule and SIZ_F's peak
// anchor place the source ahead of the sample they declare on. With no known direction, the
// point itself (there is nothing to shift along).
#include "firmware/guidance/angles.hpp"
#include "hal/vec2.hpp"

namespace cpt::siz {

inline hal::Vec2 moved_upflow(hal::Vec2 point_m, bool upflow_known, double upflow_rad,
                              double shift_m) {
  return upflow_known ? point_m + shift_m * guidance::unit(upflow_rad) : point_m;
}

}  // namespace cpt::siz
