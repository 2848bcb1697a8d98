#pragma once
// Angle helpers. Angles are radians, counter-clockwise from +x (east).
#include <cmath>
#include <numbers>

#include "hal/vec2.hpp"

namespace cpt::guidance {

// a wrapped into (-pi, pi]. Bounded: fmod, not a loop.
inline double wrap_pi(double a) {
  double w = std::fmod(a + std::numbers::pi, 2.0 * std::numbers::pi);
  if (w <= 0.0) w += 2.0 * std::numbers::pi;
  return w - std::numbers::pi;
}

inline hal::Vec2 unit(double angle_rad) { return {std::cos(angle_rad), std::sin(angle_rad)}; }

inline double bearing(hal::Vec2 from, hal::Vec2 to) {
  return std::atan2(to.y - from.y, to.x - from.x);
}

}  // namespace cpt::guidance
