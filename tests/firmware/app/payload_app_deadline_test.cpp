// The payload application's deadline rule (siz/deadline_rule.hpp): lead_s before T_max, a
// mission that has declared nothing reports its best estimate, marked as the deadline's, and
// goes home; a mission whose contacts were all faint, or that has not yet reached the
// deadline, declares nothing.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "fake_hal.hpp"
#include "firmware/app/payload_app.hpp"

namespace {

using cpt::app::DeclaredBy;
using cpt::app::PayloadApp;
using cpt::app::PayloadParams;
using cpt::behaviour::Behaviour;
using cpt::hal::Vec2;

constexpr double kContact = 1e6;  // a detection for the firmware's default threshold (100)

struct DeadlineAppTest : ::testing::Test {
  cpt::test::FakeHal hal;
  std::unique_ptr<PayloadApp> app = std::make_unique<PayloadApp>(hal.payload_hal());
  PayloadParams params;

  void SetUp() override {
    params.behaviour.t_max_s = 60.0;
    params.deadline.lead_s = 5.0;
    params.deadline.min_concentration = 1e5;
  }
  void configure() { ASSERT_EQ(app->configure(params), cpt::hal::Status::kOk); }

  // Runs the main loop every 10 ms for `seconds` with the vehicle held at p.
  void run(double seconds, Vec2 p, double concentration = 0.0) {
    hal.run(*app, seconds, p, 0.0, concentration);
  }
  // Seconds since the mission started.
  double mission_time_s() const {
    return static_cast<double>(hal.now - app->telemetry().mission_start_us) * 1e-6;
  }
  // One contact at `p`, lost: an LCDP there, and the vehicle casting (held at (45, 3)).
  void one_lcdp_at(Vec2 p, double concentration) {
    run(0.2, p, concentration);
    run(params.behaviour.lambda_s + 0.5, {45, 3});
    ASSERT_EQ(app->telemetry().behaviour, Behaviour::kReacquire);
  }
  void run_until_mission_time(double t_s, Vec2 p, double concentration = 0.0) {
    while (mission_time_s() < t_s) run(0.01, p, concentration);
  }
  // The declarations reported to the mission log so far.
  std::vector<cpt::hal::LogRecord> source_reports() const {
    return hal.records_of(cpt::hal::LogEvent::kSourceDeclared);
  }
  // One declaration reported, the deadline rule's.
  void expect_one_deadline_report() const {
    const auto reports = source_reports();
    ASSERT_EQ(reports.size(), 1u);
    EXPECT_EQ(reports[0].values[2], static_cast<double>(DeclaredBy::kDeadline));
  }
  // T_max 1.25 s, off the 0.1 s control grid, with a lead of 0.01 s shorter than a control
  // step; the vehicle is sent to the search area and is in Find-Plume at 0.6 s.
  void search_with_t_max_off_the_control_grid() {
    params.behaviour.t_max_s = 1.25;
    params.deadline.lead_s = 0.01;
    configure();
    run(0.3, params.mission.home_m);
    run(0.3, {95, 40});
    ASSERT_EQ(app->telemetry().behaviour, Behaviour::kFindPlume);
  }
};

TEST_F(DeadlineAppTest, DeclaresTheLoneLcdpLeadSecondsBeforeTMaxAndGoesHome) {
  configure();
  run(0.5, params.mission.home_m);
  one_lcdp_at({40, 3}, kContact);
  ASSERT_LT(static_cast<int>(app->lcdps().size()), params.siz.n_ini);  // SIZ_F waits

  run_until_mission_time(params.behaviour.t_max_s - params.deadline.lead_s - 0.2, {45, 3});
  EXPECT_FALSE(app->telemetry().source_declared);  // not yet

  run(0.5, {45, 3});
  const auto& t = app->telemetry();
  ASSERT_TRUE(t.source_declared);
  EXPECT_EQ(t.declared_by, DeclaredBy::kDeadline);
  EXPECT_EQ(t.deadline_basis, cpt::siz::DeadlineBasis::kLcdps);
  EXPECT_EQ(t.source_m, (Vec2{40, 3}));  // the LCDP itself: no shifts in these parameters
  const double declared_at_s = static_cast<double>(t.declared_at_us - t.mission_start_us) * 1e-6;
  EXPECT_GE(declared_at_s, params.behaviour.t_max_s - params.deadline.lead_s);
  EXPECT_LT(declared_at_s, params.behaviour.t_max_s - params.deadline.lead_s + 0.2);
  EXPECT_EQ(t.behaviour, Behaviour::kReturnHome);
  EXPECT_FALSE(t.over_time);  // declared in time: not an over-time run

  const auto reports = source_reports();
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_EQ(reports[0].values[0], 40.0);
  EXPECT_EQ(reports[0].values[1], 3.0);
  EXPECT_EQ(reports[0].values[2], static_cast<double>(DeclaredBy::kDeadline));
  EXPECT_EQ(reports[0].values[3], 1.0);  // the one LCDP queued
}

TEST_F(DeadlineAppTest, RanksTheLcdpsAlongTheFlowAndAnchorsAsSizFDoes) {
  params.siz.anchor_radius_m = 3.0;
  params.siz.anchor_shift_m = 2.0;
  configure();
  run(0.5, params.mission.home_m);
  one_lcdp_at({30, 3}, kContact);
  one_lcdp_at({20, 3}, 2.0 * kContact);  // up-flow of the first: the flow runs toward +x
  run_until_mission_time(params.behaviour.t_max_s - params.deadline.lead_s + 0.2, {45, 3});
  const auto& t = app->telemetry();
  ASSERT_TRUE(t.source_declared);
  EXPECT_EQ(t.declared_by, DeclaredBy::kDeadline);
  EXPECT_EQ(t.deadline_basis, cpt::siz::DeadlineBasis::kLcdps);
  EXPECT_TRUE(t.siz_anchored);
  EXPECT_NEAR(t.source_m.x, 18.0, 1e-9);  // the front LCDP's detection, 2 m up-flow
  EXPECT_NEAR(t.source_m.y, 3.0, 1e-9);
  const auto reports = source_reports();
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_NEAR(reports[0].values[0], 18.0, 1e-9);
  EXPECT_EQ(reports[0].values[3], 2.0);  // both LCDPs queued
}

TEST_F(DeadlineAppTest, WithoutAnLcdpTheStrongestDetectionIsDeclared) {
  configure();
  run(0.5, params.mission.home_m);
  run(0.2, {40, 3}, kContact);  // a contact, held: Track-In, Track-Out, no LCDP yet
  run(0.5, {41, 3}, 3.0 * kContact);
  run_until_mission_time(params.behaviour.t_max_s - params.deadline.lead_s + 0.2, {41, 3},
                         3.0 * kContact);
  const auto& t = app->telemetry();
  ASSERT_EQ(app->lcdps().size(), 0u);
  ASSERT_TRUE(t.source_declared);
  EXPECT_EQ(t.deadline_basis, cpt::siz::DeadlineBasis::kPeakOnly);
  EXPECT_EQ(t.source_m, (Vec2{41, 3}));  // no anchor shift in these parameters
  const auto reports = source_reports();
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_EQ(reports[0].values[0], 41.0);
  EXPECT_EQ(reports[0].values[1], 3.0);
  EXPECT_EQ(reports[0].values[3], 0.0);  // no LCDP
}

TEST_F(DeadlineAppTest, ALeadShorterThanTheControlPeriodStillDeclaresInTime) {
  params.deadline.lead_s = 0.05;  // the first control step at or after T_max - lead is T_max
  configure();
  run(0.5, params.mission.home_m);
  one_lcdp_at({40, 3}, kContact);
  run_until_mission_time(params.behaviour.t_max_s + 0.5, {45, 3});
  const auto& t = app->telemetry();
  ASSERT_TRUE(t.source_declared);
  EXPECT_EQ(t.declared_by, DeclaredBy::kDeadline);
  EXPECT_FALSE(t.over_time);  // the declaration outranked T_max: reported, then home
  EXPECT_EQ(t.behaviour, Behaviour::kReturnHome);
  expect_one_deadline_report();
}

// Control steps fall every 0.1 s after the start. With T_max 1.25 s and a lead of 0.01 s the
// rule is due from 1.24 s, and no step falls between that and T_max: the step at 1.2 s is
// the last one within T_max, so the rule is due there at the latest. Before, it waited for
// the step at 1.3 s, where the declaration was refused as after T_max and the run ended
// over time.
TEST_F(DeadlineAppTest, WithTMaxOffTheControlGridTheLastStepWithinItDeclares) {
  search_with_t_max_off_the_control_grid();
  if (HasFatalFailure()) return;
  run(0.05, {30, 5}, kContact);  // a detection: its peak is held
  run(1.5, {30, 5});
  const auto& t = app->telemetry();
  ASSERT_TRUE(t.source_declared);
  EXPECT_EQ(t.declared_by, DeclaredBy::kDeadline);
  EXPECT_EQ(t.deadline_basis, cpt::siz::DeadlineBasis::kPeakOnly);
  EXPECT_EQ(t.source_m, (Vec2{30, 5}));
  EXPECT_EQ(t.declared_at_us - t.mission_start_us, 1'200'000u);  // the step at 1.2 s
  EXPECT_EQ(t.declarations_after_t_max, 0u);
  EXPECT_FALSE(t.over_time);
  EXPECT_EQ(t.behaviour, Behaviour::kReturnHome);
  expect_one_deadline_report();
}

// The telemetry's deadline_basis says what a deadline declaration stood on, so it is set only
// once the declaration is made. Here the only detection comes after the last step within
// T_max (1.2 s); the step at 1.3 s has an estimate, but a declaration past T_max is refused.
// Before, deadline_basis said peak_only for a source that was never declared.
TEST_F(DeadlineAppTest, ADeclarationRefusedAfterTMaxLeavesNoDeadlineBasis) {
  search_with_t_max_off_the_control_grid();
  if (HasFatalFailure()) return;
  run_until_mission_time(1.21, {30, 5});
  EXPECT_EQ(app->telemetry().deadline_basis, cpt::siz::DeadlineBasis::kNone);  // nothing at 1.2 s
  run(0.03, {30, 5}, kContact);
  run(0.5, {30, 5});
  const auto& t = app->telemetry();
  EXPECT_FALSE(t.source_declared);
  EXPECT_GE(t.declarations_after_t_max, 1u);  // the step at 1.3 s tried
  EXPECT_EQ(t.deadline_basis, cpt::siz::DeadlineBasis::kNone);
  EXPECT_FALSE(t.siz_anchored);
  EXPECT_TRUE(t.over_time);
  EXPECT_EQ(t.behaviour, Behaviour::kReturnHome);
  EXPECT_TRUE(source_reports().empty());
}

TEST_F(DeadlineAppTest, NothingIsDeclaredOnTheWayHomeAfterTMax) {
  params.deadline.min_concentration = 10.0 * kContact;
  configure();
  run(0.5, params.mission.home_m);
  one_lcdp_at({40, 3}, kContact);  // too faint for the rule
  run_until_mission_time(params.behaviour.t_max_s + 0.5, {45, 3});
  ASSERT_TRUE(app->telemetry().over_time);
  ASSERT_EQ(app->telemetry().behaviour, Behaviour::kReturnHome);
  // A strong contact on the way home: ReturnHome takes no declaration, so the rule is off.
  run(1.0, {60, 20}, 100.0 * kContact);
  EXPECT_FALSE(app->telemetry().source_declared);
  EXPECT_EQ(app->telemetry().behaviour, Behaviour::kReturnHome);
  EXPECT_TRUE(source_reports().empty());
}

TEST_F(DeadlineAppTest, FaintContactsAloneDeclareNothingAndTheRunEndsOverTime) {
  params.deadline.min_concentration = 10.0 * kContact;
  configure();
  run(0.5, params.mission.home_m);
  one_lcdp_at({40, 3}, kContact);
  run_until_mission_time(params.behaviour.t_max_s + 0.5, {45, 3});
  const auto& t = app->telemetry();
  EXPECT_FALSE(t.source_declared);
  EXPECT_EQ(t.deadline_basis, cpt::siz::DeadlineBasis::kNone);
  EXPECT_TRUE(t.over_time);
  EXPECT_EQ(t.behaviour, Behaviour::kReturnHome);
  EXPECT_TRUE(source_reports().empty());
}

TEST_F(DeadlineAppTest, IsOffWithALeadOfZero) {
  params.deadline.lead_s = 0.0;
  configure();
  run(0.5, params.mission.home_m);
  one_lcdp_at({40, 3}, kContact);
  run_until_mission_time(params.behaviour.t_max_s + 0.5, {45, 3});
  EXPECT_FALSE(app->telemetry().source_declared);
  EXPECT_TRUE(app->telemetry().over_time);
  EXPECT_TRUE(source_reports().empty());
}

TEST_F(DeadlineAppTest, NeverDeclaresBeforeTheStart) {
  params.mission.auto_start = false;
  configure();
  run(params.behaviour.t_max_s + 1.0, {40, 3}, 100.0 * kContact);
  EXPECT_EQ(app->telemetry().behaviour, Behaviour::kIdle);
  EXPECT_FALSE(app->telemetry().source_declared);
  EXPECT_TRUE(source_reports().empty());
}

TEST(DeadlineAppParams, ALeadOfTMaxOrMoreIsRejected) {
  cpt::test::FakeHal hal;
  PayloadApp app(hal.payload_hal());
  PayloadParams p;
  p.behaviour.t_max_s = 60.0;
  p.deadline.lead_s = 60.0;
  EXPECT_EQ(app.configure(p), cpt::hal::Status::kInvalidArgument);
  p.deadline.lead_s = 59.0;
  EXPECT_EQ(app.configure(p), cpt::hal::Status::kOk);
}

}  // namespace
