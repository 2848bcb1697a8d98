#pragma once
// Non-volatile storage for the one parameter blob of the payload application (a file on the
// Linux board, memory in the simulator). The firmware owns the blob's format: a version, the
// parameters and a CRC; the store only keeps bytes.
#include <cstddef>
#include <span>

#include "hal/status.hpp"

namespace cpt::hal {

class ParameterStore {
 public:
  // Copies the stored blob into `out`; `length` receives its size. kNoData when nothing is
  // stored, kCapacity when the blob does not fit in `out` (nothing is copied then). On any
  // status but kOk, `length` is unchanged and `out` must not be used.
  virtual Status load(std::span<std::byte> out, std::size_t& length) = 0;
  // Replaces the stored blob atomically (all or nothing).
  virtual Status store(std::span<const std::byte> blob) = 0;

 protected:
  ~ParameterStore() = default;
};

}  // namespace cpt::hal
