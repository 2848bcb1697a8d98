#pragma once
// Set-points for the vehicle's own autopilots: the payload computer never drives actuators,
// it asks the vehicle computer for a heading, a speed through the water and a depth.
#include <cstdint>

#include "hal/status.hpp"

namespace cpt::hal {

struct VehicleCommand {
  std::uint64_t time_us = 0;
  double heading_rad = 0.0;  // counter-clockwise from +x
  double speed_mps = 0.0;    // through the water
  double depth_m = 0.0;      // positive down
};

class VehicleCommandSink {
 public:
  // kInvalidArgument for a non-finite set-point (it is not sent), kWouldBlock when the bus
  // cannot take it now.
  virtual Status send(const VehicleCommand& command) = 0;

 protected:
  ~VehicleCommandSink() = default;
};

}  // namespace cpt::hal
