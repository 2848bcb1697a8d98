// Closed-loop missions of the firmware on the paper scenario: reproducible bit for bit, back
// home, never a set-point outside the geofence, and no heap allocation inside the firmware.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "counting_allocator.hpp"
#include "host_sim/mission/mission_runner.hpp"

namespace {

using cpt::sim::MissionOptions;
using cpt::sim::MissionResult;
using cpt::sim::MissionTrace;
using cpt::sim::Scenario;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(ClosedLoop, TheSameSeedGivesTheSameTraceBitForBit) {
  const Scenario scenario;
  MissionTrace a, b;
  MissionOptions oa, ob;
  oa.trace = &a;
  ob.trace = &b;
  const MissionResult ra = cpt::sim::run_mission(scenario, 7, oa);
  const MissionResult rb = cpt::sim::run_mission(scenario, 7, ob);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  ASSERT_GT(a.rows.size(), 1000u);
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    ASSERT_TRUE(same_bits(a.rows[i].position_m.x, b.rows[i].position_m.x)) << i;
    ASSERT_TRUE(same_bits(a.rows[i].position_m.y, b.rows[i].position_m.y)) << i;
    ASSERT_TRUE(same_bits(a.rows[i].command_heading_rad, b.rows[i].command_heading_rad)) << i;
    ASSERT_EQ(a.rows[i].behaviour, b.rows[i].behaviour) << i;
    ASSERT_EQ(a.rows[i].detecting, b.rows[i].detecting) << i;
  }
  EXPECT_EQ(a.lcdps.size(), b.lcdps.size());
  EXPECT_EQ(ra.outcome, rb.outcome);
  EXPECT_TRUE(same_bits(ra.distance_m, rb.distance_m));
  // A different seed is a different mission.
  MissionTrace c;
  MissionOptions oc;
  oc.trace = &c;
  (void)cpt::sim::run_mission(scenario, 8, oc);
  EXPECT_FALSE(c.rows.size() == a.rows.size() &&
               same_bits(c.rows.back().position_m.x, a.rows.back().position_m.x));
}

TEST(ClosedLoop, EveryRunEndsHomeAndNoSetPointLeavesTheGeofence) {
  const Scenario scenario;
  const auto& m = scenario.firmware.mission;
  const double x0 = std::min(m.operation_area.min_m.x, m.home_m.x) - m.geofence_margin_m;
  const double x1 = std::max(m.operation_area.max_m.x, m.home_m.x) + m.geofence_margin_m;
  const double y0 = std::min(m.operation_area.min_m.y, m.home_m.y) - m.geofence_margin_m;
  const double y1 = std::max(m.operation_area.max_m.y, m.home_m.y) + m.geofence_margin_m;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    MissionTrace trace;
    MissionOptions options;
    options.trace = &trace;
    const MissionResult r = cpt::sim::run_mission(scenario, seed, options);
    EXPECT_TRUE(r.home_reached) << "seed " << seed;
    EXPECT_NE(r.outcome, cpt::sim::Outcome::kAborted) << "seed " << seed;
    EXPECT_LE(r.mission_time_s, scenario.firmware.behaviour.t_max_s + scenario.return_limit_s);
    for (const auto& row : trace.rows) {
      if (row.behaviour == cpt::behaviour::Behaviour::kIdle) continue;
      ASSERT_GE(row.goal_m.x, x0) << "seed " << seed << " t " << row.t_s;
      ASSERT_LE(row.goal_m.x, x1) << "seed " << seed << " t " << row.t_s;
      ASSERT_GE(row.goal_m.y, y0) << "seed " << seed << " t " << row.t_s;
      ASSERT_LE(row.goal_m.y, y1) << "seed " << seed << " t " << row.t_s;
    }
  }
}

TEST(ClosedLoop, TheFirmwareAllocatesNothingDuringAWholeMission) {
  const Scenario scenario;
  std::size_t inside_firmware = 0;
  std::size_t calls = 0;
  MissionOptions options;
  options.run_firmware = [&](cpt::app::PayloadApp& app, std::uint64_t now_us) {
    const std::size_t before = cpt::test::allocation_count();
    app.run_once(now_us);
    inside_firmware += cpt::test::allocation_count() - before;
    ++calls;
  };
  const MissionResult r = cpt::sim::run_mission(scenario, 3, options);
  EXPECT_EQ(inside_firmware, 0u);
  // The whole mission, home to home, went through the firmware: ~100 steps per second.
  EXPECT_TRUE(r.home_reached);
  EXPECT_GT(r.mission_time_s, 200.0);
  EXPECT_GT(static_cast<double>(calls), 99.0 * r.mission_time_s);
}

}  // namespace

