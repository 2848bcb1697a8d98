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

}  // namespace cpt::hal
