#pragma once
// The only source of time the core knows. Monotonic microseconds since an arbitrary epoch
// (board boot, or the start of a simulated run); never the wall clock.
#include <cstdint>

namespace cpt::hal {

class Clock {
 public:
  // Non-decreasing between calls. The scheduler treats a step backwards as a fault.
  virtual std::uint64_t now_us() const = 0;

 protected:
  // Interfaces are never deleted through a base pointer: a protected, non-virtual destructor
  // keeps the compiler from emitting a deleting destructor (which would reference operator
  // delete, forbidden in the core).
  ~Clock() = default;
};

// A duration in seconds as clock microseconds, defined for every input: NaN and negative
// durations are 0, and anything past the clock's range saturates (a plain cast of either is
// undefined behaviour). Parameters are validated long before this, so this is the last line.
constexpr std::uint64_t seconds_to_us(double seconds) {
  constexpr double kMaxUs = 18'446'744'073'709'549'568.0;  // the largest double below 2^64
  const double us = seconds * 1.0e6;
  if (!(us > 0.0)) return 0;
  if (us >= kMaxUs) return static_cast<std::uint64_t>(kMaxUs);
  return static_cast<std::uint64_t>(us);
}

}  // namespace cpt::hal
