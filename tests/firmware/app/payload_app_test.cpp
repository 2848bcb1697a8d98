// The payload application over a hand-driven HAL: what it commands in each behaviour, where
// it records LCDPs, and what it does when its inputs go bad.
#include "firmware/app/payload_app.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>
#include <utility>
#include <vector>

#include "fake_hal.hpp"

namespace {

using cpt::app::PayloadApp;
using cpt::app::PayloadParams;
using cpt::behaviour::Behaviour;
using cpt::hal::Vec2;

// The direction of the track over ground that a heading makes good: the vehicle's velocity
// through the water (speed_mps along heading_rad) plus the current.
double track_made_good_rad(double heading_rad, double speed_mps, Vec2 current_mps) {
  return std::atan2(speed_mps * std::sin(heading_rad) + current_mps.y,
                    speed_mps * std::cos(heading_rad) + current_mps.x);
}

// a - b, in [-pi, pi].
double angle_between(double a, double b) { return std::remainder(a - b, 2 * std::numbers::pi); }

struct AppTest : ::testing::Test {
  cpt::test::FakeHal hal;
  std::unique_ptr<PayloadApp> app = std::make_unique<PayloadApp>(hal.payload_hal());
  PayloadParams params;

  void SetUp() override { ASSERT_EQ(app->configure(params), cpt::hal::Status::kOk); }

