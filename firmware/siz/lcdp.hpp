#pragma once
// A last chemical detection point: where the vehicle last detected the chemical before it went
// lambda seconds without a detection and switched from Maintain-Plume to Reacquire-Plume.
#include <cstdint>

#include "hal/vec2.hpp"

namespace cpt::siz {

struct Lcdp {
  hal::Vec2 position_m;       // the last detection's position, world frame
  std::uint64_t time_us = 0;  // the last detection's time, HAL clock
  double upflow_rad = 0.0;    // the filtered up-flow direction when it was recorded
  std::uint32_t sequence = 0; // 0, 1, 2, ... in recording order; assigned by the queue
};

}  // namespace cpt::siz
