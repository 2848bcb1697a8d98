#pragma once
// The mission's state machine as a pure step function: (state, inputs, parameters) -> (next
// state, the event that fired, actions for the application). No clock, no I/O, no hidden
// state: the same sequence of inputs gives the same behaviours bit for bit.
//
// Each step derives at most one event: the highest-priority one that has a transition from
// the current behaviour in kTransitions. Priority, highest first: navigation lost, source
// declared (a declaration made before this step was made in time), time up, detection,
// Track-In expired / contact lost, arrived, reacquire done, reported, start (only with
// navigation: Idle waits for it).
#include <cstdint>

#include "firmware/behaviour/behaviour.hpp"
#include "firmware/behaviour/behaviour_params.hpp"

namespace cpt::behaviour {

struct BehaviourInputs {
  std::uint64_t now_us = 0;
  bool start_command = false;    // the operator / vehicle computer started the mission
  bool navigation_ok = false;    // fresh, valid navigation this step
  bool new_detection = false;    // a new sample above the detection threshold this step
  bool goal_reached = false;     // guidance: the current goal (entry point, home) is reached
  bool reacquire_done = false;   // guidance: the cloverleaf completed its N_re repetitions
  bool source_declared = false;  // SIZ_F, the near-source or the deadline rule declared one
};

struct MachineState {
  Behaviour behaviour = Behaviour::kIdle;
  std::uint64_t entered_us = 0;         // when the current behaviour began
  std::uint64_t mission_start_us = 0;   // when the start command arrived
  std::uint64_t last_detection_us = 0;  // valid when has_detection
  std::uint64_t navigation_lost_since_us = 0;  // valid when navigation_lost
  bool has_detection = false;
  bool navigation_lost = false;
  bool over_time = false;               // returning home because T_max passed
  std::int8_t side = 1;                 // +1 / -1: the side of the Track-In offset
};

// What the application must do after a step (bit flags).
enum Action : std::uint8_t {
  kActionNone = 0,
  kActionRecordLcdp = 1u << 0,       // push the last detection point, evaluate SIZ_F
  kActionStartCloverleaf = 1u << 1,  // plan a cloverleaf around the new LCDP
  kActionStartFindPlume = 1u << 2,   // (re)start the lawn-mower search from here
  kActionReportSource = 1u << 3,     // log and transmit the declared source
};

struct StepResult {
  MachineState state;
  Event event = Event::kNone;
  bool changed = false;  // the behaviour changed (or Track-In restarted)
  std::uint8_t actions = kActionNone;
};

// True when the table lists (from, event).
bool has_transition(Behaviour from, Event event);

// The event this step fires, kNone when nothing applies.
Event derive_event(const MachineState& state, const BehaviourInputs& in,
                   const BehaviourParams& params);

StepResult step(const MachineState& state, const BehaviourInputs& in,
                const BehaviourParams& params);

}  // namespace cpt::behaviour
