#pragma once
// The Doppler velocity log. It measures the vehicle's velocity over the bottom (bottom
// track) and relative to a water layer a few metres away (water track); the flow over ground
// is their difference. Velocities are in the world frame (the back end rotates them from the
// instrument frame with the heading it was sampled at).
#include <cstdint>

#include "hal/status.hpp"
#include "hal/vec2.hpp"

namespace cpt::hal {

struct DvlSample {
  std::uint64_t time_us = 0;
  Vec2 bottom_velocity_mps;  // vehicle velocity over ground
  Vec2 water_velocity_mps;   // vehicle velocity relative to the reference water layer
  bool bottom_valid = false;
  bool water_valid = false;
};

class FlowSensor {
 public:
  // The newest ping (2-3 Hz on the field vehicle). kNoData before the first one.
  virtual Status latest(DvlSample& out) = 0;

 protected:
  ~FlowSensor() = default;
};

}  // namespace cpt::hal
