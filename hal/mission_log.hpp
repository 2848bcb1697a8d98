#pragma once
// The mission log: fixed-size structured records (no text formatting on the target), written
// to flash or a file by the board, to memory or CSV by the simulator.
#include <array>
#include <cstdint>

#include "hal/status.hpp"

namespace cpt::hal {

enum class LogEvent : std::uint16_t {
  kBoot = 0,
  kBehaviourChange,    // values: from, to
  kDetection,          // values: x, y, concentration
  kLcdp,               // values: x, y, up-flow direction (rad), LCDPs recorded (its sequence + 1)
  kSourceDeclared,     // values: x, y, rule (app::DeclaredBy: 1 SIZ_F, 2 near-source,
                       // 3 deadline), LCDPs queued
  kFault,              // values: fault code, detail
  kCounterSnapshot,    // values: LCDPs, chemical, DVL and navigation samples rejected
};

struct LogRecord {
  std::uint64_t time_us = 0;
  LogEvent event = LogEvent::kBoot;
  std::array<double, 4> values{};  // meaning given per event above
};

class MissionLog {
 public:
  // kCapacity when the log is full: the record is dropped and the caller counts it.
  virtual Status write(const LogRecord& record) = 0;

 protected:
  ~MissionLog() = default;
};

}  // namespace cpt::hal
