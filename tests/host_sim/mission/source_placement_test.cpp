// Where a run's source lies: the paper's fixed point, or drawn per run in a rectangle from the
// run seed's own stream, so that a campaign can average over where the source could be
// without changing anything else a seed determines.
#include "host_sim/mission/source_placement.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <set>
#include <stdexcept>
#include <utility>

#include "host_sim/mission/mission_runner.hpp"

namespace {

using cpt::hal::Vec2;
using cpt::sim::MissionResult;
using cpt::sim::Scenario;
using cpt::sim::SourcePlacement;
using Mode = cpt::sim::SourcePlacement::Mode;

SourcePlacement uniform(Vec2 lo, Vec2 hi) {
  SourcePlacement p;
  p.mode = Mode::kUniform;
  p.min_m = lo;
  p.max_m = hi;
  return p;
}

std::string error_of(const SourcePlacement& p, const cpt::sim::PlumeParams& plume) {
  try {
    p.validate(plume);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(SourcePlacement, FixedIsThePlumesSourceInEveryRun) {
  const Scenario s;
  EXPECT_EQ(s.source_placement.mode, Mode::kFixed);
  for (std::uint64_t seed : {0ull, 1ull, 12345ull}) {
    EXPECT_EQ(s.source_placement.source_for_run(s.plume, seed), s.plume.source_m);
    EXPECT_EQ(s.for_run(seed).plume.source_m, (Vec2{10, 0}));
  }
}

TEST(SourcePlacement, UniformDrawsEveryRunsSourceInsideTheRectangleAndFillsIt) {
  const Scenario s;
  const SourcePlacement p = uniform({5, -40}, {50, 40});
  Vec2 lo{1e9, 1e9}, hi{-1e9, -1e9};
  double sum_x = 0;
  constexpr int kRuns = 2000;
  for (int seed = 0; seed < kRuns; ++seed) {
    const Vec2 q = p.source_for_run(s.plume, static_cast<std::uint64_t>(seed));
    ASSERT_GE(q.x, 5.0);
    ASSERT_LE(q.x, 50.0);
    ASSERT_GE(q.y, -40.0);
    ASSERT_LE(q.y, 40.0);
    lo = {std::min(lo.x, q.x), std::min(lo.y, q.y)};
    hi = {std::max(hi.x, q.x), std::max(hi.y, q.y)};
    sum_x += q.x;
  }
  // Uniform: out to within 1 % of every edge, the mean in the middle (s.d. of the mean 0.3 m).
  EXPECT_LT(lo.x, 5.45);
  EXPECT_GT(hi.x, 49.55);
  EXPECT_LT(lo.y, -39.2);
  EXPECT_GT(hi.y, 39.2);
  EXPECT_NEAR(sum_x / kRuns, 27.5, 1.5);
}

TEST(SourcePlacement, TheDrawDependsOnTheRunSeedAlone) {
  const Scenario s;
  const SourcePlacement p = uniform({0, -50}, {100, 50});
  std::set<std::pair<double, double>> seen;
  for (std::uint64_t seed = 100; seed < 200; ++seed) {
    const Vec2 a = p.source_for_run(s.plume, seed);
    const Vec2 b = p.source_for_run(s.plume, seed);
    EXPECT_TRUE(same_bits(a.x, b.x) && same_bits(a.y, b.y));
    seen.insert({a.x, a.y});
  }
  EXPECT_EQ(seen.size(), 100u);
}

TEST(SourcePlacement, ARunsScenarioHasItsSourceAndDrawsNoMore) {
  Scenario s;
  s.source_placement = uniform({20, -10}, {30, 10});
  const Scenario run = s.for_run(77);
  EXPECT_EQ(run.source_placement.mode, Mode::kFixed);
  EXPECT_EQ(run.plume.source_m, s.source_placement.source_for_run(s.plume, 77));
  EXPECT_NE(run.plume.source_m, s.plume.source_m);
  // Asking again, with this seed or another, keeps it: a run's scenario is final.
  EXPECT_EQ(run.for_run(77).plume.source_m, run.plume.source_m);
  EXPECT_EQ(run.for_run(78).plume.source_m, run.plume.source_m);
  // Nothing else changes.
  EXPECT_EQ(run.firmware.mission.home_m, s.firmware.mission.home_m);
  EXPECT_EQ(run.plume.meander.gain, s.plume.meander.gain);
}

TEST(SourcePlacement, ARectangleMustBeOrderedFiniteAndInsideTheFilamentDomain) {
  const cpt::sim::PlumeParams plume = Scenario{}.plume;  // area [0,100] x [-50,50], margin 0
  EXPECT_EQ(error_of(uniform({5, -40}, {50, 40}), plume), "");
  EXPECT_EQ(error_of(uniform({0, -50}, {100, 50}), plume), "");  // the whole area
  EXPECT_EQ(error_of(uniform({30, 10}, {30, 10}), plume), "");    // one point
  EXPECT_EQ(error_of(uniform({50, -40}, {5, 40}), plume),
            "source_placement.max_m: must be >= min_m on both axes");
  EXPECT_EQ(error_of(uniform({5, 40}, {50, -40}), plume),
            "source_placement.max_m: must be >= min_m on both axes");
  EXPECT_EQ(error_of(uniform({std::nan(""), 0}, {50, 40}), plume),
            "source_placement.min_m: must be finite");
  EXPECT_EQ(error_of(uniform({5, -40}, {std::numeric_limits<double>::infinity(), 40}), plume),
            "source_placement.max_m: must be finite");
  EXPECT_EQ(error_of(uniform({-1, -40}, {50, 40}), plume),
            "source_placement.min_m: must lie inside the filament domain (area plus "
            "plume.filament_margin_m)");
  EXPECT_EQ(error_of(uniform({5, -40}, {50, 51}), plume),
            "source_placement.max_m: must lie inside the filament domain (area plus "
            "plume.filament_margin_m)");
  // A fixed placement has no rectangle to check.
  SourcePlacement fixed = uniform({50, 40}, {5, -40});
  fixed.mode = Mode::kFixed;
  EXPECT_EQ(error_of(fixed, plume), "");
  // The scenario checks it with the rest.
  Scenario s;
  s.source_placement = uniform({5, -40}, {50, 60});
  EXPECT_THROW(s.validate(), std::invalid_argument);
  EXPECT_THROW((void)cpt::sim::run_mission(s, 1), std::invalid_argument);
}

// The draw has a stream of its own: a rectangle shrunk to the paper's source flies exactly the
// paper's mission, so placing the source never perturbs the plume, the noise or the firmware.
TEST(SourcePlacement, ARectangleShrunkToThePaperSourceFliesThePaperMission) {
  const Scenario fixed;
  Scenario point = fixed;
  point.source_placement = uniform({10, 0}, {10, 0});
  const MissionResult a = cpt::sim::run_mission(fixed, 5);
  const MissionResult b = cpt::sim::run_mission(point, 5);
  EXPECT_EQ(a.outcome, b.outcome);
  EXPECT_EQ(a.lcdps, b.lcdps);
  EXPECT_TRUE(same_bits(a.distance_m, b.distance_m));
  EXPECT_TRUE(same_bits(a.mission_time_s, b.mission_time_s));
  EXPECT_TRUE(same_bits(a.source_m.x, b.source_m.x) && same_bits(a.source_m.y, b.source_m.y));
  EXPECT_EQ(b.true_source_m, (Vec2{10, 0}));
}

// A drawn source is the one the mission is flown against and judged by.
TEST(SourcePlacement, AMissionIsJudgedAgainstItsOwnDrawnSource) {
  Scenario s;
  s.source_placement = uniform({20, -30}, {45, 30});
  const MissionResult r = cpt::sim::run_mission(s, 3);
  EXPECT_EQ(r.true_source_m, s.source_placement.source_for_run(s.plume, 3));
  EXPECT_NE(r.true_source_m, s.plume.source_m);
  ASSERT_TRUE(r.declared);
  EXPECT_DOUBLE_EQ(r.error_m, cpt::hal::norm(r.source_m - r.true_source_m));
  EXPECT_EQ(r.outcome == cpt::sim::Outcome::kSuccess, r.error_m <= s.success_radius_m);
}

// The "source known" oracle follows the run's source when the placement tells the firmware.
TEST(SourcePlacement, ToldTheFirmwareSetsItsSuspectedSourceToTheRunsSource) {
  Scenario s;
  s.source_placement = uniform({20, -30}, {45, 30});
  EXPECT_EQ(s.for_run(3).firmware.find_plume.suspected_source_m,
            s.firmware.find_plume.suspected_source_m);  // untold: as the file put it
  s.source_placement.tell_firmware = true;
  for (std::uint64_t seed : {3ull, 4ull}) {
    const Scenario run = s.for_run(seed);
    EXPECT_EQ(run.firmware.find_plume.suspected_source_m, run.plume.source_m);
    EXPECT_EQ(run.for_run(seed + 1).firmware.find_plume.suspected_source_m, run.plume.source_m);
  }
  // A fixed placement tells the plume's own source.
  Scenario fixed;
  fixed.source_placement.tell_firmware = true;
  EXPECT_EQ(fixed.for_run(9).firmware.find_plume.suspected_source_m, (Vec2{10, 0}));
}

TEST(SourcePlacement, ASourceToldTheFirmwareMustLieInItsOperationArea) {
  Scenario s;
  s.source_placement = uniform({5, -40}, {50, 40});
  s.source_placement.tell_firmware = true;
  EXPECT_NO_THROW(s.validate());
  s.firmware.mission.operation_area.min_m = {20, -50};  // the rectangle reaches x = 5
  try {
    s.validate();
    ADD_FAILURE() << "a told source outside the operation area was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "source_placement.tell_firmware: min_m and max_m must lie in "
                           "firmware.mission's operation area");
  }
  s.source_placement.tell_firmware = false;  // untold, the firmware never sees it
  EXPECT_NO_THROW(s.validate());
  Scenario fixed;
  fixed.source_placement.tell_firmware = true;
  fixed.firmware.mission.operation_area.min_m = {20, -50};  // the paper's source at x = 10
  EXPECT_THROW(fixed.validate(), std::invalid_argument);
}

// Flown with the oracle on, the told firmware flies to each run's drawn source instead of
// laying lanes, and so declares sooner (an undeclared run counts as T_max) and no less often.
TEST(SourcePlacement, TheOracleToldADrawnSourceFindsItSoonerThanTheLanes) {
  Scenario lanes;
  lanes.source_placement = uniform({20, -30}, {45, 30});
  Scenario told = lanes;
  told.source_placement.tell_firmware = true;
  told.firmware.find_plume.go_to_suspected_source = true;
  told.firmware.find_plume.suspected_source_every_search = true;
  told.firmware.find_plume.suspected_source_passes = 100;
  told.firmware.find_plume.suspected_source_downflow_m = 2.5;  // across the young plume
  double lanes_s = 0, told_s = 0;
  int lanes_ok = 0, told_ok = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const MissionResult a = cpt::sim::run_mission(lanes, seed);
    const MissionResult b = cpt::sim::run_mission(told, seed);
    EXPECT_EQ(a.true_source_m, b.true_source_m);  // the same drawn source
    lanes_ok += a.outcome == cpt::sim::Outcome::kSuccess;
    told_ok += b.outcome == cpt::sim::Outcome::kSuccess;
    const double t_max_s = lanes.firmware.behaviour.t_max_s;
    lanes_s += a.declared ? a.identification_time_s : t_max_s;
    told_s += b.declared ? b.identification_time_s : t_max_s;
  }
  EXPECT_GE(told_ok, lanes_ok);
  EXPECT_LT(told_s, lanes_s);
}

}  // namespace
