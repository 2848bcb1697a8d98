#pragma once
// The outcome of one simulated mission, as `cpt-sim run` reports it and campaigns aggregate.
#include <cstdint>

#include "firmware/app/declared_by.hpp"
#include "hal/vec2.hpp"

namespace cpt::sim {

enum class Outcome : std::uint8_t {
  kSuccess,        // declared within T_max and within the success radius of the true source
  kDeclaredWrong,  // declared within T_max, but farther than the success radius
  kOverTime,       // nothing declared within T_max: returned home as an over-time run
  kAborted,        // the firmware aborted (a fault), the run hit the simulator's hard limit,
                   // or the firmware believes it is home but the vehicle is not within
                   // home_radius_m of it (navigation drift)
};

constexpr const char* to_string(Outcome o) {
  switch (o) {
    case Outcome::kSuccess: return "success";
    case Outcome::kDeclaredWrong: return "declared_wrong";
    case Outcome::kOverTime: return "over_time";
    case Outcome::kAborted: return "aborted";
  }
  return "unknown";
}

struct MissionResult {
  std::uint64_t seed = 0;
  hal::Vec2 true_source_m{};           // where this run's source was (Scenario::for_run)
  Outcome outcome = Outcome::kAborted;
  bool declared = false;
  app::DeclaredBy declared_by = app::DeclaredBy::kNone;  // which rule; kNone when not declared
  hal::Vec2 source_m{};                // declared source; meaningful when declared
  double error_m = 0.0;                // |declared - true source|; meaningful when declared
  double identification_time_s = 0.0;  // leaving home to the declaration; when declared
  std::uint32_t lcdps = 0;
  double distance_m = 0.0;             // ground track length, home to home
  bool home_reached = false;
  double mission_time_s = 0.0;         // leaving home to the end of the run (0: never left)
};

}  // namespace cpt::sim
