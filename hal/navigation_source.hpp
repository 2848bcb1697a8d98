#pragma once
// The vehicle's own navigation solution, as the vehicle computer reports it over CAN (or the
// simulator's navigation model with its noise and drift).
#include <cstdint>

#include "hal/status.hpp"
#include "hal/vec2.hpp"

namespace cpt::hal {

struct NavigationSample {
  std::uint64_t time_us = 0;
  Vec2 position_m;           // world frame
  double heading_rad = 0.0;  // counter-clockwise from +x (east)
  double depth_m = 0.0;      // positive down
  bool valid = false;
};

class NavigationSource {
 public:
  virtual Status latest(NavigationSample& out) = 0;

 protected:
  ~NavigationSource() = default;
};

}  // namespace cpt::hal
