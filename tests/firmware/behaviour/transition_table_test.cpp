// Every (behaviour, event) pair of the mission state machine, against a matrix written out
// here independently of firmware/behaviour/transition_table.hpp; and which behaviours count as
// searching for the source.
#include <gtest/gtest.h>

#include <array>
#include <set>
#include <string>

#include "firmware/behaviour/behaviour_machine.hpp"
#include "firmware/behaviour/transition_table.hpp"

namespace {

using cpt::behaviour::Behaviour;
using cpt::behaviour::Event;
using cpt::behaviour::kBehaviourCount;
using cpt::behaviour::kEventCount;

constexpr std::array<Behaviour, kBehaviourCount> kAllBehaviours{
    Behaviour::kIdle,      Behaviour::kTransit,   Behaviour::kFindPlume,
    Behaviour::kTrackIn,   Behaviour::kTrackOut,  Behaviour::kReacquire,
    Behaviour::kDeclareSource, Behaviour::kReturnHome, Behaviour::kAtHome,
    Behaviour::kAbort};
constexpr std::array<Event, kEventCount> kAllEvents{
    Event::kNone,          Event::kStart,          Event::kArrived,
    Event::kDetection,     Event::kTrackInExpired, Event::kContactLost,
    Event::kReacquireDone, Event::kSourceDeclared, Event::kReported,
    Event::kTimeUp,        Event::kNavigationLost};

// Rows: behaviours in kAllBehaviours order; columns: events in kAllEvents order. "." means
// "stays". Abbreviations: Id Tr Fi In Ou Re De Ho Ah Ab.
constexpr const char* kExpected[kBehaviourCount][kEventCount] = {
    //        none start arrived detect inExp lost  reacqDone declared reported timeUp navLost
    /*Idle*/ {".", "Tr", ".", ".", ".", ".", ".", ".", ".", ".", "."},
    /*Tr  */ {".", ".", "Fi", "In", ".", ".", ".", ".", ".", "Ho", "Ab"},
    /*Fi  */ {".", ".", ".", "In", ".", ".", ".", "De", ".", "Ho", "Ab"},
    /*In  */ {".", ".", ".", "In", "Ou", ".", ".", "De", ".", "Ho", "Ab"},
    /*Ou  */ {".", ".", ".", "In", ".", "Re", ".", "De", ".", "Ho", "Ab"},
    /*Re  */ {".", ".", ".", "In", ".", ".", "Fi", "De", ".", "Ho", "Ab"},
    /*De  */ {".", ".", ".", ".", ".", ".", ".", ".", "Ho", ".", "Ab"},
    /*Ho  */ {".", ".", "Ah", ".", ".", ".", ".", ".", ".", ".", "Ab"},
    /*Ah  */ {".", ".", ".", ".", ".", ".", ".", ".", ".", ".", "."},
    /*Ab  */ {".", ".", ".", ".", ".", ".", ".", ".", ".", ".", "."},
};

Behaviour decode(const std::string& code, Behaviour self) {
  if (code == ".") return self;
  const std::array<std::pair<const char*, Behaviour>, 10> names{{
      {"Id", Behaviour::kIdle}, {"Tr", Behaviour::kTransit}, {"Fi", Behaviour::kFindPlume},
      {"In", Behaviour::kTrackIn}, {"Ou", Behaviour::kTrackOut}, {"Re", Behaviour::kReacquire},
      {"De", Behaviour::kDeclareSource}, {"Ho", Behaviour::kReturnHome},
      {"Ah", Behaviour::kAtHome}, {"Ab", Behaviour::kAbort}}};
  for (const auto& [name, b] : names) {
    if (code == name) return b;
  }
  ADD_FAILURE() << "bad code " << code;
  return self;
}

TEST(TransitionTable, EveryBehaviourAndEventPairIsAsSpecified) {
  for (std::size_t b = 0; b < kBehaviourCount; ++b) {
    for (std::size_t e = 0; e < kEventCount; ++e) {
      const Behaviour from = kAllBehaviours[b];
      const Behaviour want = decode(kExpected[b][e], from);
      EXPECT_EQ(cpt::behaviour::next_behaviour(from, kAllEvents[e]), want)
          << to_string(from) << " x " << to_string(kAllEvents[e]);
    }
  }
}

TEST(TransitionTable, TerminalBehavioursHaveNoWayOut) {
  for (Event e : kAllEvents) {
    EXPECT_FALSE(cpt::behaviour::has_transition(Behaviour::kAtHome, e));
    EXPECT_FALSE(cpt::behaviour::has_transition(Behaviour::kAbort, e));
  }
}

TEST(TransitionTable, EveryBehaviourAndEventHasADistinctName) {
  std::set<std::string> names;
  for (Behaviour b : kAllBehaviours) names.insert(to_string(b));
  EXPECT_EQ(names.size(), kBehaviourCount);
  EXPECT_EQ(names.count("unknown"), 0u);
  std::set<std::string> events;
  for (Event e : kAllEvents) events.insert(to_string(e));
  EXPECT_EQ(events.size(), kEventCount);
  EXPECT_EQ(std::string(to_string(Behaviour::kReacquire)), "reacquire");
  EXPECT_EQ(std::string(to_string(Behaviour::kTrackOut)), "track_out");
}

// is_searching(): the vehicle is looking for the source on the way in, in the search and in
// the three tracking behaviours; not before the start, nor once a source is declared, on the
// way home or after. Those are exactly the behaviours in which a detection is acted on.
TEST(TransitionTable, TheSearchingBehavioursAreThoseInWhichADetectionIsActedOn) {
  const std::set<Behaviour> searching{Behaviour::kTransit, Behaviour::kFindPlume,
                                      Behaviour::kTrackIn, Behaviour::kTrackOut,
                                      Behaviour::kReacquire};
  for (Behaviour b : kAllBehaviours) {
    EXPECT_EQ(cpt::behaviour::is_searching(b), searching.count(b) == 1) << to_string(b);
    EXPECT_EQ(cpt::behaviour::is_searching(b),
              cpt::behaviour::has_transition(b, Event::kDetection))
        << to_string(b);
  }
}

}  // namespace
