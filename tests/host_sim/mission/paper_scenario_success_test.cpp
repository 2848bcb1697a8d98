// The closed-loop mission on the paper scenario over 50 fixed seeds (the seeds of
// `cpt-sim run --seed 1 .. 50`): the acceptance figures of the mission issue. Every run must
// come back home and never command a set-point outside the geofence; at least 40 of the 50
// must declare the source within 5 m, and the declared sources must be within 3 m of the
// true one on average. Both declaration rules take part: the near-source rule, where the
// vehicle crosses the source's first metres, and SIZ_F, where it does not. SIZ_F's peak
// anchor moves where it declares, never when, and brings its points closer on average.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <optional>
#include <vector>

#include "firmware/guidance/geofence.hpp"
#include "host_sim/campaign/campaign_runner.hpp"
#include "host_sim/mission/mission_runner.hpp"

namespace {

using cpt::sim::MissionOptions;
using cpt::sim::MissionResult;
using cpt::sim::MissionTrace;
using cpt::sim::Outcome;
using cpt::sim::Scenario;

constexpr std::uint64_t kSeeds = 50;

// The fence the firmware is configured with (its construction has its own tests).
cpt::guidance::Geofence geofence_of(const Scenario& s) {
  const auto& m = s.firmware.mission;
  cpt::guidance::Geofence fence;
  EXPECT_EQ(fence.configure(m.operation_area, m.home_m, m.geofence_margin_m),
            cpt::hal::Status::kOk);
  return fence;
}

// One run, with the number of its control steps whose set-point left the geofence.
struct SeedRun {
  MissionResult result;
  std::size_t outside_fence = 0;
};

std::vector<SeedRun> fly_the_fifty_seeds(const Scenario& scenario) {
  const cpt::guidance::Geofence fence = geofence_of(scenario);
  std::vector<SeedRun> runs(kSeeds);
  // The campaign engine runs them on every core; each result lands at its seed's position.
  std::vector<std::size_t> outside(kSeeds, 0);
  cpt::sim::campaign::CampaignRunner runner(
      [&](std::uint64_t seed, std::size_t index) {
        MissionTrace trace;
        MissionOptions options;
        options.trace = &trace;
        const MissionResult r = cpt::sim::run_mission(scenario, seed, options);
        outside[index] = static_cast<std::size_t>(
            std::count_if(trace.rows.begin(), trace.rows.end(), [&](const auto& row) {
              return row.behaviour != cpt::behaviour::Behaviour::kIdle && !fence.contains(row.goal_m);
            }));
        return r;
      });
  std::vector<cpt::sim::campaign::Job> jobs;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) jobs.push_back({seed, seed - 1});
  const std::vector<std::optional<MissionResult>> done = runner.run(jobs);
  for (std::size_t k = 0; k < kSeeds; ++k) {
    EXPECT_TRUE(done[k].has_value()) << "seed " << jobs[k].seed;
    if (done[k]) runs[k] = {*done[k], outside[k]};
  }
  return runs;
}

TEST(PaperScenario, FiftyFixedSeedsFindTheSourceAndComeHome) {
  const Scenario scenario;
  const std::vector<SeedRun> runs = fly_the_fifty_seeds(scenario);
  std::size_t successes = 0;
  std::vector<double> errors;
  for (const SeedRun& run : runs) {
    const MissionResult& r = run.result;
    EXPECT_TRUE(r.home_reached) << "seed " << r.seed;
    EXPECT_NE(r.outcome, Outcome::kAborted) << "seed " << r.seed;
    EXPECT_EQ(run.outside_fence, 0u) << "seed " << r.seed;
    if (r.outcome == Outcome::kSuccess) ++successes;
    if (r.declared) errors.push_back(r.error_m);
  }
  EXPECT_GE(successes, 40u);
  ASSERT_FALSE(errors.empty());
  const double mean_error = std::accumulate(errors.begin(), errors.end(), 0.0) / errors.size();
  EXPECT_LE(mean_error, 3.0);
  RecordProperty("successes", static_cast<int>(successes));
  RecordProperty("mean_error_mm", static_cast<int>(mean_error * 1000.0));
}

TEST(PaperScenario, BothRulesDeclareAndTheNearSourceRuleLandsNearTheSource) {
  const Scenario scenario;
  ASSERT_TRUE(scenario.firmware.near_source.enabled());
  std::size_t by_siz = 0;
  std::vector<double> near_source_errors;
  for (const SeedRun& run : fly_the_fifty_seeds(scenario)) {
    const MissionResult& r = run.result;
    EXPECT_EQ(r.declared, r.declared_by != cpt::app::DeclaredBy::kNone) << "seed " << r.seed;
    if (r.declared_by == cpt::app::DeclaredBy::kSizF) ++by_siz;
    if (r.declared_by == cpt::app::DeclaredBy::kNearSource) near_source_errors.push_back(r.error_m);
  }
  EXPECT_GE(by_siz, 10u);
  ASSERT_GE(near_source_errors.size(), 20u);
  // Samples from filaments a second or two old: within a few metres on average, and at most
  // one in ten more than 5 m off (overlapping filaments in a fold of the plume can add up).
  const double mean = std::accumulate(near_source_errors.begin(), near_source_errors.end(), 0.0) /
                      static_cast<double>(near_source_errors.size());
  EXPECT_LE(mean, 2.5);
  const auto off = std::count_if(near_source_errors.begin(), near_source_errors.end(),
                                 [](double e) { return e > 5.0; });
  EXPECT_LE(static_cast<std::size_t>(off) * 10, near_source_errors.size());
}

TEST(PaperScenario, ThePeakAnchorMovesSizFsPointsNeverTheirTimeAndBringsThemCloser) {
  const Scenario anchored;
  ASSERT_GT(anchored.firmware.siz.anchor_radius_m, 0.0);
  Scenario unanchored;
  unanchored.firmware.siz.anchor_radius_m = 0.0;
  const std::vector<SeedRun> with = fly_the_fifty_seeds(anchored);
  const std::vector<SeedRun> without = fly_the_fifty_seeds(unanchored);
  double error_with = 0.0;
  double error_without = 0.0;
  std::size_t by_siz = 0;
  for (std::size_t k = 0; k < kSeeds; ++k) {
    const MissionResult& a = with[k].result;
    const MissionResult& b = without[k].result;
    // Until a declaration the two missions are the same mission.
    ASSERT_EQ(a.declared_by, b.declared_by) << "seed " << a.seed;
    ASSERT_EQ(a.identification_time_s, b.identification_time_s) << "seed " << a.seed;
    if (a.declared_by == cpt::app::DeclaredBy::kNearSource) {
      EXPECT_EQ(a.error_m, b.error_m) << "seed " << a.seed;  // the near-source rule's own
      continue;
    }
    if (a.declared_by != cpt::app::DeclaredBy::kSizF) continue;  // the deadline's is anchored too
    ++by_siz;
    error_with += a.error_m;
    error_without += b.error_m;
  }
  ASSERT_GE(by_siz, 10u);
  // Measured: 2.78 m against 3.72 m over the 17 SIZ_F declarations of these seeds.
  EXPECT_LT(error_with, 0.9 * error_without);
}

}  // namespace