  // Runs the main loop every 10 ms for `seconds` with the vehicle held at p.
  void run(double seconds, Vec2 p, double concentration = 0.0, double heading = 0.0) {
    hal.run(*app, seconds, p, heading, concentration);
  }
  // Runs the main loop every 10 ms over steps from_step..to_step of what a sensor with a 0.5 s
  // first-order lag reads on entering `water` (step i: i * 10 ms after), the vehicle held at p.
  void lagged_rise(Vec2 p, double water, int from_step, int to_step) {
    for (int i = from_step; i <= to_step; ++i) {
      hal.now += 10'000;
      hal.sense(p, 0.0, water * (1.0 - std::exp(-0.01 * i / 0.5)));
      app->run_once(hal.now);
    }
  }
  Behaviour behaviour() const { return app->telemetry().behaviour; }
  // The declarations reported to the mission log so far.
  std::vector<cpt::hal::LogRecord> source_reports() const {
    return hal.records_of(cpt::hal::LogEvent::kSourceDeclared);
  }
};

TEST_F(AppTest, StartsWithATransitTowardTheSearchArea) {
  run(0.5, params.mission.home_m);
  EXPECT_EQ(behaviour(), Behaviour::kTransit);
  ASSERT_FALSE(hal.commands.empty());
  const auto& c = hal.commands.back();
  EXPECT_DOUBLE_EQ(c.speed_mps, params.mission.cruise_speed_mps);
  EXPECT_DOUBLE_EQ(c.depth_m, params.mission.depth_m);
  // Home (110, 40) to the entry point: home clamped into the search lanes, (95, 40): west.
  EXPECT_NEAR(std::abs(c.heading_rad), std::numbers::pi, 1e-9);
}

TEST_F(AppTest, RejectsInvalidParametersAndThenRunsNothing) {
  cpt::test::FakeHal other;
  PayloadApp bad(other.payload_hal());
  PayloadParams p;
  p.siz.n_min = 9;
  p.siz.n_ini = 3;
  EXPECT_EQ(bad.configure(p), cpt::hal::Status::kInvalidArgument);
  EXPECT_FALSE(bad.configured());
  other.sense({0, 0}, 0, 0);
  bad.run_once(10'000);
  EXPECT_TRUE(other.commands.empty());
  EXPECT_EQ(other.arms, 0);  // no watchdog armed, none kicked
  EXPECT_EQ(other.kicks, 0);
}

// A refused set changes nothing: the application flies on with the set it had (here a detector
// threshold raised in the same set as a queue it cannot hold). PayloadParams::validate()
// refuses it before any module sees it (payload_params_test.cpp shows that it refuses every
// set a module would); configure()'s module copies are the second line behind it.
TEST_F(AppTest, ARefusedSetLeavesThePreviousOneFlying) {
  run(0.5, params.mission.home_m);
  PayloadParams refused = params;
  refused.detector.threshold = 1e12;
  refused.siz.n_ini = PayloadApp::kLcdpCapacity + 1;
  refused.siz.n_min = 3;
  EXPECT_EQ(app->configure(refused), cpt::hal::Status::kInvalidArgument);
  EXPECT_TRUE(app->configured());
  run(0.3, {50, 0}, 1e11);  // above the old threshold, below the refused one
  EXPECT_EQ(behaviour(), Behaviour::kTrackIn);
}

// The watchdog is armed by configure() and kicked by the control task: a clock that steps
// back, on which the scheduler runs nothing, stops the kicks so that the watchdog resets the
// board instead of leaving it holding its last set-point.
TEST_F(AppTest, AClockThatStepsBackStopsKickingTheWatchdog) {
  EXPECT_EQ(hal.arms, 1);
  run(1.0, params.mission.home_m);
  EXPECT_EQ(hal.kicks, 10);  // every control step, 10 a second
  const std::size_t commands = hal.commands.size();
  hal.now -= 500'000;
  run(0.4, params.mission.home_m);  // still behind the newest time the scheduler saw
  EXPECT_EQ(hal.kicks, 10);
  EXPECT_EQ(hal.commands.size(), commands);
  EXPECT_EQ(app->scheduler().clock_faults(), 40u);
}

// The stall is logged when it begins, once, whatever its length, and again for a second one:
// the health task, which logs the other faults, does not run while the clock is behind.
TEST_F(AppTest, AClockThatStepsBackLogsEachStallOnce) {
  run(1.0, params.mission.home_m);
  const auto stalls = [&] {
    return std::count_if(hal.records.begin(), hal.records.end(), [](const auto& r) {
      return r.event == cpt::hal::LogEvent::kFault &&
             r.values[0] == static_cast<double>(cpt::app::FaultCode::kClockBehind);
    });
  };
  EXPECT_EQ(stalls(), 0);
  hal.now -= 500'000;
  run(0.4, params.mission.home_m);
  ASSERT_EQ(stalls(), 1);
  run(0.5, params.mission.home_m);  // past the newest time again: tasks run
  EXPECT_EQ(stalls(), 1);
  const std::uint32_t faults_before = app->scheduler().clock_faults();
  hal.now -= 300'000;
  run(0.2, params.mission.home_m);
  ASSERT_EQ(stalls(), 2);
  const auto& last = *std::find_if(hal.records.rbegin(), hal.records.rend(), [](const auto& r) {
    return r.event == cpt::hal::LogEvent::kFault;
  });
  EXPECT_EQ(last.values[1], static_cast<double>(faults_before + 1));  // the stall's first
}

TEST_F(AppTest, AWatchdogThatRefusesToArmIsCountedAndLogged) {
  cpt::test::FakeHal other;
  other.arm_answer = cpt::hal::Status::kIoError;
  PayloadApp a(other.payload_hal());
  ASSERT_EQ(a.configure(params), cpt::hal::Status::kOk);  // the mission can still fly
  EXPECT_EQ(a.telemetry().watchdog_arm_failures, 1u);
  ASSERT_FALSE(other.records.empty());
  EXPECT_EQ(other.records.back().event, cpt::hal::LogEvent::kFault);
  EXPECT_EQ(other.records.back().values[0],
            static_cast<double>(cpt::app::FaultCode::kWatchdogArm));
  // A board without a watchdog answers kNotReady: nothing wrong.
  cpt::test::FakeHal none;
  none.arm_answer = cpt::hal::Status::kNotReady;
  PayloadApp b(none.payload_hal());
  ASSERT_EQ(b.configure(params), cpt::hal::Status::kOk);
  EXPECT_EQ(b.telemetry().watchdog_arm_failures, 0u);
  EXPECT_TRUE(none.records.empty());
}

// A payload that boots before the vehicle computer publishes navigation waits in Idle, and
// starts once navigation arrives.
TEST(AppStart, WithoutNavigationTheStartWaitsForIt) {
  cpt::test::FakeHal hal;
  PayloadApp app(hal.payload_hal());
  ASSERT_EQ(app.configure(PayloadParams{}), cpt::hal::Status::kOk);  // auto_start
  for (int i = 0; i < 800; ++i) {  // 8 s: longer than the navigation timeout
    hal.now += 10'000;
    app.run_once(hal.now);
  }
  EXPECT_EQ(app.telemetry().behaviour, Behaviour::kIdle);
  EXPECT_FALSE(app.telemetry().mission_started);
  hal.run(app, 0.5, PayloadParams{}.mission.home_m, 0.0, 0.0);
  EXPECT_EQ(app.telemetry().behaviour, Behaviour::kTransit);
  EXPECT_TRUE(app.telemetry().mission_started);
}

// A sensor read that fails for the device's own reason is counted per sensor; "nothing new"
// is not a fault.
TEST_F(AppTest, SensorDeviceErrorsAreCountedPerSensor) {
  run(0.5, params.mission.home_m);
  const auto& t = app->telemetry();
  EXPECT_EQ(t.chemical_device_errors + t.dvl_device_errors + t.navigation_device_errors, 0u);
  hal.chemical_fault = cpt::hal::Status::kIoError;
  hal.dvl_fault = cpt::hal::Status::kCorrupt;
  run(0.2, params.mission.home_m);  // 10 acquire ticks
  EXPECT_EQ(t.chemical_device_errors, 10u);
  EXPECT_EQ(t.dvl_device_errors, 10u);
  EXPECT_EQ(t.navigation_device_errors, 0u);
  hal.nav_fault = cpt::hal::Status::kStale;
  run(0.2, params.mission.home_m);
  EXPECT_EQ(t.navigation_device_errors, 10u);
  hal.chemical_fault = cpt::hal::Status::kWouldBlock;  // busy, nothing new: no fault
  run(0.2, params.mission.home_m);
  EXPECT_EQ(t.chemical_device_errors, 20u);
}

// The health task (once a second) writes each sensor fault counter that grew to the mission
// log, the board's only record: once, with its new value (not by how much it grew).
TEST_F(AppTest, GrownSensorFaultCountersReachTheMissionLog) {
  using cpt::app::FaultCode;
  using cpt::hal::Status;
  // The kFault records logged since the last call, as (code, value), in code order.
  const auto faults = [&] {
    std::vector<std::pair<double, double>> out;
    for (const auto& r : hal.records_of(cpt::hal::LogEvent::kFault)) {
      out.emplace_back(r.values[0], r.values[1]);
    }
    std::sort(out.begin(), out.end());
    hal.records.clear();
    return out;
  };
  const auto fault = [](FaultCode code, double value) {
    return std::pair<double, double>{static_cast<double>(code), value};
  };
  run(0.5, params.mission.home_m);
  (void)faults();
  // Before the health task at 1.05 s, each counter grows to a value of its own: a read error
  // on every acquire tick (every 20 ms) of 10 ticks for the chemical sensor, 5 for the DVL and
  // 3 for navigation; and 7 samples the chemical sensor's queue had no room for.
  hal.chemical_fault = Status::kIoError;
  run(0.2, params.mission.home_m);
  hal.chemical_fault = Status::kOk;
  hal.dvl_fault = Status::kCorrupt;
  run(0.1, params.mission.home_m);
  hal.dvl_fault = Status::kOk;
  hal.nav_fault = Status::kStale;
  run(0.06, params.mission.home_m);
  hal.nav_fault = Status::kOk;
  hal.chemical_overruns = 7;
  run(2.0, params.mission.home_m);  // health ticks at 1.05 s and 2.05 s: the second logs nothing
  const std::vector<std::pair<double, double>> grown{
      fault(FaultCode::kChemicalOverruns, 7), fault(FaultCode::kChemicalDeviceErrors, 10),
      fault(FaultCode::kDvlDeviceErrors, 5), fault(FaultCode::kNavigationDeviceErrors, 3)};
  EXPECT_EQ(faults(), grown);
  hal.dvl_fault = Status::kCorrupt;
  run(0.04, params.mission.home_m);  // two more DVL errors
  hal.dvl_fault = Status::kOk;
  run(1.0, params.mission.home_m);  // the health tick at 3.05 s
  const std::vector<std::pair<double, double>> dvl_again{fault(FaultCode::kDvlDeviceErrors, 7)};
  EXPECT_EQ(faults(), dvl_again);
}

// Once a second, 50 ms past, the health task logs the LCDPs recorded and the samples each
// sensor has had rejected, in that order: here 7 chemical samples (NaN), 3 DVL pings and 2
// navigation samples (both flagged invalid), all rejected between the first two snapshots.
TEST_F(AppTest, TheHealthTaskLogsACounterSnapshotEverySecond) {
  run(0.5, params.mission.home_m);
  for (int i = 1; i <= 20; ++i) {  // 0.51 .. 0.70 s: acquire reads DVL and navigation on even i
    hal.now += 10'000;
    hal.sense(params.mission.home_m, 0.0, i <= 7 ? std::nan("") : 0.0);
    if (i == 2 || i == 4 || i == 6) hal.dvl.bottom_valid = false;
    if (i == 8 || i == 10) hal.nav.valid = false;
    app->run_once(hal.now);
  }
  run(0.5, params.mission.home_m);  // to 1.2 s
  const auto snapshots = hal.records_of(cpt::hal::LogEvent::kCounterSnapshot);
  ASSERT_EQ(snapshots.size(), 2u);
  EXPECT_EQ(snapshots[0].time_us, 50'000u);
  EXPECT_EQ(snapshots[0].values, (std::array<double, 4>{0, 0, 0, 0}));
  EXPECT_EQ(snapshots[1].time_us, 1'050'000u);
  EXPECT_EQ(snapshots[1].values, (std::array<double, 4>{0, 7, 3, 2}));
}

// Each change of behaviour is logged with where from, where to and the event that made it.
// A detection that restarts Track-In is no change.
TEST_F(AppTest, EachBehaviourChangeIsLoggedWithItsEvent) {
  run(0.5, params.mission.home_m);
  run(0.5, {95, 40});       // the entry point
  run(0.5, {70, 10}, 1e6);  // in the plume for five control steps
  ASSERT_EQ(behaviour(), Behaviour::kTrackIn);
  const auto change = [](Behaviour from, Behaviour to, cpt::behaviour::Event e) {
    return std::array<double, 3>{static_cast<double>(from), static_cast<double>(to),
                                 static_cast<double>(e)};
  };
  std::vector<std::array<double, 3>> changes;
  for (const auto& r : hal.records_of(cpt::hal::LogEvent::kBehaviourChange)) {
    changes.push_back({r.values[0], r.values[1], r.values[2]});
  }
  using cpt::behaviour::Event;
  const std::vector<std::array<double, 3>> want{
      change(Behaviour::kIdle, Behaviour::kTransit, Event::kStart),
      change(Behaviour::kTransit, Behaviour::kFindPlume, Event::kArrived),
      change(Behaviour::kFindPlume, Behaviour::kTrackIn, Event::kDetection)};
  EXPECT_EQ(changes, want);
}

// A command the vehicle computer refuses (busy, a bus error) is counted, and the application
// flies on: the control task keeps running and its later commands go through.
TEST_F(AppTest, CommandsTheSinkRefusesAreCountedAndTheMissionFliesOn) {
  run(0.5, params.mission.home_m);
  EXPECT_EQ(app->telemetry().commands_rejected, 0u);
  const std::size_t sent = hal.commands.size();
  const int kicks = hal.kicks;
  hal.send_answer = cpt::hal::Status::kWouldBlock;
  run(0.5, params.mission.home_m);  // five control steps (every 100 ms)
  EXPECT_EQ(app->telemetry().commands_rejected, 5u);
  EXPECT_EQ(hal.commands.size(), sent);
  EXPECT_EQ(hal.kicks, kicks + 5);
  hal.send_answer = cpt::hal::Status::kOk;
  run(0.5, {95, 40});  // at the entry point: on to Find-Plume
  EXPECT_EQ(behaviour(), Behaviour::kFindPlume);
  EXPECT_EQ(hal.commands.size(), sent + 5);
  EXPECT_EQ(app->telemetry().commands_rejected, 5u);
}

// A record the mission log refuses (full) is counted, not retried, and the mission flies on.
TEST_F(AppTest, LogRecordsTheLogRefusesAreCountedAndTheMissionFliesOn) {
  run(0.5, params.mission.home_m);
  EXPECT_EQ(app->telemetry().log_records_dropped, 0u);
  const std::size_t written = hal.records.size();
  hal.write_answer = cpt::hal::Status::kCapacity;
  // Two records refused: the 1.05 s counter snapshot and the change Transit -> Find-Plume.
  run(1.0, {95, 40});
  EXPECT_EQ(behaviour(), Behaviour::kFindPlume);
  EXPECT_EQ(app->telemetry().log_records_dropped, 2u);
  EXPECT_EQ(hal.records.size(), written);
  hal.write_answer = cpt::hal::Status::kOk;
  run(1.0, {95, 40});  // the 2.05 s snapshot
  EXPECT_EQ(app->telemetry().log_records_dropped, 2u);
  ASSERT_EQ(hal.records.size(), written + 1);
  EXPECT_EQ(hal.records.back().event, cpt::hal::LogEvent::kCounterSnapshot);
}

// A control step without a valid flow estimate (no DVL, or too few pings in the window yet) is
// counted; once the estimate is valid the count stops.
TEST_F(AppTest, ControlStepsWithoutAFlowEstimateAreCounted) {
  for (int i = 0; i < 100; ++i) {  // the first second without a DVL: ten control steps
    hal.now += 10'000;
    hal.sense(params.mission.home_m, 0.0, 0.0);
    hal.have_dvl = false;
    app->run_once(hal.now);
  }
  ASSERT_EQ(behaviour(), Behaviour::kTransit);
  EXPECT_FALSE(app->telemetry().flow.valid);
  EXPECT_EQ(app->telemetry().control_steps_without_flow, 10u);
  // Half a second more at the entry point, still without: the step that starts Find-Plume
  // reads the estimate twice (the lanes' direction, then the steering) and is one step.
  for (int i = 0; i < 50; ++i) {
    hal.now += 10'000;
    hal.sense({95, 40}, 0.0, 0.0);
    hal.have_dvl = false;
    app->run_once(hal.now);
  }
  ASSERT_EQ(behaviour(), Behaviour::kFindPlume);
  EXPECT_EQ(app->telemetry().control_steps_without_flow, 15u);
  run(0.3, params.mission.home_m);  // the DVL is back
  ASSERT_TRUE(app->telemetry().flow.valid);
  const std::uint32_t before = app->telemetry().control_steps_without_flow;
  run(1.0, params.mission.home_m);
  EXPECT_EQ(app->telemetry().control_steps_without_flow, before);
}

// Telemetry's health is current: navigation_ok and detecting go false once their samples age.
TEST_F(AppTest, TelemetrySaysWhenNavigationAndTheDetectionAreNoLongerFresh) {
  run(0.5, params.mission.home_m);
  run(0.2, {50, 0}, 1e11);  // a control step (every 100 ms) after the first detection
  EXPECT_TRUE(app->telemetry().navigation_ok);
  EXPECT_TRUE(app->telemetry().detecting);
  for (int i = 0; i < 150; ++i) {  // 1.5 s of silence from every sensor
    hal.now += 10'000;
    app->run_once(hal.now);
  }
  EXPECT_FALSE(app->telemetry().navigation_ok);
  EXPECT_FALSE(app->telemetry().detecting);
}

// The first Track-In heads up-flow offset by beta to the left (side +1, the machine's first
// side); the bow crabs into the 1 m/s current so that the track over ground holds that line.
// Once Track-In expires without another detection, Track-Out counter-turns to up-flow offset
// by cast_rad on the other side. The vehicle is held at (50, 0); the flow runs toward +x, so
// up-flow is pi, and each set-point is the lookahead_m (20 m) point along the track, well
// inside the fence.
TEST_F(AppTest, ADetectionStartsTrackInTowardUpFlowWithTheOffset) {
  run(0.5, params.mission.home_m);
  run(0.3, {50, 0}, 1e6);
  ASSERT_EQ(behaviour(), Behaviour::kTrackIn);
  const double upflow = std::numbers::pi;
  const double speed = params.mission.cruise_speed_mps;
  const double ahead = params.mission.lookahead_m;
  const double track_in = upflow + params.behaviour.beta_rad;  // 200 degrees
  EXPECT_NEAR(app->telemetry().goal_m.x, 50.0 + ahead * std::cos(track_in), 1e-9);  // 31.21
  EXPECT_NEAR(app->telemetry().goal_m.y, ahead * std::sin(track_in), 1e-9);         // -6.84
  EXPECT_NEAR(angle_between(track_made_good_rad(app->telemetry().command.heading_rad, speed,
                                                hal.flow_mps),
                            track_in),
              0.0, 1e-9);

  run(params.behaviour.track_in_s + 0.2, {50, 0}, 0.0);  // longer than Track-In, not lambda
  ASSERT_EQ(behaviour(), Behaviour::kTrackOut);
  const double track_out = upflow - params.behaviour.cast_rad;  // 100 degrees
  EXPECT_NEAR(app->telemetry().goal_m.x, 50.0 + ahead * std::cos(track_out), 1e-9);  // 46.53
  EXPECT_NEAR(app->telemetry().goal_m.y, ahead * std::sin(track_out), 1e-9);         // 19.70
  EXPECT_NEAR(angle_between(track_made_good_rad(app->telemetry().command.heading_rad, speed,
                                                hal.flow_mps),
                            track_out),
              0.0, 1e-9);
  EXPECT_EQ(app->telemetry().geofence_clamps, 0u);  // every set-point so far was inside it
}

TEST_F(AppTest, LosingContactForLambdaRecordsAnLcdpAtTheLastDetection) {
  run(0.5, params.mission.home_m);
  run(0.2, {40, 3}, 1e6);     // detections at (40, 3)
  run(0.2, {41, 3}, 1e6);     // the last ones at (41, 3)
  run(params.behaviour.lambda_s + 0.5, {45, 3}, 0.0);
  EXPECT_EQ(behaviour(), Behaviour::kReacquire);
  ASSERT_EQ(app->lcdps().size(), 1u);
  EXPECT_EQ(app->lcdps().at(0).position_m, (Vec2{41, 3}));
  EXPECT_NEAR(app->lcdps().at(0).upflow_rad, std::numbers::pi, 1e-9);
  EXPECT_EQ(app->telemetry().lcdps, 1u);
  // The cloverleaf is centred on the LCDP (41, 3), not on the vehicle (45, 3): its first leaf
  // runs leaf_length_m down-flow (+x) from there, to (61, 3).
  const Vec2 g = app->telemetry().goal_m;
  EXPECT_NEAR(g.x, 41.0 + params.cloverleaf.leaf_length_m, 1e-9);
  EXPECT_NEAR(g.y, 3.0, 1e-9);
}

// Contact lost after a detection made while navigation was stale: that detection has no
// position and the one before it is not where the contact was lost, so no LCDP is recorded,
// and the count says so.
TEST_F(AppTest, NoLcdpAtAnOlderDetectionWhenTheLastOneHadNoPosition) {
  run(0.5, params.mission.home_m);
  run(0.2, {40, 3}, 1e6);  // located detections at (40, 3)
  for (int i = 0; i < 150; ++i) {  // 1.5 s without navigation, still in the plume
    hal.now += 10'000;
    hal.dvl.time_us = hal.now;
    hal.chemical.push_back({hal.now, 1e6, true});
    app->run_once(hal.now);
  }
  run(params.behaviour.lambda_s + 0.5, {45, 3}, 0.0);  // navigation back, contact lost
  EXPECT_EQ(behaviour(), Behaviour::kReacquire);
  EXPECT_EQ(app->lcdps().size(), 0u);
  EXPECT_EQ(app->telemetry().lcdps_without_position, 1u);
  // The cast is centred where the vehicle is, (45, 3), not on the older detection (40, 3):
  // its first leaf runs leaf_length_m down-flow (+x) from there, to (65, 3).
  EXPECT_NEAR(app->telemetry().goal_m.x, 45.0 + params.cloverleaf.leaf_length_m, 1e-9);
  EXPECT_NEAR(app->telemetry().goal_m.y, 3.0, 1e-9);
}

// Before any flow estimate, Track-In steers by the fallback up-flow direction every other
// behaviour uses, the vehicle's heading, as it was when tracking began: not by an estimate
// that does not exist (0 rad), and not by the heading of the moment, which the command itself
// turns (a vehicle that follows its set-point would circle).
TEST(AppTrackIn, BeforeTheFirstFlowEstimateTrackInHoldsTheHeadingItBeganOn) {
  cpt::test::FakeHal hal;
  PayloadApp app(hal.payload_hal());
  PayloadParams p;
  ASSERT_EQ(app.configure(p), cpt::hal::Status::kOk);
  hal.have_dvl = false;  // no DVL at all: no flow estimate
  double heading = 2.0;
  int tracking_steps = 0;
  for (int i = 0; i < 300; ++i) {  // 3 s, the vehicle turning at once to each set-point
    hal.now += 10'000;
    hal.nav = {hal.now, {50, 0}, heading, 2.0, true};
    hal.have_nav = true;
    hal.chemical.push_back({hal.now, i < 15 || i > 40 ? 0.0 : 1e11, true});
    app.run_once(hal.now);
    const Behaviour b = app.telemetry().behaviour;
    if (b != Behaviour::kTrackIn && b != Behaviour::kTrackOut) continue;
    ++tracking_steps;
    ASSERT_FALSE(app.telemetry().flow.valid);
    EXPECT_DOUBLE_EQ(app.telemetry().upflow_rad, 2.0) << i;
    const double offset = b == Behaviour::kTrackIn ? p.behaviour.beta_rad : p.behaviour.cast_rad;
    const double off = std::remainder(app.telemetry().command.heading_rad - 2.0,
                                      2 * std::numbers::pi);
    EXPECT_NEAR(std::abs(off), offset, 1e-9) << i;
    heading = app.telemetry().command.heading_rad;
  }
  EXPECT_GT(tracking_steps, 200);  // Track-In, then Track-Out after the last detection
}

// The same application with Find-Plume restarting below the last detection after a failed
// cast (FindPlumeParams::restart_at_last_detection).
struct RestartingAppTest : AppTest {
  void SetUp() override {
    params.find_plume.restart_at_last_detection = true;
    AppTest::SetUp();
  }
};

// Detections at (40, 3), contact lost, then the whole cloverleaf flown (the vehicle held on
// each of its goals in turn) without another detection: Find-Plume again.
void lose_the_plume_at_40_3_and_give_up_the_cast(AppTest& t) {
  t.run(0.5, t.params.mission.home_m);
  t.run(0.2, {40, 3}, 1e6);
  t.run(t.params.behaviour.lambda_s + 0.5, {45, 3}, 0.0);
  ASSERT_EQ(t.behaviour(), Behaviour::kReacquire);
  for (int i = 0; i < 200 && t.behaviour() == Behaviour::kReacquire; ++i) {
    t.run(0.2, t.app->telemetry().goal_m, 0.0);
  }
  ASSERT_EQ(t.behaviour(), Behaviour::kFindPlume);
}

TEST_F(AppTest, AfterAFailedCastFindPlumeStartsItsLanesWhereTheVehicleIs) {
  lose_the_plume_at_40_3_and_give_up_the_cast(*this);
  // The cast ends on its centre, the LCDP: the first lane runs across the flow from x = 40.
  EXPECT_NEAR(app->telemetry().goal_m.x, 40.0, 1e-6);
}

TEST_F(RestartingAppTest, AfterAFailedCastFindPlumeStartsItsLanesBelowTheLastDetection) {
  lose_the_plume_at_40_3_and_give_up_the_cast(*this);
  // Flow toward +x: restart_downflow_m (20 m) below the last detection is x = 60.
  EXPECT_NEAR(app->telemetry().goal_m.x, 40.0 + params.find_plume.restart_downflow_m, 1e-6);
}

// The same application with Find-Plume focusing on traces fainter than a detection
// (FindPlumeParams::trace_threshold).
struct TraceFocusAppTest : AppTest {
  void SetUp() override {
    params.find_plume.trace_threshold = 0.2 * params.detector.threshold;
    AppTest::SetUp();
  }
  // Transit from home ends at the entry point (95, 40): Find-Plume's first lane runs from
  // there toward y = -45.
  void start_searching() {
    run(0.5, params.mission.home_m);
    run(0.5, {95, 40});
    ASSERT_EQ(behaviour(), Behaviour::kFindPlume);
    ASSERT_NEAR(app->telemetry().goal_m.y, -45.0, 1e-6);
  }
};

TEST_F(TraceFocusAppTest, AFaintTraceInFindPlumeNarrowsTheLaneAroundIt) {
  start_searching();
  run(0.3, {70, 10}, 0.5 * params.detector.threshold);  // a trace, not a detection
  EXPECT_EQ(behaviour(), Behaviour::kFindPlume);
  EXPECT_EQ(app->lcdps().size(), 0u);
  // The lane now ends focus_half_width_m past the trace.
  EXPECT_NEAR(app->telemetry().goal_m.x, 70.0, 1e-6);
  EXPECT_NEAR(app->telemetry().goal_m.y, 10.0 - params.find_plume.focus_half_width_m, 1e-6);
}

TEST_F(TraceFocusAppTest, ClearWaterAndTracesOutsideFindPlumeChangeNothing) {
  run(0.5, params.mission.home_m, 0.5 * params.detector.threshold);  // in Transit
  EXPECT_EQ(behaviour(), Behaviour::kTransit);
  run(0.5, {95, 40});
  ASSERT_EQ(behaviour(), Behaviour::kFindPlume);
  run(0.3, {70, 10}, 0.1 * params.detector.threshold);  // below the trace threshold
  EXPECT_NEAR(app->telemetry().goal_m.y, -45.0, 1e-6);
}

// The same, with the fluorometer's 0.5 s response undone (detector.response_time_s). A
// reading that jumps between two samples is compensated to about 50 times the jump (the fake
// sensor's samples are 10 ms apart, through a 0.5 s lag), as a noise spike would be.
struct CompensatedTraceFocusAppTest : TraceFocusAppTest {
  void SetUp() override {
    params.detector.response_time_s = 0.5;
    TraceFocusAppTest::SetUp();
  }
  void trace_on_sensor_reading() {
    params.find_plume.trace_on_sensor_reading = true;
    ASSERT_EQ(app->configure(params), cpt::hal::Status::kOk);
  }
  // A jump from clean water to a reading a twentieth of the trace threshold: a trace only
  // once compensated (2.5 times the trace threshold, not a detection).
  static constexpr double kJumpFractionOfTrace = 0.05;
};

TEST_F(CompensatedTraceFocusAppTest, AJumpThatOnlyTheCompensationLiftsIsATraceByDefault) {
  start_searching();
  run(0.3, {70, 10}, kJumpFractionOfTrace * params.find_plume.trace_threshold);
  EXPECT_EQ(behaviour(), Behaviour::kFindPlume);
  EXPECT_NEAR(app->telemetry().goal_m.y, 10.0 - params.find_plume.focus_half_width_m, 1e-6);
}

TEST_F(CompensatedTraceFocusAppTest, ReadOnTheSensorTheSameJumpIsNoTrace) {
  trace_on_sensor_reading();
  start_searching();
  run(0.3, {70, 10}, kJumpFractionOfTrace * params.find_plume.trace_threshold);
  EXPECT_EQ(behaviour(), Behaviour::kFindPlume);
  EXPECT_NEAR(app->telemetry().goal_m.y, -45.0, 1e-6);  // the lane as it was
}

TEST_F(CompensatedTraceFocusAppTest, ReadOnTheSensorAReadingRisingAboveTheThresholdIsATrace) {
  trace_on_sensor_reading();
  start_searching();
  // The lag's own rise toward water at twice the trace threshold (two fifths of the
  // detector's): the compensation sees that water from the first sample on, no detection;
  // the reading crosses the trace threshold only after about 0.35 s.
  const double water = 2.0 * params.find_plume.trace_threshold;
  lagged_rise({70, 10}, water, 1, 30);  // the reading at 0.3 s: 0.9 times the trace threshold
  EXPECT_NEAR(app->telemetry().goal_m.y, -45.0, 1e-6);
  lagged_rise({70, 10}, water, 31, 100);
  EXPECT_EQ(behaviour(), Behaviour::kFindPlume);
  EXPECT_NEAR(app->telemetry().goal_m.y, 10.0 - params.find_plume.focus_half_width_m, 1e-6);
}

// The same application told where the source is suspected to be
// (FindPlumeParams::go_to_suspected_source).
struct SuspectedSourceAppTest : AppTest {
  void SetUp() override {
    params.find_plume.go_to_suspected_source = true;
    params.find_plume.suspected_source_m = {30, -10};
    params.find_plume.suspected_source_passes = 2;
    AppTest::SetUp();
  }
};

TEST_F(SuspectedSourceAppTest, FindPlumeFliesThroughTheSuspectedSourceBeforeItsLanes) {
  run(0.5, params.mission.home_m);
  run(0.5, {95, 40});  // the entry point: Transit is over
  ASSERT_EQ(behaviour(), Behaviour::kFindPlume);
  EXPECT_NEAR(app->telemetry().goal_m.x, 30.0, 1e-6);
  EXPECT_NEAR(app->telemetry().goal_m.y, -10.0, 1e-6);
  const double cast = params.find_plume.suspected_source_cast_m;
  run(0.5, {31, -10});  // the first pass: out across the flow, to the roomier side (+y)
  EXPECT_NEAR(app->telemetry().goal_m.x, 30.0, 1e-6);
  EXPECT_NEAR(app->telemetry().goal_m.y, -10.0 + cast, 1e-6);
  run(0.5, {30, -10 + cast});  // out there: the leg back across through it
  EXPECT_NEAR(app->telemetry().goal_m.x, 30.0, 1e-6);
  EXPECT_NEAR(app->telemetry().goal_m.y, -10.0 - cast, 1e-6);
  run(0.5, {30, -10 - cast});  // the second pass: the first lane crosses the flow through it
  EXPECT_EQ(behaviour(), Behaviour::kFindPlume);
  EXPECT_NEAR(app->telemetry().goal_m.x, 30.0, 1e-6);
  EXPECT_NEAR(app->telemetry().goal_m.y, 45.0, 1e-6);
}

TEST_F(SuspectedSourceAppTest, TelemetryCountsThePassesLeftWhileFindPlumeApproaches) {
  run(0.5, params.mission.home_m);
  EXPECT_EQ(app->telemetry().suspected_source_passes_left, 0u);  // Transit
  run(0.5, {95, 40});
  EXPECT_EQ(app->telemetry().suspected_source_passes_left, 2u);
  run(0.5, {31, -10});  // the first pass
  EXPECT_EQ(app->telemetry().suspected_source_passes_left, 1u);
  run(0.3, {40, 0}, 1e6);  // a detection ends the search: no approach under way
  ASSERT_EQ(behaviour(), Behaviour::kTrackIn);
  EXPECT_EQ(app->telemetry().suspected_source_passes_left, 0u);
}

TEST_F(SuspectedSourceAppTest, TelemetryShowsNoApproachOnceTheLanesBegin) {
  const double cast = params.find_plume.suspected_source_cast_m;
  run(0.5, params.mission.home_m);
  run(0.5, {95, 40});
  run(0.5, {31, -10});
  run(0.5, {30, -10 + cast});
  run(0.5, {30, -10 - cast});
  ASSERT_EQ(behaviour(), Behaviour::kFindPlume);
  EXPECT_EQ(app->telemetry().suspected_source_passes_left, 0u);
}

// What a fresh application on its own HAL says to these parameters.
cpt::hal::Status configure_fresh(const PayloadParams& p) {
  cpt::test::FakeHal hal;
  PayloadApp app(hal.payload_hal());
  return app.configure(p);
}

TEST(AppParams, ATraceThresholdAtOrAboveTheDetectorsIsRejected) {
  PayloadParams p;
  p.find_plume.trace_threshold = p.detector.threshold;
  EXPECT_EQ(configure_fresh(p), cpt::hal::Status::kInvalidArgument);
  p.find_plume.trace_threshold = 0.99 * p.detector.threshold;
  EXPECT_EQ(configure_fresh(p), cpt::hal::Status::kOk);
}

TEST_F(AppTest, EnoughClusteredLcdpsDeclareTheSourceAndSendTheVehicleHome) {
  run(0.5, params.mission.home_m);
  for (int i = 0; i < params.siz.n_ini; ++i) {
    run(0.2, {12.0 + 0.5 * i, 0.3 * i}, 1e6);
    run(params.behaviour.lambda_s + 0.3, {20, 20}, 0.0);
  }
  ASSERT_TRUE(app->telemetry().source_declared);
  EXPECT_EQ(app->telemetry().declared_by, cpt::app::DeclaredBy::kSizF);
  EXPECT_NEAR(app->telemetry().source_m.x, 12.0, 1e-9);
  run(0.3, {20, 20});
  EXPECT_EQ(behaviour(), Behaviour::kReturnHome);
  const auto reports = source_reports();
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_NEAR(reports[0].values[0], 12.0, 1e-9);
  EXPECT_NEAR(reports[0].values[1], 0.0, 1e-9);
  EXPECT_EQ(reports[0].values[2], static_cast<double>(cpt::app::DeclaredBy::kSizF));
  EXPECT_EQ(reports[0].values[3], static_cast<double>(params.siz.n_ini));  // LCDPs queued
  run(0.3, params.mission.home_m);
  EXPECT_EQ(behaviour(), Behaviour::kAtHome);
  EXPECT_DOUBLE_EQ(hal.commands.back().speed_mps, 0.0);
  EXPECT_EQ(source_reports().size(), 1u);  // reported once, for the whole mission
}

// The same application with SIZ_F's peak anchor on: the declared point moves from the front
// LCDP to the strongest detection within 1 m of it, then 2 m up-flow.
struct AnchoredSizAppTest : AppTest {
  void SetUp() override {
    params.siz.anchor_radius_m = 1.0;
    params.siz.anchor_shift_m = 2.0;
    AppTest::SetUp();
  }
};

TEST_F(AnchoredSizAppTest, SizDeclaresUpFlowOfTheStrongestDetectionNearItsPoint) {
  run(0.5, params.mission.home_m);
  // LCDPs at (12 + 0.5 i, 0.3 i); SIZ_F's point is the front one, (12, 0). The strongest
  // contact, (13, 0.6), is 1.17 m from it: outside the radius. The strongest inside is
  // (12.5, 0.3).
  const double strength[] = {1e6, 3e6, 9e6, 1e6, 1e6};
  ASSERT_EQ(params.siz.n_ini, 5);
  for (int i = 0; i < params.siz.n_ini; ++i) {
    run(0.2, {12.0 + 0.5 * i, 0.3 * i}, strength[i]);
    run(params.behaviour.lambda_s + 0.3, {20, 20}, 0.0);
  }
  const auto& t = app->telemetry();
  ASSERT_TRUE(t.source_declared);
  EXPECT_EQ(t.declared_by, cpt::app::DeclaredBy::kSizF);
  EXPECT_TRUE(t.siz_anchored);
  EXPECT_NEAR(t.last_siz.source_m.x, 12.0, 1e-9);  // SIZ_F's own point is kept in telemetry
  EXPECT_NEAR(t.source_m.x, 10.5, 1e-6);           // 12.5 - 2: the flow runs toward +x
  EXPECT_NEAR(t.source_m.y, 0.3, 1e-6);
  EXPECT_EQ(app->detection_peaks().size(), 5u);  // one per contact
  // The report carries the anchored point, not SIZ_F's own.
  const auto reports = source_reports();
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_NEAR(reports[0].values[0], 10.5, 1e-6);
  EXPECT_NEAR(reports[0].values[1], 0.3, 1e-6);
}

TEST_F(AppTest, ADetectionWithoutNavigationEndsARunOfDetections) {
  run(0.5, params.mission.home_m);
  run(0.2, {50, 0}, 1e6);
  ASSERT_EQ(app->detection_peaks().size(), 1u);
  // Navigation stops updating for 1.5 s (over its 1 s age limit) while detections go on.
  for (int i = 0; i < 150; ++i) {
    hal.now += 10'000;
    const auto nav = hal.nav;
    hal.sense({50, 0}, 0.0, 1e6);
    hal.nav = nav;
    app->run_once(hal.now);
  }
  run(0.2, {52, 0}, 1e6);  // the same concentration again: a new pass, not the old one
  EXPECT_EQ(app->detection_peaks().size(), 2u);
}

// The detection peaks hold the newest kDetectionPeakCapacity runs of detections; one more
// overwrites the oldest, and the telemetry counts it. Detections alternate with clean samples
// every 10 ms, so that each is a run of its own; the first, the strongest, is the one to go.
TEST_F(AppTest, ARunOfDetectionsPastThePeakCapacityOverwritesTheOldestPeakAndIsCounted) {
  run(0.5, params.mission.home_m);
  const auto one_run = [&](Vec2 at, double concentration) {
    hal.now += 10'000;
    hal.sense(at, 0.0, concentration);
    app->run_once(hal.now);
    hal.now += 10'000;
    hal.sense(at, 0.0, 0.0);
    app->run_once(hal.now);
  };
  constexpr std::size_t kCapacity = PayloadApp::kDetectionPeakCapacity;
  one_run({40, 0}, 9e6);
  for (std::size_t i = 1; i < kCapacity; ++i) one_run({50, 0}, 1e6);
  cpt::siz::DetectionPeak strongest{};
  ASSERT_EQ(app->detection_peaks().size(), kCapacity);
  EXPECT_EQ(app->telemetry().detection_peaks_overwritten, 0u);
  ASSERT_TRUE(app->detection_peaks().strongest(strongest));
  EXPECT_EQ(strongest.position_m, (Vec2{40, 0}));
  one_run({50, 0}, 1e6);
  EXPECT_EQ(app->detection_peaks().size(), kCapacity);
  EXPECT_EQ(app->telemetry().detection_peaks_overwritten, 1u);
  ASSERT_TRUE(app->detection_peaks().strongest(strongest));
  EXPECT_EQ(strongest.concentration, 1e6);  // the 9e6 run at (40, 0) is gone
}

// The same application with SIZ_F waiting for a full queue and a cluster of all of it.
struct FullQueueAppTest : AppTest {
  void SetUp() override {
    params.siz.n_ini = static_cast<std::uint16_t>(PayloadApp::kLcdpCapacity);
    params.siz.n_min = params.siz.n_ini;
    AppTest::SetUp();
  }
};

// A full LCDP queue overwrites its oldest LCDP and the telemetry counts it. The LCDPs lie
// alternately at (30, 0) and (60, 0), each 15 m (more than eps_F) from their mean: SIZ_F keeps
// no cluster of all of them, declares nothing, and the search goes on.
TEST_F(FullQueueAppTest, AnLcdpPastTheQueuesCapacityOverwritesTheOldestAndIsCounted) {
  constexpr std::size_t kCapacity = PayloadApp::kLcdpCapacity;
  run(0.5, params.mission.home_m);
  for (std::size_t i = 0; i <= kCapacity; ++i) {
    if (i == kCapacity) {
      ASSERT_EQ(app->lcdps().size(), kCapacity);
      EXPECT_EQ(app->telemetry().lcdps_overwritten, 0u);
    }
    run(0.2, i % 2 == 0 ? Vec2{30, 0} : Vec2{60, 0}, 1e6);
    run(params.behaviour.lambda_s + 0.3, {20, 20}, 0.0);
    ASSERT_EQ(behaviour(), Behaviour::kReacquire) << i;
  }
  ASSERT_FALSE(app->telemetry().source_declared);
  EXPECT_EQ(app->telemetry().lcdps, kCapacity + 1);
  EXPECT_EQ(app->lcdps().size(), kCapacity);
  EXPECT_EQ(app->telemetry().lcdps_overwritten, 1u);
  EXPECT_EQ(app->lcdps().at(0).sequence, 1u);  // the first LCDP, sequence 0, is gone
  EXPECT_EQ(app->lcdps().at(kCapacity - 1).sequence, kCapacity);
}

TEST_F(AppTest, WithoutTheAnchorSizDeclaresItsOwnPoint) {
  run(0.5, params.mission.home_m);
  for (int i = 0; i < params.siz.n_ini; ++i) {
    run(0.2, {12.0 + 0.5 * i, 0.3 * i}, i == 1 ? 9e6 : 1e6);
    run(params.behaviour.lambda_s + 0.3, {20, 20}, 0.0);
  }
  ASSERT_TRUE(app->telemetry().source_declared);
  EXPECT_FALSE(app->telemetry().siz_anchored);
  EXPECT_NEAR(app->telemetry().source_m.x, 12.0, 1e-9);
  const auto reports = source_reports();
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_NEAR(reports[0].values[0], 12.0, 1e-9);
}

// The same application with the near-source rule on: a sample 100 times the detector's
// threshold declares the source 2 m up-flow of where it was taken.
struct NearSourceAppTest : AppTest {
  void SetUp() override {
    params.near_source.concentration = 100.0 * params.detector.threshold;
    params.near_source.upflow_shift_m = 2.0;
    AppTest::SetUp();
  }
  double strong() const { return 2.0 * params.near_source.concentration; }
};

TEST_F(NearSourceAppTest, AStrongSampleWhileSearchingDeclaresTheSourceUpFlowOfIt) {
  run(0.5, params.mission.home_m);
  run(0.5, {95, 40});
  ASSERT_EQ(behaviour(), Behaviour::kFindPlume);
  run(0.05, {30, 5}, strong());
  const auto& t = app->telemetry();
  ASSERT_TRUE(t.source_declared);
  EXPECT_EQ(t.declared_by, cpt::app::DeclaredBy::kNearSource);
  EXPECT_EQ(app->lcdps().size(), 0u);  // no LCDP needed
  // The flow runs toward +x: up-flow is -x.
  EXPECT_NEAR(t.source_m.x, 28.0, 1e-6);
  EXPECT_NEAR(t.source_m.y, 5.0, 1e-6);
  run(0.3, {30, 5});
  EXPECT_EQ(behaviour(), Behaviour::kReturnHome);
  const auto reports = source_reports();
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_NEAR(reports[0].values[0], 28.0, 1e-6);
  EXPECT_NEAR(reports[0].values[1], 5.0, 1e-6);
  EXPECT_EQ(reports[0].values[2], static_cast<double>(cpt::app::DeclaredBy::kNearSource));
  EXPECT_EQ(reports[0].values[3], 0.0);  // no LCDP queued
}

// The behaviour machine sees T_max only at its control steps, every 0.1 s after the start.
// With a T_max off that grid (1.25 s: the step that sees it is at 1.3 s) a strong sample in
// between used to be declared and reported as in time, though the simulator then called the
// run over time. Such a declaration is refused and counted; the same sample before T_max is
// declared.
TEST_F(NearSourceAppTest, ADeclarationAfterTMaxIsRefusedAndCountedBeforeTheStepThatSeesIt) {
  for (const double strong_from_s : {1.20, 1.26}) {  // three 10 ms samples: one acquire tick
    cpt::test::FakeHal h;
    const auto a = std::make_unique<PayloadApp>(h.payload_hal());
    PayloadParams p = params;
    p.behaviour.t_max_s = 1.25;
    ASSERT_EQ(a->configure(p), cpt::hal::Status::kOk);
    h.run(*a, 0.3, p.mission.home_m, 0.0, 0.0);
    h.run(*a, 0.3, {95, 40}, 0.0, 0.0);
    ASSERT_EQ(a->telemetry().behaviour, Behaviour::kFindPlume);
    const std::uint64_t start_us = a->telemetry().mission_start_us;
    const auto elapsed_us = [&] { return h.now - start_us; };
    const auto step = [&](double concentration) {
      h.now += 10'000;
      h.sense({30, 5}, 0.0, concentration);
      a->run_once(h.now);
    };
    while (elapsed_us() < static_cast<std::uint64_t>(strong_from_s * 1e6 + 0.5)) step(0.0);
    for (int i = 0; i < 3; ++i) step(strong());
    ASSERT_EQ(elapsed_us(), static_cast<std::uint64_t>((strong_from_s + 0.03) * 1e6 + 0.5));
    const auto& t = a->telemetry();
    if (strong_from_s < 1.25) {
      ASSERT_TRUE(t.source_declared);
      EXPECT_LE(t.declared_at_us - start_us, 1'250'000u);
      EXPECT_EQ(t.declarations_after_t_max, 0u);
      continue;
    }
    EXPECT_FALSE(t.source_declared);
    EXPECT_GE(t.declarations_after_t_max, 1u);
    ASSERT_TRUE(cpt::behaviour::is_searching(t.behaviour));  // the step at 1.3 s is still to come
    for (int i = 0; i < 2; ++i) step(0.0);  // to 1.31 s
    EXPECT_EQ(t.behaviour, Behaviour::kReturnHome);
    EXPECT_TRUE(h.records_of(cpt::hal::LogEvent::kSourceDeclared).empty());
  }
}

TEST_F(NearSourceAppTest, TheFirstDeclarationStands) {
  run(0.5, params.mission.home_m);
  run(0.5, {95, 40});
  run(0.05, {30, 5}, strong());
  ASSERT_TRUE(app->telemetry().source_declared);
  const std::uint64_t at = app->telemetry().declared_at_us;
  run(0.05, {60, -5}, strong());  // returning home now: not searching
  EXPECT_EQ(app->telemetry().declared_at_us, at);
  EXPECT_NEAR(app->telemetry().source_m.x, 28.0, 1e-6);
  run(0.3, {60, -5}, strong());
  const auto reports = source_reports();
  ASSERT_EQ(reports.size(), 1u);  // the first, alone
  EXPECT_NEAR(reports[0].values[0], 28.0, 1e-6);
}

TEST_F(NearSourceAppTest, ADetectionBelowItsThresholdDeclaresNothing) {
  run(0.5, params.mission.home_m);
  run(0.5, {95, 40});
  run(0.3, {50, 0}, 0.5 * params.near_source.concentration);  // a detection, not enough
  EXPECT_EQ(behaviour(), Behaviour::kTrackIn);
  EXPECT_FALSE(app->telemetry().source_declared);
  EXPECT_EQ(app->telemetry().declared_by, cpt::app::DeclaredBy::kNone);
}

TEST_F(NearSourceAppTest, AfterAnLcdpThatDidNotDeclareTheRuleStillDeclares) {
  run(0.5, params.mission.home_m);
  run(0.2, {40, 3}, 0.5 * params.near_source.concentration);  // a detection, not enough
  run(params.behaviour.lambda_s + 0.3, {60, 20}, 0.0);  // lost: one LCDP, SIZ_F waits
  ASSERT_EQ(app->lcdps().size(), 1u);
  ASSERT_FALSE(app->telemetry().source_declared);
  run(0.05, {30, 5}, strong());
  ASSERT_TRUE(app->telemetry().source_declared);
  EXPECT_EQ(app->telemetry().declared_by, cpt::app::DeclaredBy::kNearSource);
  run(0.3, {30, 5});
  const auto reports = source_reports();
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_NEAR(reports[0].values[0], 28.0, 1e-6);  // 2 m up-flow (-x) of the strong sample
  EXPECT_NEAR(reports[0].values[1], 5.0, 1e-6);
  EXPECT_EQ(reports[0].values[2], static_cast<double>(cpt::app::DeclaredBy::kNearSource));
  EXPECT_EQ(reports[0].values[3], 1.0);  // the one LCDP queued
}

// The rule never declares outside the search: not before the start, and not on the way home
// after T_max (an over-time run stays one).
struct NearSourceOverTimeAppTest : NearSourceAppTest {
  void SetUp() override {
    params.mission.auto_start = false;
    params.behaviour.t_max_s = 2.0;
    NearSourceAppTest::SetUp();
  }
};

// The same, with the fluorometer's 0.5 s response undone (detector.response_time_s): the
// rule sees the compensated concentration, not the reading.
struct CompensatedNearSourceAppTest : NearSourceAppTest {
  void SetUp() override {
    params.detector.response_time_s = 0.5;
    NearSourceAppTest::SetUp();
  }
};

TEST_F(CompensatedNearSourceAppTest, AReadingThatRisesFasterThanTheLagAllowsDeclares) {
  run(0.5, params.mission.home_m);
  run(0.5, {95, 40});
  ASSERT_EQ(behaviour(), Behaviour::kFindPlume);
  // From clean water to a third of the threshold between two samples 10 ms apart: through a
  // 0.5 s lag only a concentration about 50 times that reading rises so fast.
  run(0.05, {30, 5}, params.near_source.concentration / 3.0);
  ASSERT_TRUE(app->telemetry().source_declared);
  EXPECT_EQ(app->telemetry().declared_by, cpt::app::DeclaredBy::kNearSource);
}

TEST_F(CompensatedNearSourceAppTest, ALaggedRiseToBelowTheThresholdDeclaresNothing) {
  // The reading of a 0.5 s lag in water at 0.9 times the threshold: the compensation recovers
  // that concentration, a detection, and nothing more.
  run(0.5, params.mission.home_m);
  run(0.5, {95, 40});
  const double water = 0.9 * params.near_source.concentration;
  lagged_rise({50, 0}, water, 1, 300);
  EXPECT_FALSE(app->telemetry().source_declared);
  EXPECT_EQ(behaviour(), Behaviour::kTrackIn);
  EXPECT_NEAR(app->telemetry().concentration, water, 1e-6 * water);
}

TEST_F(NearSourceOverTimeAppTest, NeitherBeforeTheStartNorOnTheWayHome) {
  run(0.5, {50, 0}, strong());
  EXPECT_EQ(behaviour(), Behaviour::kIdle);
  EXPECT_FALSE(app->telemetry().source_declared);
  app->start_mission();
  run(0.5, params.mission.home_m);
  run(3.0, {95, 40});  // Find-Plume until T_max
  ASSERT_EQ(behaviour(), Behaviour::kReturnHome);
  ASSERT_TRUE(app->telemetry().over_time);
  run(0.5, {60, 20}, strong());
  EXPECT_EQ(behaviour(), Behaviour::kReturnHome);
  EXPECT_FALSE(app->telemetry().source_declared);
  EXPECT_EQ(app->telemetry().declared_by, cpt::app::DeclaredBy::kNone);
  EXPECT_TRUE(source_reports().empty());
}

struct ConfirmingNearSourceAppTest : NearSourceAppTest {
  void SetUp() override {
    params.near_source.confirm_samples = 2;
    NearSourceAppTest::SetUp();
  }
};

TEST_F(ConfirmingNearSourceAppTest, OneStrongSampleAloneIsNotEnough) {
  run(0.5, params.mission.home_m);
  run(0.5, {95, 40});
  // One strong sample, then clean water: one sample above the rule's threshold.
  for (int i = 0; i < 3; ++i) {
    hal.now += 10'000;
    hal.sense({30, 5}, 0.0, i == 0 ? strong() : 0.0);
    app->run_once(hal.now);
  }
  run(0.3, {30, 5}, 0.0);
  EXPECT_FALSE(app->telemetry().source_declared);
  run(0.1, {30, 5}, strong());
  EXPECT_TRUE(app->telemetry().source_declared);
}

// confirm_samples counts consecutive samples the rule is given. One taken while navigation is
// stale cannot be located, so the rule never sees it: it breaks the run, as it ends a run of
// detection peaks. Before, two strong samples 2 s and 40 m apart, with clean water sampled
// between them without a fix, counted as consecutive and declared.
TEST_F(ConfirmingNearSourceAppTest, SamplesWithoutNavigationBreakTheRunOfStrongSamples) {
  run(0.5, params.mission.home_m);
  run(0.5, {95, 40});
  ASSERT_EQ(behaviour(), Behaviour::kFindPlume);
  // 10 ms: the navigation fix fresh or frozen, one chemical sample or none.
  const auto step = [&](Vec2 p, bool nav_fresh, bool sample, double concentration) {
    hal.now += 10'000;
    const auto frozen = hal.nav;
    hal.sense(p, 0.0, concentration);
    if (!nav_fresh) hal.nav = frozen;
    if (!sample) hal.chemical.pop_back();
    app->run_once(hal.now);
  };
  step({30, 5}, true, false, 0.0);                              // the last fix for a while
  for (int i = 0; i < 80; ++i) step({30, 5}, false, false, 0.0);  // the sensor silent
  step({30, 5}, false, true, strong());  // strong, located: the fix is 0.81 s old
  for (int i = 0; i < 30; ++i) step({30, 5}, false, false, 0.0);  // the fix now over 1 s old
  for (int i = 0; i < 200; ++i) step({30, 5}, false, true, 0.0);  // 2 s of clean water, unlocated
  ASSERT_FALSE(app->telemetry().navigation_ok);
  ASSERT_TRUE(cpt::behaviour::is_searching(behaviour()));  // under the 5 s timeout: no abort
  ASSERT_FALSE(app->telemetry().source_declared);
  // Navigation is back, 40 m away: one strong sample starts a run, the second declares.
  step({70, -20}, true, true, strong());
  step({70, -20}, true, false, 0.0);  // an acquire tick reads it
  EXPECT_FALSE(app->telemetry().source_declared);
  step({70, -20}, true, true, strong());
  step({70, -20}, true, false, 0.0);
  ASSERT_TRUE(app->telemetry().source_declared);
  EXPECT_EQ(app->telemetry().declared_by, cpt::app::DeclaredBy::kNearSource);
  EXPECT_NEAR(app->telemetry().source_m.x, 68.0, 1e-6);
  EXPECT_NEAR(app->telemetry().source_m.y, -20.0, 1e-6);
}

// A sample the detector refuses (here flagged invalid by the device) is not one the rule is
// given either: it breaks the run. Before, the strong samples on either side of it counted as
// consecutive and declared.
TEST_F(ConfirmingNearSourceAppTest, ASampleTheDetectorRefusesBreaksTheRunOfStrongSamples) {
  run(0.5, params.mission.home_m);
  run(0.5, {95, 40});
  ASSERT_EQ(behaviour(), Behaviour::kFindPlume);
  const auto rejected_before = app->detector().health().counters().rejected_invalid;
  // Strong, strong but invalid, strong: 10 ms apart, navigation fresh; the acquire task
  // (every 20 ms) has read them all after four steps.
  const bool valid[] = {true, false, true};
  for (int i = 0; i < 4; ++i) {
    hal.now += 10'000;
    hal.sense({30, 5}, 0.0, strong());
    if (i < 3) {
      hal.chemical.back().valid = valid[i];
    } else {
      hal.chemical.pop_back();
    }
    app->run_once(hal.now);
  }
  ASSERT_TRUE(hal.chemical.empty());
  EXPECT_EQ(app->detector().health().counters().rejected_invalid, rejected_before + 1);
  EXPECT_FALSE(app->telemetry().source_declared);
  run(0.02, {30, 5}, strong());  // the second of a new run
  ASSERT_TRUE(app->telemetry().source_declared);
  EXPECT_EQ(app->telemetry().declared_by, cpt::app::DeclaredBy::kNearSource);
}

TEST(AppParams, ANearSourceThresholdAtOrBelowTheDetectorsIsRejected) {
  PayloadParams p;
  p.near_source.concentration = p.detector.threshold;
  EXPECT_EQ(configure_fresh(p), cpt::hal::Status::kInvalidArgument);
  p.near_source.concentration = 1.01 * p.detector.threshold;
  EXPECT_EQ(configure_fresh(p), cpt::hal::Status::kOk);
  p.near_source.upflow_shift_m = -1.0;
  EXPECT_EQ(configure_fresh(p), cpt::hal::Status::kInvalidArgument);
}

// Four LCDPs recorded in a flow toward +x, the fifth after the flow has turned toward +y.
// Along the mean of the five recorded up-flow directions (mostly -x) the most up-flow LCDP is
// (12, 0); along the current up-flow direction (-y) it would be (13, -2).
void record_five_lcdps_as_the_flow_turns(AppTest& t) {
  t.run(0.5, t.params.mission.home_m);
  const Vec2 points[] = {{12, 0}, {13, -2}, {14, 1}, {15, 0}, {13.5, 0.5}};
  for (int i = 0; i < 5; ++i) {
    if (i == 4) t.hal.flow_mps = {0.0, 1.0};
    t.run(i == 4 ? 12.0 : 0.2, points[i], 1e6);  // long enough for the estimate to turn
    t.run(t.params.behaviour.lambda_s + 0.3, {20, 20}, 0.0);
  }
  ASSERT_EQ(t.app->lcdps().size(), 5u);
  ASSERT_NEAR(t.app->lcdps().at(4).upflow_rad, -std::numbers::pi / 2, 0.05);
  ASSERT_TRUE(t.app->telemetry().source_declared);
}

TEST_F(AppTest, SizRanksAlongTheMeanOfTheRecordedUpFlowDirections) {
  ASSERT_TRUE(params.siz.mean_flow_frame);  // the default
  record_five_lcdps_as_the_flow_turns(*this);
  EXPECT_EQ(app->telemetry().source_m, (Vec2{12, 0}));
  const auto reports = source_reports();
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_EQ(reports[0].values[0], 12.0);
  EXPECT_EQ(reports[0].values[1], 0.0);
}

struct CurrentFrameAppTest : AppTest {
  void SetUp() override {
    params.siz.mean_flow_frame = false;
    AppTest::SetUp();
  }
};

TEST_F(CurrentFrameAppTest, ThePapersFrameRanksAlongTheCurrentUpFlowDirection) {
  record_five_lcdps_as_the_flow_turns(*this);
  EXPECT_EQ(app->telemetry().source_m, (Vec2{13, -2}));
  const auto reports = source_reports();
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_EQ(reports[0].values[0], 13.0);
  EXPECT_EQ(reports[0].values[1], -2.0);
}

TEST_F(AppTest, StaleNavigationHoldsTheLastSetPointThenAborts) {
  run(0.5, params.mission.home_m);
  const auto before = app->telemetry().command;
  // Navigation stops updating; the other sensors go on.
  for (int i = 0; i < 300; ++i) {
    hal.now += 10'000;
    const auto nav = hal.nav;
    hal.sense(params.mission.home_m, 0.0, 0.0);
    hal.nav = nav;
    app->run_once(hal.now);
  }
  EXPECT_EQ(behaviour(), Behaviour::kTransit);  // 3 s < the 5 s timeout
  EXPECT_DOUBLE_EQ(hal.commands.back().heading_rad, before.heading_rad);
  EXPECT_GT(app->telemetry().control_steps_without_navigation, 0u);
  for (int i = 0; i < 400; ++i) {  // navigation lost at 1.5 s: the 5 s timeout ends at 6.5 s
    hal.now += 10'000;
    app->run_once(hal.now);
  }
  EXPECT_EQ(behaviour(), Behaviour::kAbort);
  EXPECT_DOUBLE_EQ(hal.commands.back().speed_mps, 0.0);
  EXPECT_DOUBLE_EQ(hal.commands.back().depth_m, 0.0);  // Abort surfaces
}

// A fix beyond guidance::within_reach (1e6 m on either axis, the bound on every point of a
// mission) is no position the vehicle can hold, and squared distances from one overflow
// (SIZ_F's cluster step). It is refused and counted as out of range, not steered on; the
// bound itself is within reach. Before, any finite fix was accepted.
TEST_F(AppTest, ANavigationFixBeyondReachIsRefusedAsOutOfRange) {
  run(0.5, params.mission.home_m);
  const auto& c = app->navigation_health().counters();
  ASSERT_EQ(c.rejected_out_of_range, 0u);
  const std::uint32_t accepted = c.accepted;
  run(0.2, {1e155, -3e200});  // 10 acquire ticks, a new fix at each
  EXPECT_EQ(c.rejected_out_of_range, 10u);
  EXPECT_EQ(c.accepted, accepted);
  EXPECT_EQ(app->telemetry().navigation.position_m, params.mission.home_m);
  run(0.2, {1e6 + 1.0, 0.0});
  run(0.2, {0.0, -1e6 - 1.0});
  EXPECT_EQ(c.rejected_out_of_range, 30u);
  EXPECT_EQ(c.accepted, accepted);
  run(1.0, {1e7, 1e7});  // over navigation_max_age_s without a usable fix
  EXPECT_FALSE(app->telemetry().navigation_ok);
  EXPECT_EQ(app->telemetry().navigation.position_m, params.mission.home_m);
  run(0.2, {1e6, -1e6});
  EXPECT_EQ(c.rejected_out_of_range, 80u);
  EXPECT_EQ(c.accepted, accepted + 10);
  EXPECT_TRUE(app->telemetry().navigation_ok);
  EXPECT_EQ(app->telemetry().navigation.position_m, (Vec2{1e6, -1e6}));
}

TEST_F(AppTest, InvalidChemicalSamplesAreCountedAndNeverDetections) {
  run(0.5, params.mission.home_m);
  for (int i = 0; i < 50; ++i) {
    hal.now += 10'000;
    hal.sense({50, 0}, 0, std::nan(""));
    app->run_once(hal.now);
  }
  EXPECT_EQ(behaviour(), Behaviour::kTransit);  // still on its way to the search area
  EXPECT_EQ(app->detector().detections(), 0u);
  EXPECT_EQ(app->detector().health().counters().rejected_non_finite, 50u);  // each one, once
}

// A sample that arrives while a pass runs is stamped after the pass's time. Read off the
// queue, it could never be offered again, so it is vetted against the clock as it is read
// (here 60 us past the pass), not refused as from the future.
TEST_F(AppTest, AChemicalSampleThatArrivesDuringThePassIsKept) {
  run(0.5, params.mission.home_m);
  const std::uint32_t accepted = app->detector().health().counters().accepted;
  const std::uint64_t base = hal.now;
  for (std::uint64_t i = 1; i <= 4; ++i) {
    const std::uint64_t pass = base + 10'000 * i;
    hal.chemical.push_back({pass + 50, 0.0, true});
    hal.now = pass + 60;  // the clock has moved on while the pass runs
    app->run_once(pass);
  }
  EXPECT_EQ(app->detector().health().counters().rejected_future, 0u);
  EXPECT_EQ(app->detector().health().counters().accepted - accepted, 4u);
  EXPECT_TRUE(hal.chemical.empty());
}

// The fake sensor samples every 10 ms, twice per acquire task: the application drains its
// queue, so every sample is vetted, once.
TEST_F(AppTest, EverySampleOfASensorFasterThanTheAcquireTaskIsVetted) {
  run(0.5, params.mission.home_m);
  const std::uint32_t before = app->detector().health().counters().accepted;
  run(1.0, params.mission.home_m);
  EXPECT_EQ(app->detector().health().counters().accepted - before, 100u);
  EXPECT_EQ(app->detector().health().counters().duplicates, 0u);
  EXPECT_TRUE(hal.chemical.empty());
}

// A burst (a driver handing over a backlog) is read kChemicalReadsPerTick samples per acquire
// tick, oldest first; the rest waits in the queue for the next ticks, none lost.
TEST_F(AppTest, ABurstLongerThanOneTicksReadsWaitsForTheNextTicks) {
  run(0.5, params.mission.home_m);
  const std::uint32_t before = app->detector().health().counters().accepted;
  constexpr std::size_t kPerTick = cpt::app::PayloadApp::kChemicalReadsPerTick;
  const std::size_t burst = 2 * kPerTick + 3;
  for (std::size_t i = 0; i < burst; ++i) {
    hal.chemical.push_back({hal.now + 1 + i, 0.0, true});
  }
  hal.now += 20'000;  // the next acquire release (20 ms after the last, from t = 0)
  hal.nav.time_us = hal.now;
  hal.dvl.time_us = hal.now;
  app->run_once(hal.now);
  EXPECT_EQ(app->detector().health().counters().accepted - before, kPerTick);
  EXPECT_EQ(hal.chemical.size(), burst - kPerTick);
  run(0.04, params.mission.home_m);  // two more ticks, which also read the 4 samples sensed
  EXPECT_EQ(app->detector().health().counters().accepted - before, burst + 4);
  EXPECT_TRUE(hal.chemical.empty());
  EXPECT_EQ(app->detector().health().counters().rejected(), 0u);
}

// One sensor never takes two samples at one time: a sample off the queue stamped with its
// predecessor's time is the same one delivered twice (or a driver stamping a burst with its
// time of receipt, against the HAL contract). It is dropped, counted in the telemetry, and
// the count reaches the mission log at the next health tick.
TEST_F(AppTest, AQueuedSampleStampedLikeTheOneBeforeIsARepeatCountedAndLogged) {
  run(0.5, params.mission.home_m);
  hal.records.clear();
  const std::uint32_t accepted = app->detector().health().counters().accepted;
  const std::uint64_t t = hal.now + 1;
  for (std::uint64_t stamp : {t, t, t, t + 1}) hal.chemical.push_back({stamp, 0.0, true});
  hal.now += 20'000;  // the next acquire release
  hal.nav.time_us = hal.now;
  hal.dvl.time_us = hal.now;
  app->run_once(hal.now);
  EXPECT_TRUE(hal.chemical.empty());
  EXPECT_EQ(app->detector().health().counters().accepted - accepted, 2u);
  EXPECT_EQ(app->telemetry().chemical_repeats, 2u);
  EXPECT_EQ(app->detector().health().counters().rejected(), 0u);
  run(1.0, params.mission.home_m);  // past the health tick at 1.05 s
  std::vector<double> logged;
  for (const auto& r : hal.records_of(cpt::hal::LogEvent::kFault)) {
    if (r.values[0] == static_cast<double>(cpt::app::FaultCode::kChemicalRepeats)) {
      logged.push_back(r.values[1]);
    }
  }
  EXPECT_EQ(logged, std::vector<double>{2.0});
}

// Samples the sensor's queue had no room for are the HAL's to count; the telemetry carries
// its count.
TEST_F(AppTest, TheSensorsOverrunsReachTheTelemetry) {
  run(0.5, params.mission.home_m);
  EXPECT_EQ(app->telemetry().chemical_overruns, 0u);
  hal.chemical_overruns = 7;
  run(0.1, params.mission.home_m);
  EXPECT_EQ(app->telemetry().chemical_overruns, 7u);
}

// The fence is the operation area [0, 100] x [-50, 50] grown to contain home (110, 40), then by
// the 5 m margin on every side: [-5, 115] x [-55, 55]. Track-In's first set-point is the point
// 20 m (lookahead_m) from the vehicle along up-flow + beta (20 degrees, side +1); where the
// vehicle is and which way the current runs put that point past each edge in turn. The goal
// is the fence's nearest point, each clamp is counted, and the command steers the track over
// ground to the clamped goal.
TEST(AppGeofence, SetPointsNeverLeaveTheGeofence) {
  const PayloadParams p;
  ASSERT_EQ(p.mission.operation_area.min_m, (Vec2{0, -50}));
  ASSERT_EQ(p.mission.operation_area.max_m, (Vec2{100, 50}));
  ASSERT_EQ(p.mission.home_m, (Vec2{110, 40}));
  ASSERT_EQ(p.mission.geofence_margin_m, 5.0);
  ASSERT_EQ(p.mission.lookahead_m, 20.0);
  const double beta = p.behaviour.beta_rad;
  const double ahead = p.mission.lookahead_m;
  struct Case {
    const char* what;
    Vec2 flow_mps;  // up-flow is the opposite way
    Vec2 at;        // where the vehicle meets the plume
    Vec2 want;      // the clamped set-point
  };
  const Case cases[] = {
      // Up-flow 0 rad: (98 + 20 cos 20, 48 + 20 sin 20) = (116.79, 54.84), past the east edge.
      {"east edge", {-1, 0}, {98, 48}, {115, 48 + ahead * std::sin(beta)}},
      // Up-flow pi/2: (50 + 20 cos 110, 48 + 20 sin 110) = (43.16, 66.79), past the north edge.
      {"north edge", {0, -1}, {50, 48}, {50 + ahead * std::cos(std::numbers::pi / 2 + beta), 55}},
      // Up-flow pi: (2 + 20 cos 200, -50 + 20 sin 200) = (-16.79, -56.84), past the south-west
      // corner.
      {"south-west corner", {1, 0}, {2, -50}, {-5, -55}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    cpt::test::FakeHal hal;
    hal.flow_mps = c.flow_mps;
    PayloadApp app(hal.payload_hal());
    ASSERT_EQ(app.configure(p), cpt::hal::Status::kOk);
    hal.run(app, 0.5, p.mission.home_m, 0.0, 0.0);  // Transit, toward a goal inside the fence
    ASSERT_EQ(app.telemetry().behaviour, Behaviour::kTransit);
    EXPECT_EQ(app.telemetry().geofence_clamps, 0u);
    for (int i = 0; i < 30 && app.telemetry().behaviour != Behaviour::kTrackIn; ++i) {
      hal.run(app, 0.01, c.at, 0.0, 1e6);
    }
    ASSERT_EQ(app.telemetry().behaviour, Behaviour::kTrackIn);  // its first control step
    const Vec2 g = app.telemetry().goal_m;
    EXPECT_NEAR(g.x, c.want.x, 1e-9);
    EXPECT_NEAR(g.y, c.want.y, 1e-9);
    EXPECT_TRUE(g.x >= -5.0 && g.x <= 115.0 && g.y >= -55.0 && g.y <= 55.0) << g.x << ", " << g.y;
    EXPECT_EQ(app.telemetry().geofence_clamps, 1u);  // this step's set-point
    const double to_goal = std::atan2(g.y - c.at.y, g.x - c.at.x);
    EXPECT_NEAR(angle_between(track_made_good_rad(app.telemetry().command.heading_rad,
                                                  p.mission.cruise_speed_mps, c.flow_mps),
                              to_goal),
                0.0, 1e-9);
  }
}

TEST_F(AppTest, TasksRunAtTheirDocumentedRates) {
  run(10.0, params.mission.home_m);
  const auto& s = app->scheduler();
  EXPECT_EQ(std::string(s.task(0).name), "acquire");
  EXPECT_EQ(s.counters(0).runs, 501u);  // 20 ms from t = 0: releases 0, 20, ..., 10000 ms
  EXPECT_EQ(s.counters(1).runs, 100u);  // 100 ms
  EXPECT_EQ(s.counters(2).runs, 10u);   // 1 s
  EXPECT_EQ(s.counters(0).slips + s.counters(1).slips + s.counters(2).slips, 0u);
}

}  // namespace
