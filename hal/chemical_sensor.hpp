#pragma once
// The single chemical sensor (a fluorometer for a dye plume). The firmware thresholds its
// concentration into a binary detection, as the moth-inspired strategies do.
//
// Unlike the navigation and the DVL, whose newest sample is all that matters, every chemical
// sample counts: a young filament may be in one sample only. So the device (a driver's receive
// FIFO on a board) queues its samples in the order taken and the firmware drains the queue,
// whatever its own polling period. A sample the queue has no room for is lost, and counted.
#include <cstdint>

#include "hal/status.hpp"

namespace cpt::hal {

struct ChemicalSample {
  // When the sample was taken, HAL clock; strictly after the sample before it. A driver that
  // stamps a burst with its time of receipt breaks this: the firmware takes a sample with its
  // predecessor's time for the same one delivered twice, drops it and counts it
  // (Telemetry::chemical_repeats), and one with an earlier time as out of order.
  std::uint64_t time_us = 0;
  double concentration = 0.0;  // sensor units (molecules/cm^3 in the simulator)
  bool valid = false;          // the device's own validity flag
};

class ChemicalSensor {
 public:
  // Takes the oldest sample not yet read off the queue. kNoData when none is waiting.
  virtual Status read(ChemicalSample& out) = 0;
  // How many samples the device lost to a full queue since start-up (saturating).
  virtual std::uint32_t overruns() const = 0;

 protected:
  ~ChemicalSensor() = default;
};

}  // namespace cpt::hal
