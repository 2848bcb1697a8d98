#pragma once
// How a params file's values map onto the parameter structs' fields: a range's lower bound,
// and the conversions of the file's units (degrees, seconds) into the fields' (radians,
// microseconds). Shared by every reader and writer of the file, so none converts its own way.
#include <cmath>
#include <cstdint>
#include <numbers>

namespace cpt::config {

// Whether a range's lower bound is itself allowed.
enum class Bound { kInclusive, kExclusive };

// The conversions between a file's units and the fields'.
inline double degrees_to_rad(double deg) { return deg * std::numbers::pi / 180.0; }
// The degrees a file holds for `rad`: the double nearest rad * 180 / pi whose
// degrees_to_rad() is `rad` again. rad * 180 / pi itself misses for about one angle in 30
// (37.5 degrees' radians give 37.50000000000001, which reads back an ulp away), and a file
// written from the fields must read back as those fields to the bit. Every radian value a
// file's degrees gave has such a neighbour within an ulp or two; one that none gives (not
// every double is degrees_to_rad of one) gets rad * 180 / pi.
inline double rad_to_degrees(double rad) {
  const double deg = rad * 180.0 / std::numbers::pi;
  if (!std::isfinite(deg) || degrees_to_rad(deg) == rad) return deg;
  constexpr int kMaxUlps = 8;
  double below = deg;
  double above = deg;
  for (int i = 0; i < kMaxUlps; ++i) {
    below = std::nextafter(below, -HUGE_VAL);
    if (degrees_to_rad(below) == rad) return below;
    above = std::nextafter(above, HUGE_VAL);
    if (degrees_to_rad(above) == rad) return above;
  }
  return deg;
}
// Divided, not multiplied by 1e-6 (which is not exact): the result is the double nearest to
// the exact seconds, so 396600000 us print as 396.6, not 396.59999999999997.
inline double us_to_seconds(std::uint64_t us) { return static_cast<double>(us) / 1e6; }
// `s` is already inside the key's range (at most an hour or so), so llround cannot overflow.
inline std::uint64_t seconds_to_us(double s) {
  return static_cast<std::uint64_t>(std::llround(s * 1e6));
}

}  // namespace cpt::config
