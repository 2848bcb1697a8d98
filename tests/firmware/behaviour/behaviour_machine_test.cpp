// The mission state machine driven by scripted input sequences, one scenario per test.
#include "firmware/behaviour/behaviour_machine.hpp"

#include <gtest/gtest.h>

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
  (void)s.tick(declared);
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
  s.start_and_reach_area();
  s.run_for(29.5);
  EXPECT_EQ(s.state.behaviour, Behaviour::kFindPlume);
  s.run_for(0.5);
  EXPECT_EQ(s.state.behaviour, Behaviour::kReturnHome);
  EXPECT_TRUE(s.state.over_time);
  s.run_for(10);  // T_max does not fire again on the way home
  EXPECT_EQ(s.state.behaviour, Behaviour::kReturnHome);
}

TEST(BehaviourMachine, ASourceDeclaredBeforeTMaxIsReportedEvenOnTheTMaxStep) {
  Script s;
  s.params.t_max_s = 30;
  s.start_and_reach_area();
  s.run_for(29.8);  // the mission started one step before the area was reached: 29.9 s
  ASSERT_EQ(s.state.behaviour, Behaviour::kFindPlume);
  BehaviourInputs declared;
  declared.source_declared = true;  // declared since the last step, which was before T_max
  (void)s.tick(declared);           // this step is at T_max
  EXPECT_EQ(s.state.behaviour, Behaviour::kDeclareSource);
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

TEST(BehaviourMachine, NavigationLossOutranksEveryOtherEvent) {
  Script s;
  s.params.t_max_s = 1;
  s.start_and_reach_area();
  s.run_for(s.params.navigation_timeout_s + 0.1, Script::detection(), false);
  EXPECT_EQ(s.state.behaviour, Behaviour::kAbort);
}

TEST(BehaviourMachine, SameInputsGiveTheSameTraceBitForBit) {
  auto trace = [] {
    Script s;
    s.start_and_reach_area();
    std::vector<int> out;
    for (int i = 0; i < 2000; ++i) {
      BehaviourInputs in;
      in.new_detection = (i * 7919) % 13 == 0 && i % 400 < 200;
      in.reacquire_done = i % 333 == 0;
      (void)s.tick(in);
      out.push_back(static_cast<int>(s.state.behaviour) * 2 + (s.state.side > 0 ? 1 : 0));
    }
    return out;
  };
  EXPECT_EQ(trace(), trace());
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
