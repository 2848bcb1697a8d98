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
inline double rad_to_degrees(double rad) { return rad * 180.0 / std::numbers::pi; }
inline double us_to_seconds(std::uint64_t us) { return static_cast<double>(us) * 1e-6; }
// `s` is already inside the key's range (at most an hour or so), so llround cannot overflow.
inline std::uint64_t seconds_to_us(double s) {
  return static_cast<std::uint64_t>(std::llround(s * 1e6));
}

}  // namespace cpt::config
