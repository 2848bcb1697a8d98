#pragma once
// The first value of a LogEvent::kFault record: what went wrong. The second is the detail:
// for a HAL call its hal::Status, for a counter its new value (the health task logs a counter
// once a second while it grows).
#include <cstdint>

namespace cpt::app {

enum class FaultCode : std::uint8_t {
  kWatchdogArm = 1,  // the watchdog refused to arm (kNotReady, no watchdog at all, is no fault)
  kChemicalOverruns,         // Telemetry::chemical_overruns
  kChemicalDeviceErrors,     // Telemetry::chemical_device_errors
  kDvlDeviceErrors,          // Telemetry::dvl_device_errors
  kNavigationDeviceErrors,   // Telemetry::navigation_device_errors
  // The clock stepped back: the scheduler runs no task until it passes the newest time it
  // saw. Logged once when such a stall begins, the detail the scheduler's clock-fault count.
  kClockBehind,
  kChemicalRepeats,          // Telemetry::chemical_repeats
};

}  // namespace cpt::app
