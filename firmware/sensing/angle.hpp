#pragma once
// Angles in the world frame (counter-clockwise from +x, radians), normalised to (-pi, pi].
//
// Why the half-open interval: a direction must have exactly one representation, or two equal
// directions compare unequal (and a trace diffs differently from run to run). atan2 returns
// -pi for a vector pointing west with a tiny negative (or -0.0) y; that is the same direction
// as +pi, so -pi is folded onto +pi.
#include <cmath>
#include <numbers>

namespace cpt::sensing {

// The direction of (x, y) in (-pi, pi]. Precondition: not both zero and both finite (the
// callers check the vector's length first; atan2(0, 0) would give an arbitrary 0).
inline double direction_rad(double x, double y) {
  const double a = std::atan2(y, x);
  return a <= -std::numbers::pi ? std::numbers::pi : a;
}

// Any finite angle mapped to (-pi, pi]. Non-finite input is returned unchanged (NaN stays
// NaN, so the caller's own finiteness check still catches it).
inline double normalize_angle_rad(double a) {
  if (!std::isfinite(a)) return a;
  const double r = std::remainder(a, 2.0 * std::numbers::pi);  // exact, in [-pi, pi]
  return r <= -std::numbers::pi ? std::numbers::pi : r;
}

}  // namespace cpt::sensing
