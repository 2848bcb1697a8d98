#pragma once
// The one error type of the core: every fallible call of the HAL and the firmware returns a
// Status, and [[nodiscard]] makes ignoring it a compile error under -Werror.
#include <cstdint>

namespace cpt::hal {

enum class [[nodiscard]] Status : std::uint8_t {
  kOk = 0,
  kNoData,           // nothing new to read (non-blocking calls)
  kWouldBlock,       // the device cannot take more right now; try again later
  kInvalidArgument,  // NaN, out of range, malformed
  kStale,            // a sample older than its validity window
  kCorrupt,          // a frame or record failed its integrity check (CRC, length)
  kCapacity,         // a fixed-capacity container or buffer is full
  kIoError,          // the device or OS reported an error
  kNotReady,         // not initialised, not armed, not configured
};

constexpr bool ok(Status s) { return s == Status::kOk; }

// A short, stable name for logs and telemetry.
constexpr const char* to_string(Status s) {
  switch (s) {
    case Status::kOk: return "ok";
    case Status::kNoData: return "no_data";
    case Status::kWouldBlock: return "would_block";
    case Status::kInvalidArgument: return "invalid_argument";
    case Status::kStale: return "stale";
    case Status::kCorrupt: return "corrupt";
    case Status::kCapacity: return "capacity";
    case Status::kIoError: return "io_error";
    case Status::kNotReady: return "not_ready";
  }
  return "unknown";
}

}  // namespace cpt::hal
