#pragma once
// Angle helpers. Angles are radians, counter-clockwise from +x (east); an angle is wrapped
// into (-pi, pi] by sensing::normalize_angle_rad (firmware/sensing/angle.hpp), the one
// implementation the firmware and the simulator share.
#include <cmath>

#include "hal/vec2.hpp"

namespace cpt::guidance {

inline hal::Vec2 unit(double angle_rad) { return {std::cos(angle_rad), std::sin(angle_rad)}; }

inline double bearing(hal::Vec2 from, hal::Vec2 to) {
  return std::atan2(to.y - from.y, to.x - from.x);
}

}  // namespace cpt::guidance
