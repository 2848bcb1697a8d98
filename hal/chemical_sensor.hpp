#pragma once
// The single chemical sensor (a fluorometer for a dye plume). The firmware thresholds its
// concentration into a binary detection, as the moth-inspired strategies do.
#include <cstdint>

#include "hal/status.hpp"

namespace cpt::hal {

struct ChemicalSample {
  std::uint64_t time_us = 0;   // when the sample was taken, HAL clock
  double concentration = 0.0;  // sensor units (molecules/cm^3 in the simulator)
  bool valid = false;          // the device's own validity flag
};

class ChemicalSensor {
 public:
  // The newest sample. kNoData when the sensor has produced nothing since start-up. A sample
  // is returned again until a newer one arrives; its time_us tells the consumer.
  virtual Status latest(ChemicalSample& out) = 0;

 protected:
  ~ChemicalSensor() = default;
};

}  // namespace cpt::hal
