// The mission state machine driven by scripted input sequences, one scenario per test.
#include "firmware/behaviour/behaviour_machine.hpp"

#include <gtest/gtest.h>

#include <array>
#include <ostream>
#include <set>
#include <utility>
#include <vector>

namespace {

using cpt::behaviour::Behaviour;
using cpt::behaviour::BehaviourInputs;
using cpt::behaviour::BehaviourParams;
using cpt::behaviour::Event;
using cpt::behaviour::MachineState;

constexpr std::uint64_t kSecond = 1'000'000;

// Steps the machine at 10 Hz with scripted inputs; navigation is fine unless said otherwise.
struct Script {
  BehaviourParams params;
  MachineState state;
  std::uint64_t now_us = 0;
  std::vector<Event> events;
  std::uint8_t last_actions = 0;

  cpt::behaviour::StepResult tick(BehaviourInputs in = {}, bool nav_ok = true) {
    now_us += kSecond / 10;
    in.now_us = now_us;
    in.navigation_ok = nav_ok;
    const auto r = cpt::behaviour::step(state, in, params);
    state = r.state;
    last_actions = r.actions;
    if (r.event != Event::kNone) events.push_back(r.event);
    return r;
  }
  void run_for(double seconds, BehaviourInputs in = {}, bool nav_ok = true) {
    const int ticks = static_cast<int>(seconds * 10 + 0.5);
    for (int i = 0; i < ticks; ++i) (void)tick(in, nav_ok);
  }
  // The event the next tick would fire with these inputs, without taking the step.
  Event peek(BehaviourInputs in = {}, bool nav_ok = true) const {
    in.now_us = now_us + kSecond / 10;
    in.navigation_ok = nav_ok;
    return cpt::behaviour::derive_event(state, in, params);
  }
  static BehaviourInputs detection() { BehaviourInputs in; in.new_detection = true; return in; }
  static BehaviourInputs arrived() { BehaviourInputs in; in.goal_reached = true; return in; }
  void start_and_reach_area() {
    BehaviourInputs start;
    start.start_command = true;
    (void)tick(start);
    (void)tick(arrived());
  }
};

TEST(BehaviourMachine, IdleWaitsForTheStartCommand) {
  Script s;
  s.run_for(5);
  EXPECT_EQ(s.state.behaviour, Behaviour::kIdle);
  BehaviourInputs start;
  start.start_command = true;
  const auto r = s.tick(start);
  EXPECT_EQ(r.event, Event::kStart);
  EXPECT_EQ(s.state.behaviour, Behaviour::kTransit);
  EXPECT_EQ(s.state.mission_start_us, s.now_us);
}

TEST(BehaviourMachine, TransitEndsInFindPlumeWhichStartsTheSearch) {
  Script s;
  s.start_and_reach_area();
  EXPECT_EQ(s.state.behaviour, Behaviour::kFindPlume);
  EXPECT_TRUE(s.last_actions & cpt::behaviour::kActionStartFindPlume);
}

TEST(BehaviourMachine, ADetectionStartsTrackInWhichExpiresIntoTrackOut) {
  Script s;
  s.start_and_reach_area();
  (void)s.tick(Script::detection());
  EXPECT_EQ(s.state.behaviour, Behaviour::kTrackIn);
  const std::int8_t side_in = s.state.side;
  s.run_for(s.params.track_in_s - 0.15);
  EXPECT_EQ(s.state.behaviour, Behaviour::kTrackIn);
  s.run_for(0.2);
  EXPECT_EQ(s.state.behaviour, Behaviour::kTrackOut);
  EXPECT_EQ(s.state.side, -side_in);  // the counter-turn goes to the other side
}

TEST(BehaviourMachine, DetectionsKeepTheVehicleInTrackIn) {
  Script s;
  s.start_and_reach_area();
  for (int i = 0; i < 50; ++i) {
    (void)s.tick(Script::detection());
    s.run_for(0.5);
  }
  EXPECT_EQ(s.state.behaviour, Behaviour::kTrackIn);
}

TEST(BehaviourMachine, LambdaWithoutDetectionRecordsAnLcdpAndStartsTheCloverleaf) {
  Script s;
  s.start_and_reach_area();
  (void)s.tick(Script::detection());
  const std::uint64_t detected_at = s.now_us;
  std::uint64_t lcdp_at = 0;
  for (int i = 0; i < 100 && lcdp_at == 0; ++i) {
    (void)s.tick();
    if (s.last_actions & cpt::behaviour::kActionRecordLcdp) lcdp_at = s.now_us;
  }
  ASSERT_NE(lcdp_at, 0u);
  EXPECT_EQ(s.state.behaviour, Behaviour::kReacquire);
  EXPECT_TRUE(s.last_actions & cpt::behaviour::kActionStartCloverleaf);
  // The first step at which lambda has fully elapsed since the last detection.
  EXPECT_GE(lcdp_at - detected_at, static_cast<std::uint64_t>(s.params.lambda_s * kSecond));
  EXPECT_LT(lcdp_at - detected_at, static_cast<std::uint64_t>(s.params.lambda_s * kSecond) +
                                       kSecond / 10);
  EXPECT_EQ(s.events, (std::vector<Event>{Event::kStart, Event::kArrived, Event::kDetection,
                                          Event::kTrackInExpired, Event::kContactLost}));
}

TEST(BehaviourMachine, ADetectionDuringTrackOutOrReacquireResumesTrackIn) {
  Script s;
  s.start_and_reach_area();
  (void)s.tick(Script::detection());
  s.run_for(2);
  ASSERT_EQ(s.state.behaviour, Behaviour::kTrackOut);
  (void)s.tick(Script::detection());
  EXPECT_EQ(s.state.behaviour, Behaviour::kTrackIn);
  s.run_for(s.params.lambda_s + 0.2);
  ASSERT_EQ(s.state.behaviour, Behaviour::kReacquire);
  (void)s.tick(Script::detection());
  EXPECT_EQ(s.state.behaviour, Behaviour::kTrackIn);
}

TEST(BehaviourMachine, ACompletedCloverleafReturnsToFindPlume) {
  Script s;
  s.start_and_reach_area();
  (void)s.tick(Script::detection());
  s.run_for(s.params.lambda_s + 0.2);
  ASSERT_EQ(s.state.behaviour, Behaviour::kReacquire);
  BehaviourInputs done;
  done.reacquire_done = true;
  (void)s.tick(done);
  EXPECT_EQ(s.state.behaviour, Behaviour::kFindPlume);
  EXPECT_TRUE(s.last_actions & cpt::behaviour::kActionStartFindPlume);
}

TEST(BehaviourMachine, ADeclarationIsReportedOnceThenTheVehicleGoesHome) {
  Script s;
  s.start_and_reach_area();
  (void)s.tick(Script::detection());
  s.run_for(s.params.lambda_s + 0.2);
  BehaviourInputs declared;
  declared.source_declared = true;
  (void)s.tick(declared);
  EXPECT_EQ(s.state.behaviour, Behaviour::kDeclareSource);
  EXPECT_TRUE(s.last_actions & cpt::behaviour::kActionReportSource);
  // The declaration is still raised on the next step, but it was reported already: this step
  // reports nothing and only takes the vehicle home.
  EXPECT_EQ(s.tick(declared).event, Event::kReported);
  EXPECT_FALSE(s.last_actions & cpt::behaviour::kActionReportSource);
  EXPECT_EQ(s.state.behaviour, Behaviour::kReturnHome);
  EXPECT_FALSE(s.state.over_time);
  (void)s.tick(Script::arrived());
  EXPECT_EQ(s.state.behaviour, Behaviour::kAtHome);
}

TEST(BehaviourMachine, DetectionsOnTheWayHomeAreIgnoredButArrivalIsNot) {
  Script s;
  s.state.behaviour = Behaviour::kReturnHome;
  BehaviourInputs both = Script::arrived();
  both.new_detection = true;
  (void)s.tick(both);
  EXPECT_EQ(s.state.behaviour, Behaviour::kAtHome);
}

TEST(BehaviourMachine, PastTMaxTheRunGoesHomeAsOverTime) {
  Script s;
  s.params.t_max_s = 30;
  s.start_and_reach_area();  // the start command at 0.1 s, Find-Plume from 0.2 s
  std::uint64_t time_up_at = 0;
  for (int i = 0; i < 400 && time_up_at == 0; ++i) {
    if (s.tick().event == Event::kTimeUp) time_up_at = s.now_us;
  }
  ASSERT_NE(time_up_at, 0u);
  // T_max counts from the start command (not from reaching the area, 0.1 s later) and fires on
  // the first step at or past it: 30 s is a whole number of steps, so exactly 30 s after the
  // start, at 30.1 s (a strict "past" would wait for 30.2 s).
  EXPECT_EQ(time_up_at - s.state.mission_start_us, 30 * kSecond);
  EXPECT_EQ(time_up_at, 30 * kSecond + kSecond / 10);
  EXPECT_EQ(s.state.behaviour, Behaviour::kReturnHome);
  EXPECT_TRUE(s.state.over_time);
  // Nothing else fired on the way: the search went on until the T_max step.
  EXPECT_EQ(s.events, (std::vector<Event>{Event::kStart, Event::kArrived, Event::kTimeUp}));
  s.run_for(10);  // T_max does not fire again on the way home
  EXPECT_EQ(s.state.behaviour, Behaviour::kReturnHome);
  EXPECT_EQ(s.events.size(), 3u);
}

TEST(BehaviourMachine, ASourceDeclaredBeforeTMaxIsReportedEvenOnTheTMaxStep) {
  Script s;
  s.params.t_max_s = 30;
  s.start_and_reach_area();
  s.run_for(29.8);  // the mission started one step before the area was reached: 29.9 s
  ASSERT_EQ(s.state.behaviour, Behaviour::kFindPlume);
  // The next step is the T_max step: exactly T_max after the start, and without a declaration
  // it would fire time-up.
  ASSERT_EQ(s.now_us + kSecond / 10 - s.state.mission_start_us, 30 * kSecond);
  ASSERT_EQ(s.peek(), Event::kTimeUp);
  BehaviourInputs declared;
  declared.source_declared = true;  // declared since the last step, which was before T_max
  EXPECT_EQ(s.tick(declared).event, Event::kSourceDeclared);  // this step is at T_max
  EXPECT_EQ(s.state.behaviour, Behaviour::kDeclareSource);
  EXPECT_TRUE(s.last_actions & cpt::behaviour::kActionReportSource);
  EXPECT_FALSE(s.state.over_time);
  s.run_for(0.1);
  EXPECT_EQ(s.state.behaviour, Behaviour::kReturnHome);
  EXPECT_FALSE(s.state.over_time);
}

// Idle is stopped already, so no navigation there is no reason to abort: a payload that boots
// before the vehicle computer publishes its navigation waits, and a start command waits with
// it (no mission flown blind).
TEST(BehaviourMachine, IdleWithoutNavigationWaitsAndStartsOnceItReturns) {
  Script s;
  BehaviourInputs start;
  start.start_command = true;
  s.run_for(3 * s.params.navigation_timeout_s, start, false);
  EXPECT_EQ(s.state.behaviour, Behaviour::kIdle);
  EXPECT_TRUE(s.events.empty());
  const auto r = s.tick(start);
  EXPECT_EQ(r.event, Event::kStart);
  EXPECT_EQ(s.state.behaviour, Behaviour::kTransit);
  EXPECT_EQ(s.state.mission_start_us, s.now_us);  // the mission's clock starts now
  s.run_for(1);
  EXPECT_EQ(s.state.behaviour, Behaviour::kTransit);  // the old gap is not held against it
}

TEST(BehaviourMachine, LostNavigationAbortsAfterItsTimeout) {
  Script s;
  s.start_and_reach_area();
  s.run_for(s.params.navigation_timeout_s - 0.2, {}, false);
  EXPECT_EQ(s.state.behaviour, Behaviour::kFindPlume);
  s.run_for(0.3, {}, false);
  EXPECT_EQ(s.state.behaviour, Behaviour::kAbort);
  s.run_for(5);  // navigation back: Abort is terminal
  EXPECT_EQ(s.state.behaviour, Behaviour::kAbort);
}

TEST(BehaviourMachine, ShortNavigationGapsDoNotAbort) {
  Script s;
  s.start_and_reach_area();
  for (int i = 0; i < 20; ++i) {
    s.run_for(s.params.navigation_timeout_s / 2, {}, false);
    s.run_for(0.1);
  }
  EXPECT_EQ(s.state.behaviour, Behaviour::kFindPlume);
}

// The abort must win on a step where everything else that Track-In acts on is due as well: a
// detection (one on every step), a declaration and T_max, all on the step at which the
// navigation timeout runs out.
TEST(BehaviourMachine, NavigationLossOutranksEveryOtherEvent) {
  Script s;
  // The start command is at 0.1 s and navigation is lost from 0.3 s, so T_max = timeout + 0.2 s
  // and the navigation timeout both fall due on the step at 5.3 s.
  s.params.t_max_s = s.params.navigation_timeout_s + 0.2;
  s.start_and_reach_area();
  s.run_for(s.params.navigation_timeout_s, Script::detection(), false);  // 0.3 .. 5.2 s
  ASSERT_EQ(s.state.behaviour, Behaviour::kTrackIn);
  ASSERT_EQ(s.now_us, 52 * kSecond / 10);
  BehaviourInputs everything = Script::detection();
  everything.source_declared = true;
  // The competitors really are due on the next step: with navigation back it would report the
  // declaration, and without the declaration either it would be time-up.
  ASSERT_EQ(s.peek(everything, true), Event::kSourceDeclared);
  BehaviourInputs undeclared = everything;
  undeclared.source_declared = false;
  ASSERT_EQ(s.peek(undeclared, true), Event::kTimeUp);
  const auto r = s.tick(everything, false);
  EXPECT_EQ(r.event, Event::kNavigationLost);
  EXPECT_EQ(s.state.behaviour, Behaviour::kAbort);
  EXPECT_FALSE(r.actions & cpt::behaviour::kActionReportSource);
  EXPECT_FALSE(s.state.over_time);
  std::vector<Event> want{Event::kStart, Event::kArrived};
  want.insert(want.end(), 50, Event::kDetection);  // Track-In re-entered on every step
  want.push_back(Event::kNavigationLost);
  EXPECT_EQ(s.events, want);
}

// derive_event's priority order, as behaviour_machine.hpp documents it: navigation lost, source
// declared, time up, detection, Track-In expired / contact lost, arrived, reacquire done,
// reported, start; the first that has a transition from the current behaviour fires. Every
// input is raised at once, then they are lowered one at a time, highest first.
enum Competitor : int {
  kLostNavigation,  // navigation invalid for 10 s (timeout 5 s)
  kDeclaration,     // source_declared
  kPastTMax,        // 70 s since the start command (T_max 60 s)
  kNewDetection,    // new_detection
  kDetectionGap,    // the last detection 10 s ago (Track-In 1 s, lambda 4 s)
  kGoalReached,     // goal_reached
  kCloverleafDone,  // reacquire_done
  kStartCommand,    // start_command
  kCompetitorCount,
};

// A step at 100 s in `behaviour` with the competitors before `first_raised` lowered and the
// rest raised.
std::pair<MachineState, BehaviourInputs> competing(Behaviour behaviour, int first_raised) {
  auto raised = [&](Competitor c) { return c >= first_raised; };
  MachineState st;
  st.behaviour = behaviour;
  BehaviourInputs in;
  in.now_us = 100 * kSecond;
  st.navigation_lost = raised(kLostNavigation);
  st.navigation_lost_since_us = 90 * kSecond;
  in.navigation_ok = !raised(kLostNavigation);
  in.source_declared = raised(kDeclaration);
  st.mission_start_us = raised(kPastTMax) ? 30 * kSecond : 50 * kSecond;
  in.new_detection = raised(kNewDetection);
  st.has_detection = true;
  st.last_detection_us = raised(kDetectionGap) ? 90 * kSecond : 100 * kSecond - kSecond / 2;
  in.goal_reached = raised(kGoalReached);
  in.reacquire_done = raised(kCloverleafDone);
  in.start_command = raised(kStartCommand);
  return {st, in};
}

TEST(BehaviourMachine, EachStepFiresTheHighestPriorityEventItsBehaviourHasATransitionFor) {
  BehaviourParams p;
  p.t_max_s = 60;
  ASSERT_EQ(p.validate(), cpt::hal::Status::kOk);
  using E = Event;
  constexpr E kNone = E::kNone;
  struct Row {
    Behaviour behaviour;
    // expected[k]: the event with the first k competitors lowered (k = kCompetitorCount: none
    // raised).
    std::array<Event, kCompetitorCount + 1> expected;
  };
  // Columns: all raised, then lowered: -navigation lost, -declared, -time up, -new detection,
  // -detection gap, -goal reached, -reacquire done, -start command.
  const Row rows[] = {
      // Idle has no transition but the start, and the start waits for navigation.
      {Behaviour::kIdle,
       {kNone, E::kStart, E::kStart, E::kStart, E::kStart, E::kStart, E::kStart, E::kStart, kNone}},
      // Transit cannot declare (so time-up is next) and arrives only with no detection.
      {Behaviour::kTransit,
       {E::kNavigationLost, E::kTimeUp, E::kTimeUp, E::kDetection, E::kArrived, E::kArrived, kNone,
        kNone, kNone}},
      {Behaviour::kFindPlume,
       {E::kNavigationLost, E::kSourceDeclared, E::kTimeUp, E::kDetection, kNone, kNone, kNone,
        kNone, kNone}},
      // A new detection restarts the gap (it is the last detection), so the two never compete:
      // the gap's event fires once the detection is lowered.
      {Behaviour::kTrackIn,
       {E::kNavigationLost, E::kSourceDeclared, E::kTimeUp, E::kDetection, E::kTrackInExpired,
        kNone, kNone, kNone, kNone}},
      {Behaviour::kTrackOut,
       {E::kNavigationLost, E::kSourceDeclared, E::kTimeUp, E::kDetection, E::kContactLost, kNone,
        kNone, kNone, kNone}},
      {Behaviour::kReacquire,
       {E::kNavigationLost, E::kSourceDeclared, E::kTimeUp, E::kDetection, E::kReacquireDone,
        E::kReacquireDone, E::kReacquireDone, kNone, kNone}},
      // Reported is the behaviour itself, not an input: only navigation loss outranks it.
      {Behaviour::kDeclareSource,
       {E::kNavigationLost, E::kReported, E::kReported, E::kReported, E::kReported, E::kReported,
        E::kReported, E::kReported, E::kReported}},
      // On the way home T_max has fired already and detections are ignored.
      {Behaviour::kReturnHome,
       {E::kNavigationLost, E::kArrived, E::kArrived, E::kArrived, E::kArrived, E::kArrived, kNone,
        kNone, kNone}},
      {Behaviour::kAtHome, {kNone, kNone, kNone, kNone, kNone, kNone, kNone, kNone, kNone}},
      {Behaviour::kAbort, {kNone, kNone, kNone, kNone, kNone, kNone, kNone, kNone, kNone}},
  };
  for (const Row& row : rows) {
    for (int lowered = 0; lowered <= kCompetitorCount; ++lowered) {
      const auto [st, in] = competing(row.behaviour, lowered);
      EXPECT_EQ(cpt::behaviour::derive_event(st, in, p), row.expected[lowered])
          << to_string(row.behaviour) << " with the first " << lowered << " lowered";
      EXPECT_EQ(cpt::behaviour::step(st, in, p).event, row.expected[lowered])
          << to_string(row.behaviour) << " with the first " << lowered << " lowered";
    }
  }
}

// One event of a scripted run: the step it fired on and what it left behind.
struct Fired {
  int step;
  Event event;
  Behaviour behaviour;
  int side;
  std::uint8_t actions;
  friend bool operator==(const Fired&, const Fired&) = default;
};
std::ostream& operator<<(std::ostream& os, const Fired& f) {
  return os << "{step " << f.step << ", " << to_string(f.event) << " -> " << to_string(f.behaviour)
            << ", side " << f.side << ", actions " << static_cast<int>(f.actions) << "}";
}

// A whole mission, scripted step by step, against the events written out here from the
// default parameters: 10 Hz steps, Track-In 1 s (10 steps after the last detection), lambda
// 4 s (40 steps after the last detection). Step k is at k / 10 s. Inputs that the current
// behaviour has no transition for are sprinkled in and must change nothing.
TEST(BehaviourMachine, AScriptedMissionFiresEachEventOnTheStepItsTimersGive) {
  Script s;
  ASSERT_EQ(s.params.track_in_s, 1.0);
  ASSERT_EQ(s.params.lambda_s, 4.0);
  const std::set<int> start{1};
  const std::set<int> arrived{2, 50, 95, 170};      // 50 in Track-Out, 95 in Find-Plume: ignored
  const std::set<int> detections{10, 15, 30, 100, 145, 165, 180};  // 165, 180: on the way home
  const std::set<int> reacquire_done{12, 90};       // 12 in Track-In: ignored
  const std::set<int> declared{160};
  using cpt::behaviour::kActionNone;
  using cpt::behaviour::kActionRecordLcdp;
  using cpt::behaviour::kActionReportSource;
  using cpt::behaviour::kActionStartCloverleaf;
  using cpt::behaviour::kActionStartFindPlume;
  constexpr std::uint8_t kLcdp = kActionRecordLcdp | kActionStartCloverleaf;
  const std::vector<Fired> want{
      {1, Event::kStart, Behaviour::kTransit, +1, kActionNone},
      {2, Event::kArrived, Behaviour::kFindPlume, +1, kActionStartFindPlume},
      {10, Event::kDetection, Behaviour::kTrackIn, +1, kActionNone},
      {15, Event::kDetection, Behaviour::kTrackIn, +1, kActionNone},  // Track-In restarts
      {25, Event::kTrackInExpired, Behaviour::kTrackOut, -1, kActionNone},  // 15 + 10: counter-turn
      {30, Event::kDetection, Behaviour::kTrackIn, -1, kActionNone},  // keeps the side
      {40, Event::kTrackInExpired, Behaviour::kTrackOut, +1, kActionNone},  // 30 + 10
      {70, Event::kContactLost, Behaviour::kReacquire, +1, kLcdp},          // 30 + 40
      {90, Event::kReacquireDone, Behaviour::kFindPlume, +1, kActionStartFindPlume},
      {100, Event::kDetection, Behaviour::kTrackIn, +1, kActionNone},
      {110, Event::kTrackInExpired, Behaviour::kTrackOut, -1, kActionNone},  // 100 + 10
      {140, Event::kContactLost, Behaviour::kReacquire, -1, kLcdp},          // 100 + 40
      {145, Event::kDetection, Behaviour::kTrackIn, -1, kActionNone},  // during the cloverleaf
      {155, Event::kTrackInExpired, Behaviour::kTrackOut, +1, kActionNone},  // 145 + 10
      {160, Event::kSourceDeclared, Behaviour::kDeclareSource, +1, kActionReportSource},
      {161, Event::kReported, Behaviour::kReturnHome, +1, kActionNone},
      {170, Event::kArrived, Behaviour::kAtHome, +1, kActionNone},
  };
  std::vector<Fired> fired;
  std::set<Behaviour> visited;
  for (int k = 1; k <= 200; ++k) {
    BehaviourInputs in;
    in.start_command = start.count(k) == 1;
    in.goal_reached = arrived.count(k) == 1;
    in.new_detection = detections.count(k) == 1;
    in.reacquire_done = reacquire_done.count(k) == 1;
    in.source_declared = declared.count(k) == 1;
    const auto r = s.tick(in);
    ASSERT_EQ(s.now_us, static_cast<std::uint64_t>(k) * kSecond / 10);
    visited.insert(s.state.behaviour);
    if (r.event != Event::kNone) {
      fired.push_back({k, r.event, s.state.behaviour, s.state.side, r.actions});
    } else {
      EXPECT_EQ(r.actions, kActionNone) << "step " << k;
      EXPECT_FALSE(r.changed) << "step " << k;
    }
  }
  EXPECT_EQ(fired, want);
  // The run went through every tracking behaviour, not just the search.
  EXPECT_EQ(visited.count(Behaviour::kTrackIn), 1u);
  EXPECT_EQ(visited.count(Behaviour::kTrackOut), 1u);
  EXPECT_EQ(visited.count(Behaviour::kReacquire), 1u);
  EXPECT_EQ(s.state.behaviour, Behaviour::kAtHome);
}

TEST(BehaviourParams, ValidationRejectsBadValues) {
  EXPECT_EQ(BehaviourParams{}.validate(), cpt::hal::Status::kOk);
  BehaviourParams p;
  p.lambda_s = p.track_in_s;  // lambda must exceed the Track-In time
  EXPECT_EQ(p.validate(), cpt::hal::Status::kInvalidArgument);
  p = {};
  p.beta_rad = std::nan("");
  EXPECT_EQ(p.validate(), cpt::hal::Status::kInvalidArgument);
  p = {};
  p.cast_rad = p.beta_rad;
  EXPECT_EQ(p.validate(), cpt::hal::Status::kInvalidArgument);
  p = {};
  p.t_max_s = 0;
  EXPECT_EQ(p.validate(), cpt::hal::Status::kInvalidArgument);
}

}  // namespace