namespace {

// A run whose plume dropped a release (its filament arrays full) flew a plume with gaps, not
// the scenario's: it is an error naming the key to raise, not a result.
TEST(ClosedLoop, ARunWhosePlumeDroppedReleasesIsAnErrorNotAResult) {
  Scenario scenario;
  scenario.plume.max_filaments = 50;  // the paper scenario keeps a few hundred alive
  try {
    (void)cpt::sim::run_mission(scenario, 1);
    FAIL() << "a run with dropped releases gave a result";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("raise plume.max_filaments"), std::string::npos)
        << e.what();
  }
}

// The trace holds every LCDP the firmware recorded, in order, also past the 128 its queue
// holds: once the ring is full its size stays put while new LCDPs overwrite the oldest, and
// the trace used to stop at the first 128 (the ones near the source came later).
TEST(ClosedLoop, TheTraceHoldsEveryLcdpAlsoPastTheQueuesCapacity) {
  Scenario scenario;
  auto& fw = scenario.firmware;
  fw.siz.n_ini = 128;  // SIZ_F never declares, nor the other rules: LCDPs pile up
  fw.siz.n_min = 128;
  fw.near_source.concentration = 0.0;
  fw.deadline.lead_s = 0.0;
  fw.behaviour.track_in_s = 1.0;
  fw.behaviour.lambda_s = 1.5;
  fw.behaviour.t_max_s = 12000.0;
  std::vector<cpt::hal::Vec2> recorded;  // each LCDP as the firmware records it
  std::uint32_t seen = 0;
  MissionTrace trace;
  MissionOptions options;
  options.trace = &trace;
  options.run_firmware = [&](cpt::app::PayloadApp& app, std::uint64_t now_us) {
    app.run_once(now_us);
    const auto& queue = app.lcdps();
    if (queue.recorded() == seen) return;
    ASSERT_EQ(queue.recorded(), seen + 1);  // at most one a step
    recorded.push_back(queue.at(queue.size() - 1).position_m);
    seen = queue.recorded();
  };
  const MissionResult r = cpt::sim::run_mission(scenario, 1, options);
  ASSERT_GT(r.lcdps, 128u);
  ASSERT_EQ(recorded.size(), r.lcdps);
  ASSERT_EQ(trace.lcdps.size(), recorded.size());
  for (std::size_t k = 0; k < recorded.size(); ++k) {
    EXPECT_TRUE(same_bits(trace.lcdps[k].x, recorded[k].x) &&
                same_bits(trace.lcdps[k].y, recorded[k].y))
        << k;
  }
}

// Before the mission starts (the firmware waits for valid navigation) there is no mission
// time: the trace begins at the start, its time never runs backwards, and a mission that
// never started never left home (its time used to be the whole run, T_max + the return limit).
TEST(ClosedLoop, MissionTimeBeginsAtTheStart) {
  Scenario waits;
  waits.world.navigation.dropout_probability = 0.9;
  MissionTrace trace;
  MissionOptions options;
  options.trace = &trace;
  (void)cpt::sim::run_mission(waits, 1, options);
  ASSERT_FALSE(trace.rows.empty());
  EXPECT_EQ(trace.rows.front().t_s, 0.0);
  for (std::size_t i = 1; i < trace.rows.size(); ++i) {
    ASSERT_GT(trace.rows[i].t_s, trace.rows[i - 1].t_s) << i;
  }

  Scenario never;
  never.world.navigation.dropout_probability = 1.0;
  MissionTrace none;
  options.trace = &none;
  const MissionResult r = cpt::sim::run_mission(never, 1, options);
  EXPECT_EQ(r.outcome, cpt::sim::Outcome::kAborted);
  EXPECT_EQ(r.mission_time_s, 0.0);
  EXPECT_TRUE(none.rows.empty());
}

}  // namespace
