#pragma once
// The vehicle's compass reads a constant bias counter-clockwise of the true heading
// (navigation.heading_bias_deg). Whatever is rotated to the world frame with it comes out
// turned by that bias: the DVL's velocities (dvl.cpp), and so the track that dead reckoning
// integrates from them (navigation.cpp).
#include <cmath>

#include "hal/vec2.hpp"

namespace cpt::sim {

// A world-frame vector as the biased compass places it: turned counter-clockwise by bias_rad,
// and exactly `v` (the same bits) when there is no bias.
inline hal::Vec2 seen_through_compass(hal::Vec2 v, double bias_rad) {
  if (bias_rad == 0.0) return v;
  const double c = std::cos(bias_rad), s = std::sin(bias_rad);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}

}  // namespace cpt::sim
