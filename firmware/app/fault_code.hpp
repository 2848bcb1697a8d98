#pragma once
// The first value of a LogEvent::kFault record: what went wrong. The second is the detail
// (for a HAL call, its hal::Status).
#include <cstdint>

namespace cpt::app {

enum class FaultCode : std::uint8_t {
  kWatchdogArm = 1,  // the watchdog refused to arm (kNotReady, no watchdog at all, is no fault)
};

}  // namespace cpt::app
