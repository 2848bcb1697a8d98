#pragma once
// The behaviours of a mission, and the events that move the vehicle between them.
#include <cstdint>

namespace cpt::behaviour {

enum class Behaviour : std::uint8_t {
  kIdle,           // powered, waiting for the start command
  kTransit,        // from home to the search area
  kFindPlume,      // cross-flow lawn-mower search moving up-flow
  kTrackIn,        // in contact: head up-flow with an offset beta
  kTrackOut,       // contact lost: counter-turn across the flow until lambda s after the last
                   // detection (lambda - Track-In, unless a detection comes first)
  kReacquire,      // cloverleaf cast around the LCDP, N_re times
  kDeclareSource,  // a source was declared (SIZ_F, near-source or deadline rule): report it
  kReturnHome,     // to home, after a declaration or past T_max
  kAtHome,         // mission over (terminal)
  kAbort,          // a fault: stop and surface (terminal)
};
constexpr std::size_t kBehaviourCount = 10;

enum class Event : std::uint8_t {
  kNone,
  kStart,            // the start command
  kArrived,          // the current goal (search area entry, home) is reached
  kDetection,        // a new chemical detection
  kTrackInExpired,   // no detection for the Track-In time
  kContactLost,      // no detection for lambda seconds: an LCDP
  kReacquireDone,    // the cloverleaf finished its N_re repetitions
  kSourceDeclared,   // a source was declared (SIZ_F, the near-source or the deadline rule)
  kReported,         // the declaration was reported
  kTimeUp,           // mission time past T_max
  kNavigationLost,   // no valid navigation for longer than its timeout
};
constexpr std::size_t kEventCount = 11;

constexpr const char* to_string(Behaviour b) {
  switch (b) {
    case Behaviour::kIdle: return "idle";
    case Behaviour::kTransit: return "transit";
    case Behaviour::kFindPlume: return "find_plume";
    case Behaviour::kTrackIn: return "track_in";
    case Behaviour::kTrackOut: return "track_out";
    case Behaviour::kReacquire: return "reacquire";
    case Behaviour::kDeclareSource: return "declare_source";
    case Behaviour::kReturnHome: return "return_home";
    case Behaviour::kAtHome: return "at_home";
    case Behaviour::kAbort: return "abort";
  }
  return "unknown";
}

constexpr const char* to_string(Event e) {
  switch (e) {
    case Event::kNone: return "none";
    case Event::kStart: return "start";
    case Event::kArrived: return "arrived";
    case Event::kDetection: return "detection";
    case Event::kTrackInExpired: return "track_in_expired";
    case Event::kContactLost: return "contact_lost";
    case Event::kReacquireDone: return "reacquire_done";
    case Event::kSourceDeclared: return "source_declared";
    case Event::kReported: return "reported";
    case Event::kTimeUp: return "time_up";
    case Event::kNavigationLost: return "navigation_lost";
  }
  return "unknown";
}

// The behaviours in which the vehicle is looking for the source.
constexpr bool is_searching(Behaviour b) {
  return b == Behaviour::kTransit || b == Behaviour::kFindPlume || b == Behaviour::kTrackIn ||
         b == Behaviour::kTrackOut || b == Behaviour::kReacquire;
}

}  // namespace cpt::behaviour
