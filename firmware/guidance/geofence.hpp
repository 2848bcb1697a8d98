#pragma once
// The rectangle the vehicle may be sent into: the operation area enlarged to contain home.
// Every goal the guidance steers toward is clamped into it, so no set-point can send the
// vehicle out of the area it was cleared to work in.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "firmware/sensing/counter.hpp"
#include "hal/status.hpp"
#include "hal/vec2.hpp"

namespace cpt::guidance {

struct Rect {
  hal::Vec2 min_m;
  hal::Vec2 max_m;
};

// The largest |x| and |y| of a point a mission names (the operation area's corners, home, a
// suspected source), in metres from the world frame's origin: 1000 km, far beyond any
// survey, and small enough that every sum, difference and projection the planners form of
// such points and the (at most 1000 m) lengths is finite and exact to well under a
// millimetre. Finiteness alone is not enough: an area of +-1.5e308 m passes it, and its
// width, or a lane's projection, overflows to infinity.
inline constexpr double kMaxCoordinate_m = 1e6;

// Whether both coordinates of `p` are within kMaxCoordinate_m of the origin (false for a
// non-finite point).
inline bool within_reach(hal::Vec2 p) {
  return std::abs(p.x) <= kMaxCoordinate_m && std::abs(p.y) <= kMaxCoordinate_m;
}

// Whether `p` lies in `r`, edges included (false for a non-finite point).
inline bool contains(const Rect& r, hal::Vec2 p) {
  return p.x >= r.min_m.x && p.x <= r.max_m.x && p.y >= r.min_m.y && p.y <= r.max_m.y;
}

// The point of `r` nearest `p`.
inline hal::Vec2 clamp_into(const Rect& r, hal::Vec2 p) {
  return {std::clamp(p.x, r.min_m.x, r.max_m.x), std::clamp(p.y, r.min_m.y, r.max_m.y)};
}

// `r` shrunk by `margin_m` on every side (the caller checks that something is left).
inline Rect inset(const Rect& r, double margin_m) {
  return {{r.min_m.x + margin_m, r.min_m.y + margin_m},
          {r.max_m.x - margin_m, r.max_m.y - margin_m}};
}

class Geofence {
 public:
  // kInvalidArgument for a non-finite or empty area, a negative or non-finite margin.
  hal::Status configure(Rect operation_area, hal::Vec2 home_m, double margin_m) {
    if (!hal::is_finite(operation_area.min_m) || !hal::is_finite(operation_area.max_m) ||
        !hal::is_finite(home_m) || !std::isfinite(margin_m) || margin_m < 0.0 ||
        operation_area.min_m.x >= operation_area.max_m.x ||
        operation_area.min_m.y >= operation_area.max_m.y) {
      return hal::Status::kInvalidArgument;
    }
    fence_.min_m = {std::min(operation_area.min_m.x, home_m.x) - margin_m,
                    std::min(operation_area.min_m.y, home_m.y) - margin_m};
    fence_.max_m = {std::max(operation_area.max_m.x, home_m.x) + margin_m,
                    std::max(operation_area.max_m.y, home_m.y) + margin_m};
    area_ = operation_area;
    return hal::Status::kOk;
  }

  bool contains(hal::Vec2 p) const {
    return guidance::contains(fence_, p);
  }

  // The nearest point of the fence; counts the clamps it had to make.
  hal::Vec2 clamp(hal::Vec2 p) {
    const hal::Vec2 q = clamp_into(fence_, p);
    if (!(q == p)) sensing::saturating_increment(clamps_);
    return q;
  }

  const Rect& fence() const { return fence_; }
  const Rect& operation_area() const { return area_; }
  std::uint32_t clamps() const { return clamps_; }

 private:
  Rect fence_{{0.0, 0.0}, {0.0, 0.0}};
  Rect area_{{0.0, 0.0}, {0.0, 0.0}};
  std::uint32_t clamps_ = 0;
};

}  // namespace cpt::guidance
