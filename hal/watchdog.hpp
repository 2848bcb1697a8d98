#pragma once
// A hardware (or simulated) watchdog: once armed, the board resets unless kick() arrives
// within the timeout. The payload application's control task kicks it (app/payload_app.hpp), so
// a loop that runs no task lets it bite.
#include <cstdint>

#include "hal/status.hpp"

namespace cpt::hal {

class Watchdog {
 public:
  virtual Status arm(std::uint32_t timeout_ms) = 0;
  virtual void kick() = 0;

 protected:
  ~Watchdog() = default;
};

}  // namespace cpt::hal
