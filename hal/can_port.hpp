#pragma once
// One CAN 2.0 port (classic frames, 0..8 data bytes). On the payload board this is a
// SocketCAN raw socket; in the simulator a loopback back end.
#include <array>
#include <cstdint>

#include "hal/status.hpp"

namespace cpt::hal {

struct CanFrame {
  std::uint32_t id = 0;        // 11-bit (standard) or 29-bit (extended) identifier
  bool extended = false;       // true for a 29-bit identifier
  std::uint8_t length = 0;     // data length code, 0..8
  std::array<std::uint8_t, 8> data{};
};

constexpr std::uint32_t kCanStandardIdMax = 0x7FFu;
constexpr std::uint32_t kCanExtendedIdMax = 0x1FFF'FFFFu;

// A frame the bus can carry: identifier within its width, length at most 8.
constexpr bool is_well_formed(const CanFrame& f) {
  const std::uint32_t max_id = f.extended ? kCanExtendedIdMax : kCanStandardIdMax;
  return f.id <= max_id && f.length <= 8;
}

class CanPort {
 public:
  // Queues one frame for transmission without blocking. kWouldBlock when the transmit queue
  // is full, kInvalidArgument for a frame that is not well formed.
  virtual Status send(const CanFrame& frame) = 0;
  // Takes the oldest received frame without blocking. kNoData when none is waiting.
  virtual Status receive(CanFrame& out) = 0;

 protected:
  ~CanPort() = default;
};

}  // namespace cpt::hal
