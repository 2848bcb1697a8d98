#pragma once
// Steering through a moving water mass: the heading that makes the vehicle's track over
// ground point along `track_rad` when the water moves at `current_mps` and the vehicle does
// `speed_mps` through the water (the crab angle). Without it a 1 m/s cross-current bends a
// 2 m/s vehicle's lanes into curves and sets it far off its cloverleaf.
//
// Ground velocity = water-relative velocity + current. Split the current along (c_a) and
// across (c_x) the desired track d: the water-relative velocity must cancel c_x and may use
// the rest of its speed along d, so v = -c_x n + sqrt(V^2 - c_x^2) d. When the cross-current
// is faster than the vehicle, the best it can do is to head straight into it.
#include <cmath>

#include "firmware/guidance/angles.hpp"
#include "hal/vec2.hpp"

namespace cpt::guidance {

inline double crab_heading(double track_rad, hal::Vec2 current_mps, double speed_mps) {
  if (!hal::is_finite(current_mps) || !std::isfinite(speed_mps) || speed_mps <= 0.0) {
    return track_rad;
  }
  const hal::Vec2 d = unit(track_rad);
  const hal::Vec2 n{-d.y, d.x};
  const double across = hal::dot(current_mps, n);
  if (std::abs(across) >= speed_mps) {
    return std::atan2(-across * n.y, -across * n.x);
  }
  const double along = std::sqrt(speed_mps * speed_mps - across * across);
  const hal::Vec2 v = along * d - across * n;
  return std::atan2(v.y, v.x);
}

}  // namespace cpt::guidance
