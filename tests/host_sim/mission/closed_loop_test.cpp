// Closed-loop missions of the firmware on the paper scenario: reproducible bit for bit, back
// home, never a set-point outside the geofence, and no heap allocation inside the firmware.
#include <gtest/gtest.h>

#include <cstring>
#include <stdexcept>
#include <string>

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

}  // namespace
