#pragma once
// The explicit transition table of the mission. A (behaviour, event) pair that is not listed
// leaves the behaviour as it is. Read it as the specification of the state machine.
#include <array>

#include "firmware/behaviour/behaviour.hpp"

namespace cpt::behaviour {

struct Transition {
  Behaviour from;
  Event event;
  Behaviour to;
};

using B = Behaviour;
using E = Event;

inline constexpr std::array kTransitions = std::to_array<Transition>({
    // Idle is stopped already: without navigation it waits (the start waits for navigation).
    {B::kIdle, E::kStart, B::kTransit},

    {B::kTransit, E::kArrived, B::kFindPlume},
    {B::kTransit, E::kDetection, B::kTrackIn},  // crossing the plume on the way in
    {B::kTransit, E::kTimeUp, B::kReturnHome},
    {B::kTransit, E::kNavigationLost, B::kAbort},

    {B::kFindPlume, E::kDetection, B::kTrackIn},
    {B::kFindPlume, E::kSourceDeclared, B::kDeclareSource},
    {B::kFindPlume, E::kTimeUp, B::kReturnHome},
    {B::kFindPlume, E::kNavigationLost, B::kAbort},

    {B::kTrackIn, E::kDetection, B::kTrackIn},  // re-enters: restarts the Track-In time
    {B::kTrackIn, E::kTrackInExpired, B::kTrackOut},
    {B::kTrackIn, E::kSourceDeclared, B::kDeclareSource},
    {B::kTrackIn, E::kTimeUp, B::kReturnHome},
    {B::kTrackIn, E::kNavigationLost, B::kAbort},

    {B::kTrackOut, E::kDetection, B::kTrackIn},
    {B::kTrackOut, E::kContactLost, B::kReacquire},  // records an LCDP, evaluates SIZ_F
    {B::kTrackOut, E::kSourceDeclared, B::kDeclareSource},
    {B::kTrackOut, E::kTimeUp, B::kReturnHome},
    {B::kTrackOut, E::kNavigationLost, B::kAbort},

    {B::kReacquire, E::kDetection, B::kTrackIn},
    {B::kReacquire, E::kReacquireDone, B::kFindPlume},
    {B::kReacquire, E::kSourceDeclared, B::kDeclareSource},
    {B::kReacquire, E::kTimeUp, B::kReturnHome},
    {B::kReacquire, E::kNavigationLost, B::kAbort},

    {B::kDeclareSource, E::kReported, B::kReturnHome},
    {B::kDeclareSource, E::kNavigationLost, B::kAbort},

    {B::kReturnHome, E::kArrived, B::kAtHome},
    {B::kReturnHome, E::kNavigationLost, B::kAbort},
});

// The behaviour after `event` in `from`: the table's entry, or `from` when there is none.
constexpr Behaviour next_behaviour(Behaviour from, Event event) {
  for (const Transition& t : kTransitions) {
    if (t.from == from && t.event == event) return t.to;
  }
  return from;
}

// Each (from, event) pair appears at most once.
constexpr bool table_is_deterministic() {
  for (std::size_t i = 0; i < kTransitions.size(); ++i) {
    for (std::size_t j = i + 1; j < kTransitions.size(); ++j) {
      if (kTransitions[i].from == kTransitions[j].from &&
          kTransitions[i].event == kTransitions[j].event) {
        return false;
      }
    }
  }
  return true;
}
static_assert(table_is_deterministic());

}  // namespace cpt::behaviour
