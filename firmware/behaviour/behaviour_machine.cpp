#include "firmware/behaviour/behaviour_machine.hpp"

#include <array>
#include <utility>

#include "firmware/behaviour/transition_table.hpp"
#include "hal/clock.hpp"

namespace cpt::behaviour {
namespace {

using hal::seconds_to_us;

bool elapsed_at_least(std::uint64_t since_us, std::uint64_t now_us, double seconds) {
  return now_us >= since_us && now_us - since_us >= seconds_to_us(seconds);
}

// The state's timers brought up to date with this step's inputs, before any event.
MachineState update_timers(const MachineState& s, const BehaviourInputs& in) {
  MachineState u = s;
  if (in.new_detection) {
    u.last_detection_us = in.now_us;
    u.has_detection = true;
  }
  if (in.navigation_ok) {
    u.navigation_lost = false;
  } else if (!u.navigation_lost) {
    u.navigation_lost = true;
    u.navigation_lost_since_us = in.now_us;
  }
  return u;
}

}  // namespace

bool has_transition(Behaviour from, Event event) {
  for (const Transition& t : kTransitions) {
    if (t.from == from && t.event == event) return true;
  }
  return false;
}

Event derive_event(const MachineState& state, const BehaviourInputs& in,
                   const BehaviourParams& p) {
  const MachineState s = update_timers(state, in);
  const bool mission_running = s.behaviour != Behaviour::kIdle;
  const bool detection_gap_in =
      s.has_detection && elapsed_at_least(s.last_detection_us, in.now_us, p.track_in_s);
  const bool detection_gap_lambda =
      s.has_detection && elapsed_at_least(s.last_detection_us, in.now_us, p.lambda_s);

  // In priority order; the first that applies to the current behaviour fires. A source
  // declared before this step outranks T_max: it was declared in time (a declaration made
  // between the last control step and T_max would otherwise never be reported).
  const std::array<std::pair<Event, bool>, 10> candidates{{
      {Event::kNavigationLost,
       s.navigation_lost &&
           elapsed_at_least(s.navigation_lost_since_us, in.now_us, p.navigation_timeout_s)},
      {Event::kSourceDeclared, in.source_declared},
      {Event::kTimeUp,
       mission_running && elapsed_at_least(s.mission_start_us, in.now_us, p.t_max_s)},
      {Event::kDetection, in.new_detection},
      {Event::kTrackInExpired, detection_gap_in},
      {Event::kContactLost, detection_gap_lambda},
      {Event::kArrived, in.goal_reached},
      {Event::kReacquireDone, in.reacquire_done},
      {Event::kReported, s.behaviour == Behaviour::kDeclareSource},
      {Event::kStart, in.start_command && in.navigation_ok},  // no mission blind
  }};
  for (const auto& [event, applies] : candidates) {
    if (applies && has_transition(s.behaviour, event)) return event;
  }
  return Event::kNone;
}

StepResult step(const MachineState& state, const BehaviourInputs& in,
                const BehaviourParams& p) {
  StepResult r;
  r.event = derive_event(state, in, p);
  r.state = update_timers(state, in);
  if (r.event == Event::kNone) return r;

  const Behaviour from = r.state.behaviour;
  const Behaviour to = next_behaviour(from, r.event);
  r.changed = true;
  r.state.behaviour = to;
  r.state.entered_us = in.now_us;

  switch (r.event) {
    case Event::kStart: r.state.mission_start_us = in.now_us; break;
    case Event::kTimeUp: r.state.over_time = true; break;
    case Event::kContactLost: r.actions |= kActionRecordLcdp | kActionStartCloverleaf; break;
    case Event::kSourceDeclared: r.actions |= kActionReportSource; break;
    case Event::kTrackInExpired:
      // Counter-turn: Track-Out casts to the other side, and the next Track-In keeps it.
      r.state.side = static_cast<std::int8_t>(-r.state.side);
      break;
    default: break;
  }
  if (to == Behaviour::kFindPlume) r.actions |= kActionStartFindPlume;
  return r;
}

}  // namespace cpt::behaviour
