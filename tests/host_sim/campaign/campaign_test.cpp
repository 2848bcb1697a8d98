// The campaign engine over a synthetic mission: determinism across thread counts, the
// statistics against hand-worked values, cancellation, the CSV, progress display and the
// distribution across (in-process, simulated) ranks.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <barrier>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <limits>
#include <set>
#include <sstream>
#include <thread>

#include "host_sim/campaign/campaign_runner.hpp"
#include "host_sim/campaign/cluster.hpp"
#include "host_sim/campaign/distributed.hpp"
#include "host_sim/campaign/progress_reporter.hpp"
#include "host_sim/campaign/run_csv.hpp"
#include "host_sim/campaign/interrupt.hpp"
#include "host_sim/campaign/summary.hpp"
#include "synthetic_mission.hpp"

namespace {

using namespace cpt::sim::campaign;
using cpt::sim::MissionResult;
using cpt::sim::Outcome;
using cpt::test::synthetic_fn;

CampaignRuns run_with_jobs(std::size_t jobs, std::size_t runs, std::uint64_t seed,
                           std::uint32_t max_sleep_us = 0) {
  RunnerOptions o;
  o.jobs = jobs;
  return CampaignRunner(synthetic_fn(cpt::test::sleeping(max_sleep_us)), o).run_campaign(seed, runs);
}

std::string csv_of(const CampaignRuns& runs) {
  std::ostringstream out;
  write_runs_csv(out, runs);
  return out.str();
}

// ---- seeds --------------------------------------------------------------------------------

TEST(CampaignSeed, IsTheDocumentedDerivation) {
  for (std::uint64_t s : {0ull, 1ull, 42ull, 0xFFFF'FFFF'FFFF'FFFFull}) {
    for (std::size_t i : {0u, 1u, 999u}) {
      EXPECT_EQ(campaign_run_seed(s, i), cpt::sim::stream_seed(s, cpt::sim::StreamPurpose::kScenario, i));
    }
  }
  static_assert(campaign_run_seed(1, 0) != campaign_run_seed(1, 1));
}

TEST(CampaignSeed, RunSeedsAreDistinctAndDependOnTheCampaignSeed) {
  std::set<std::uint64_t> seen;
  for (std::size_t i = 0; i < 10000; ++i) seen.insert(campaign_run_seed(7, i));
  for (std::size_t i = 0; i < 10000; ++i) seen.insert(campaign_run_seed(8, i));
  EXPECT_EQ(seen.size(), 20000u);
}

TEST(CampaignSeed, RunSeedsDoNotDependOnTheThreadCount) {
  for (std::size_t jobs : {1u, 2u, 4u, 8u}) {
    const auto runs = run_with_jobs(jobs, 64, 99, 100);
    ASSERT_EQ(runs.results.size(), 64u);
    for (std::size_t k = 0; k < 64; ++k) {
      EXPECT_EQ(runs.indices[k], k);
      EXPECT_EQ(runs.results[k].seed, campaign_run_seed(99, k)) << "jobs " << jobs;
    }
  }
}

// ---- determinism --------------------------------------------------------------------------

TEST(CampaignRunner, SummaryAndCsvAreIdenticalForOneTwoFourAndEightThreads) {
  const auto reference = run_with_jobs(1, 300, 2024, 200);
  const auto ref_summary = summarize(reference.results, reference.requested);
  const std::string ref_json = to_json(ref_summary).dump();
  const std::string ref_csv = csv_of(reference);
  EXPECT_FALSE(reference.interrupted);
  EXPECT_GT(ref_summary.successes, 0u);
  EXPECT_GT(ref_summary.declared_wrong + ref_summary.over_time + ref_summary.aborted, 0u);
  for (std::size_t jobs : {2u, 4u, 8u}) {
    const auto runs = run_with_jobs(jobs, 300, 2024, 200);
    const auto s = summarize(runs.results, runs.requested);
    EXPECT_EQ(s, ref_summary) << "jobs " << jobs;
    EXPECT_EQ(to_json(s).dump(), ref_json) << "jobs " << jobs;
    EXPECT_EQ(to_text(s), to_text(ref_summary));
    EXPECT_EQ(csv_of(runs), ref_csv) << "jobs " << jobs;
  }
}

TEST(CampaignRunner, ADifferentSeedGivesADifferentCampaign) {
  EXPECT_NE(csv_of(run_with_jobs(2, 50, 1)), csv_of(run_with_jobs(2, 50, 2)));
}

TEST(CampaignRunner, ZeroJobsMeansEveryCoreAndThreadsNeverExceedTheRuns) {
  CampaignRunner all(synthetic_fn());
  EXPECT_EQ(all.threads_for(1'000'000), default_jobs());
  EXPECT_GE(default_jobs(), 1u);
  RunnerOptions eight;
  eight.jobs = 8;
  EXPECT_EQ(CampaignRunner(synthetic_fn(), eight).threads_for(3), 3u);
  EXPECT_EQ(CampaignRunner(synthetic_fn(), eight).threads_for(0), 1u);
}

TEST(CampaignRunner, NoRunsIsAnEmptyCampaign) {
  const auto runs = run_with_jobs(4, 0, 1);
  EXPECT_TRUE(runs.results.empty());
  EXPECT_FALSE(runs.interrupted);
  const auto s = summarize(runs.results, runs.requested);
  EXPECT_EQ(s.runs, 0u);
  EXPECT_FALSE(s.success_rate.has_value());
}

TEST(CampaignRunner, AnEmptyMissionFunctionIsRejected) {
  EXPECT_THROW(CampaignRunner(MissionFn{}), std::invalid_argument);
}

TEST(CampaignRunner, TheRunnerRecordsTheSeedItPassed) {
  const MissionFn forgetful = [](std::uint64_t, std::size_t) { return MissionResult{}; };
  const auto runs = CampaignRunner(forgetful).run_campaign(5, 3);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(runs.results[k].seed, campaign_run_seed(5, k));
}

TEST(CampaignRunner, AThrowingMissionNamesTheRunAndItsSeed) {
  for (std::size_t jobs : {1u, 4u}) {
    RunnerOptions o;
    o.jobs = jobs;
    CampaignRunner runner(synthetic_fn(cpt::test::throwing_at(7)), o);
    try {
      (void)runner.run_campaign(3, 40);
      FAIL() << "no exception";
    } catch (const MissionError& e) {
      EXPECT_EQ(e.index(), 7u);
      EXPECT_EQ(e.seed(), campaign_run_seed(3, 7));
      EXPECT_NE(std::string(e.what()).find("run 7 (seed "), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("synthetic failure"), std::string::npos);
    }
  }
}

TEST(CampaignRunner, ProgressCountsEveryRunOnceInOrder) {
  for (std::size_t jobs : {1u, 3u}) {
    std::vector<Progress> seen;  // the runner serialises the calls
    RunnerOptions o;
    o.jobs = jobs;
    o.on_progress = [&](const Progress& p) { seen.push_back(p); };
    const auto runs = CampaignRunner(synthetic_fn(cpt::test::sleeping(100)), o).run_campaign(11, 40);
    ASSERT_EQ(seen.size(), 40u);
    for (std::size_t k = 0; k < seen.size(); ++k) {
      EXPECT_EQ(seen[k].done, k + 1);
      EXPECT_EQ(seen[k].total, 40u);
      EXPECT_LE(seen[k].successes, seen[k].done);
      ASSERT_TRUE(seen[k].eta_s.has_value());
      EXPECT_GE(*seen[k].eta_s, 0.0);
    }
    EXPECT_EQ(seen.back().successes, summarize(runs.results).successes);
    EXPECT_EQ(*seen.back().eta_s, 0.0);
  }
}

// ---- cancellation -------------------------------------------------------------------------

TEST(CampaignRunner, CancellationKeepsOnlyTheCompletedRunsAndSaysSo) {
  for (std::size_t jobs : {1u, 4u}) {
    std::atomic<bool> cancel{false};
    RunnerOptions o;
    o.jobs = jobs;
    o.cancel = &cancel;
    o.on_progress = [&](const Progress& p) {
      if (p.done == 5) cancel.store(true);
    };
    const auto runs = CampaignRunner(synthetic_fn(cpt::test::sleeping(200)), o).run_campaign(21, 50);
    EXPECT_TRUE(runs.interrupted);
    EXPECT_EQ(runs.requested, 50u);
    // Runs in flight when the flag was set finish: at most jobs - 1 of them.
    EXPECT_GE(runs.results.size(), 5u);
    EXPECT_LE(runs.results.size(), 5u + jobs - 1);
    if (jobs == 1) {
      EXPECT_EQ(runs.results.size(), 5u);
      EXPECT_EQ(runs.indices, (std::vector<std::size_t>{0, 1, 2, 3, 4}));
    }
    EXPECT_TRUE(std::is_sorted(runs.indices.begin(), runs.indices.end()));
    for (std::size_t k = 0; k < runs.results.size(); ++k) {
      EXPECT_EQ(runs.results[k].seed, campaign_run_seed(21, runs.indices[k]));
    }
    const auto s = summarize(runs.results, runs.requested);
    EXPECT_TRUE(s.interrupted);
    EXPECT_EQ(s.runs, runs.results.size());
    EXPECT_EQ(s.requested, 50u);
    const auto j = to_json(s);
    EXPECT_EQ(j["interrupted"], true);
    EXPECT_EQ(j["runs"], runs.results.size());
    EXPECT_EQ(j["requested"], 50);
    EXPECT_NE(to_text(s).find("INTERRUPTED: " + std::to_string(s.runs) + " of 50 runs completed"),
              std::string::npos)
        << to_text(s);
    const std::string csv = csv_of(runs);
    EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), runs.results.size() + 1);
  }
}

TEST(CampaignRunner, ACancelFlagSetBeforehandRunsNothing) {
  std::atomic<bool> cancel{true};
  RunnerOptions o;
  o.cancel = &cancel;
  const auto runs = CampaignRunner(synthetic_fn(), o).run_campaign(1, 10);
  EXPECT_TRUE(runs.results.empty());
  EXPECT_TRUE(runs.interrupted);
  EXPECT_NE(to_text(summarize(runs.results, runs.requested)).find("0 of 10"), std::string::npos);
}

// Ctrl-C and SIGUSR1 (what mpirun forwards to every rank) both stop a campaign after the runs
// in flight; the previous handlers come back when the cancellation ends.
class CampaignInterruptCancellation : public ::testing::TestWithParam<int> {};

TEST_P(CampaignInterruptCancellation, TheSignalSetsTheFlagAndTheCampaignStops) {
  const int signal = GetParam();
  // Both signals ignored beforehand: what the destructor must bring back.
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  struct sigaction before_int {}, before_usr1 {};
  ASSERT_EQ(::sigaction(SIGINT, &ignore, &before_int), 0);
  ASSERT_EQ(::sigaction(SIGUSR1, &ignore, &before_usr1), 0);
  {
    InterruptCancellation interrupt;
    EXPECT_FALSE(interrupt.requested());
    RunnerOptions o;
    o.jobs = 1;
    o.cancel = &interrupt.flag();
    cpt::test::SyntheticOptions raising;
    (signal == SIGINT ? raising.sigint_at : raising.usr1_at) = 3;
    const auto runs = CampaignRunner(synthetic_fn(raising), o).run_campaign(4, 30);
    EXPECT_TRUE(interrupt.requested());
    EXPECT_EQ(runs.results.size(), 4u);  // runs 0..3: run 3 raised it, then finished
    EXPECT_TRUE(runs.interrupted);
    EXPECT_THROW(InterruptCancellation second, std::logic_error);
    // The first signal made both signals end the process from now on.
    struct sigaction now {};
    ASSERT_EQ(::sigaction(SIGINT, nullptr, &now), 0);
    EXPECT_EQ(now.sa_handler, SIG_DFL);
    ASSERT_EQ(::sigaction(SIGUSR1, nullptr, &now), 0);
    EXPECT_EQ(now.sa_handler, SIG_DFL);
  }
  struct sigaction after {};
  ASSERT_EQ(::sigaction(SIGINT, &before_int, &after), 0);
  EXPECT_EQ(after.sa_handler, SIG_IGN);  // restored
  ASSERT_EQ(::sigaction(SIGUSR1, &before_usr1, &after), 0);
  EXPECT_EQ(after.sa_handler, SIG_IGN);
}

INSTANTIATE_TEST_SUITE_P(SigintAndSigusr1, CampaignInterruptCancellation,
                         ::testing::Values(SIGINT, SIGUSR1),
                         [](const ::testing::TestParamInfo<int>& p) { return p.param == SIGINT ? "Sigint" : "Sigusr1"; });

// ---- Wilson interval ----------------------------------------------------------------------

// The textbook closed form, written differently from the implementation:
// (2 n p + z^2 -+ z sqrt(z^2 + 4 n p (1 - p))) / (2 (n + z^2)).
Interval wilson_reference(double s, double n) {
  const double z = 1.959963984540054, p = s / n;
  const double root = z * std::sqrt(z * z + 4.0 * n * p * (1.0 - p));
  return {(2.0 * n * p + z * z - root) / (2.0 * (n + z * z)),
          (2.0 * n * p + z * z + root) / (2.0 * (n + z * z))};
}

TEST(CampaignWilson, MatchesHandComputedValues) {
  // 0/10: [0, z^2 / (n + z^2)] = [0, 3.841459 / 13.841459]
  auto ci = wilson_interval(0, 10);
  ASSERT_TRUE(ci);
  EXPECT_EQ(ci->lo, 0.0);
  EXPECT_NEAR(ci->hi, 0.277533, 1e-6);
  ci = wilson_interval(10, 10);
  EXPECT_NEAR(ci->lo, 0.722467, 1e-6);
  EXPECT_EQ(ci->hi, 1.0);
  ci = wilson_interval(9, 10);
  EXPECT_NEAR(ci->lo, 0.595850, 1e-6);
  EXPECT_NEAR(ci->hi, 0.982124, 1e-6);
  ci = wilson_interval(900, 1000);
  EXPECT_NEAR(ci->lo, 0.879848, 1e-6);
  EXPECT_NEAR(ci->hi, 0.917091, 1e-6);
  ci = wilson_interval(5, 10);
  EXPECT_NEAR(ci->lo, 0.236593, 1e-6);
  EXPECT_NEAR(ci->hi, 0.763407, 1e-6);
  for (auto [s, n] : {std::pair{0, 10}, {9, 10}, {900, 1000}, {1, 3}, {17, 40}}) {
    const auto mine = *wilson_interval(static_cast<std::size_t>(s), static_cast<std::size_t>(n));
    const auto ref = wilson_reference(s, n);
    EXPECT_NEAR(mine.lo, ref.lo, 1e-12);
    EXPECT_NEAR(mine.hi, ref.hi, 1e-12);
  }
}

TEST(CampaignWilson, Properties) {
  EXPECT_FALSE(wilson_interval(0, 0).has_value());
  EXPECT_THROW((void)wilson_interval(3, 2), std::invalid_argument);
  EXPECT_THROW((void)wilson_interval(1, 2, 0.0), std::invalid_argument);
  for (std::size_t n : {1u, 2u, 7u, 10u, 100u, 1000u}) {
    for (std::size_t s = 0; s <= n; s += std::max<std::size_t>(1, n / 13)) {
      const auto ci = *wilson_interval(s, n);
      const double p = static_cast<double>(s) / static_cast<double>(n);
      EXPECT_LE(0.0, ci.lo);
      EXPECT_LE(ci.lo, p);
      EXPECT_LE(p, ci.hi);
      EXPECT_LE(ci.hi, 1.0);
      EXPECT_LT(ci.lo, ci.hi);
      const auto mirror = *wilson_interval(n - s, n);  // symmetric under s -> n - s
      EXPECT_NEAR(ci.lo, 1.0 - mirror.hi, 1e-12);
    }
  }
  // More trials at the same rate: narrower.
  double width = 1.0;
  for (std::size_t n : {10u, 100u, 1000u, 10000u}) {
    const auto ci = *wilson_interval(n * 9 / 10, n);
    EXPECT_LT(ci.hi - ci.lo, width);
    width = ci.hi - ci.lo;
  }
  // A wider quantile: a wider interval.
  const auto narrow = *wilson_interval(9, 10, 1.0), wide = *wilson_interval(9, 10, 3.0);
  EXPECT_LT(wide.lo, narrow.lo);
  EXPECT_GT(wide.hi, narrow.hi);
}

// ---- percentiles and means ----------------------------------------------------------------

TEST(CampaignPercentile, LinearInterpolationOnHandWorkedLists) {
  // {1, 2, 3, 4}: median h = 1.5 -> 2.5; p90 h = 2.7 -> 3 + 0.7 = 3.7.
  EXPECT_DOUBLE_EQ(*percentile({4, 1, 3, 2}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(*percentile({4, 1, 3, 2}, 0.9), 3.7);
  EXPECT_DOUBLE_EQ(*percentile({4, 1, 3, 2}, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(*percentile({4, 1, 3, 2}, 1.0), 4.0);
  // {1..10}: median 5.5; p90 h = 8.1 -> 9.1.
  std::vector<double> ten = {10, 9, 8, 7, 6, 5, 4, 3, 2, 1};
  EXPECT_DOUBLE_EQ(*percentile(ten, 0.5), 5.5);
  EXPECT_DOUBLE_EQ(*percentile(ten, 0.9), 9.1);
  // Odd count: the middle value; p90 of {10, 20, 30, 40, 50}: h = 3.6 -> 46.
  EXPECT_DOUBLE_EQ(*percentile({50, 10, 40, 20, 30}, 0.5), 30.0);
  EXPECT_DOUBLE_EQ(*percentile({50, 10, 40, 20, 30}, 0.9), 46.0);
  EXPECT_DOUBLE_EQ(*percentile({7}, 0.9), 7.0);
  EXPECT_FALSE(percentile({}, 0.5).has_value());
  EXPECT_THROW((void)percentile({1}, 1.5), std::invalid_argument);
  EXPECT_THROW((void)percentile({1}, std::nan("")), std::invalid_argument);
}

TEST(CampaignPercentile, MeanAndDescribe) {
  EXPECT_DOUBLE_EQ(*mean({1, 2, 3, 4}), 2.5);
  EXPECT_FALSE(mean({}).has_value());
  const Stats s = describe({3, 1, 2});
  EXPECT_EQ(s.count, 3u);
  EXPECT_DOUBLE_EQ(*s.mean, 2.0);
  EXPECT_DOUBLE_EQ(*s.median, 2.0);
  EXPECT_DOUBLE_EQ(*s.p90, 2.8);
  EXPECT_DOUBLE_EQ(*s.max, 3.0);
  EXPECT_FALSE(describe({}).mean.has_value());
  const Stats with_nan = describe({1, std::nan(""), 3});
  EXPECT_TRUE(std::isnan(*with_nan.mean));
  EXPECT_TRUE(std::isnan(*with_nan.median));
  EXPECT_TRUE(std::isnan(*with_nan.max));
}

// ---- summary ------------------------------------------------------------------------------

MissionResult result(Outcome o, double time_s, double error_m, double distance_m) {
  MissionResult r;
  r.outcome = o;
  r.declared = o == Outcome::kSuccess || o == Outcome::kDeclaredWrong;
  r.identification_time_s = time_s;
  r.error_m = error_m;
  r.distance_m = distance_m;
  r.mission_time_s = time_s + 100.0;
  r.home_reached = o != Outcome::kAborted;
  return r;
}

TEST(CampaignSummary, OnAHandBuiltCampaign) {
  const std::vector<MissionResult> runs = {
      result(Outcome::kSuccess, 100, 1.0, 500),       result(Outcome::kSuccess, 200, 2.0, 600),
      result(Outcome::kDeclaredWrong, 300, 12.0, 700), result(Outcome::kOverTime, 0, 0, 800),
      result(Outcome::kSuccess, 400, 3.0, 900),       result(Outcome::kAborted, 0, 0, 1000),
      result(Outcome::kSuccess, 500, 4.0, 1100),
  };
  std::vector<MissionResult> by_rule = runs;
  by_rule[1].declared_by = cpt::app::DeclaredBy::kNearSource;  // a success
  by_rule[2].declared_by = cpt::app::DeclaredBy::kNearSource;  // the wrong one
  by_rule[4].declared_by = cpt::app::DeclaredBy::kDeadline;    // a success
  const CampaignSummary s = summarize(by_rule);
  EXPECT_EQ(s.requested, 7u);
  EXPECT_EQ(s.runs, 7u);
  EXPECT_FALSE(s.interrupted);
  EXPECT_EQ(s.successes, 4u);
  EXPECT_EQ(s.declared_wrong, 1u);
  EXPECT_EQ(s.over_time, 1u);
  EXPECT_EQ(s.aborted, 1u);
  EXPECT_EQ(s.declared, 5u);
  EXPECT_EQ(s.declared_near_source, 2u);
  EXPECT_EQ(s.declared_deadline, 1u);
  EXPECT_EQ(s.deadline_successes, 1u);
  EXPECT_EQ(s.home_reached, 6u);
  EXPECT_DOUBLE_EQ(*s.success_rate, 4.0 / 7.0);
  EXPECT_EQ(*s.success_ci95, *wilson_interval(4, 7));
  // Times of the successes only: {100, 200, 400, 500}.
  EXPECT_DOUBLE_EQ(*s.time_s.mean, 300.0);
  EXPECT_DOUBLE_EQ(*s.time_s.median, 300.0);
  EXPECT_DOUBLE_EQ(*s.time_s.p90, 470.0);  // h = 2.7: 400 + 0.7 * 100
  // Errors of every declared source: {1, 2, 12, 3, 4}.
  EXPECT_DOUBLE_EQ(*s.error_m.mean, 4.4);
  EXPECT_DOUBLE_EQ(*s.error_m.median, 3.0);
  EXPECT_DOUBLE_EQ(*s.error_m.max, 12.0);
  EXPECT_DOUBLE_EQ(*s.error_success_m.mean, 2.5);
  EXPECT_DOUBLE_EQ(*s.error_success_m.max, 4.0);
  EXPECT_DOUBLE_EQ(*s.mean_distance_m, 800.0);

  const auto j = to_json(s);
  for (const char* key : {"runs", "successes", "success_rate", "success_ci95", "declared_wrong",
                          "over_time", "aborted", "mean_time_s", "median_time_s", "p90_time_s",
                          "mean_error_m", "median_error_m", "max_error_m", "mean_distance_m"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["runs"], 7);
  EXPECT_EQ(j["declared_near_source"], 2);
  EXPECT_EQ(j["declared_deadline"], 1);
  EXPECT_EQ(j["deadline_successes"], 1);
  EXPECT_EQ(j["success_ci95"].size(), 2u);
  EXPECT_DOUBLE_EQ(j["success_ci95"][0].get<double>(), s.success_ci95->lo);
  EXPECT_DOUBLE_EQ(j["p90_time_s"].get<double>(), 470.0);
  EXPECT_DOUBLE_EQ(j["max_error_m"].get<double>(), 12.0);

  const std::string text = to_text(s);
  EXPECT_NE(text.find("4 / 7 = 57.1 %"), std::string::npos) << text;
  EXPECT_NE(text.find("mean 300.0 s, median 300.0 s, p90 470.0 s"), std::string::npos) << text;
  EXPECT_NE(text.find("declared by       SIZ_F 2, near-source rule 2, deadline rule 1 (1 of "
                      "them a success)"),
            std::string::npos)
      << text;
  EXPECT_EQ(text.find("INTERRUPTED"), std::string::npos);
}

TEST(CampaignSummary, OneOfAThingIsSingular) {
  const std::string one = to_text(summarize({result(Outcome::kSuccess, 100, 1, 500)}));
  for (const char* text : {"identification time of the 1 success: ",
                           "localisation error of the 1 declared source: "}) {
    EXPECT_NE(one.find(text), std::string::npos) << text << "\n" << one;
  }
  const std::string two = to_text(summarize({result(Outcome::kSuccess, 100, 1, 500),
                                             result(Outcome::kSuccess, 200, 2, 500)}));
  EXPECT_NE(two.find("identification time of the 2 successes: "), std::string::npos) << two;
  EXPECT_EQ(counted(0, "run", "runs"), "0 runs");
  EXPECT_EQ(counted(1, "run", "runs"), "1 run");
  EXPECT_EQ(counted(20, "run", "runs"), "20 runs");
}

TEST(CampaignSummary, UndefinedStatisticsAreNullInTheJson) {
  const std::vector<MissionResult> none = {result(Outcome::kOverTime, 0, 0, 500),
                                           result(Outcome::kAborted, 0, 0, 700)};
  const auto j = to_json(summarize(none));
  EXPECT_EQ(j["successes"], 0);
  EXPECT_EQ(j["success_rate"], 0.0);
  EXPECT_EQ(j["success_ci95"][0], 0.0);
  for (const char* key : {"mean_time_s", "median_time_s", "p90_time_s", "mean_error_m",
                          "median_error_m", "max_error_m", "mean_error_success_m"}) {
    EXPECT_TRUE(j[key].is_null()) << key;
  }
  EXPECT_DOUBLE_EQ(j["mean_distance_m"].get<double>(), 600.0);
  EXPECT_NE(to_text(summarize(none)).find("n/a"), std::string::npos);

  const auto empty = to_json(summarize({}));
  for (const char* key : {"success_rate", "success_ci95", "mean_time_s", "mean_distance_m"}) {
    EXPECT_TRUE(empty[key].is_null()) << key;
  }
  EXPECT_EQ(empty["runs"], 0);
  EXPECT_THROW((void)summarize(none, 1), std::invalid_argument);
}

// ---- CSV ----------------------------------------------------------------------------------

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      parts.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  parts.push_back(cur);
  return parts;
}

TEST(CampaignRunCsv, HasAHeaderAndOneRowPerRun) {
  const auto runs = run_with_jobs(2, 57, 5);
  std::string csv = csv_of(runs);
  ASSERT_FALSE(csv.empty());
  ASSERT_EQ(csv.back(), '\n');
  csv.pop_back();
  const auto lines = split(csv, '\n');
  ASSERT_EQ(lines.size(), 58u);
  EXPECT_EQ(lines[0], kRunCsvHeader);
  EXPECT_EQ(split(lines[0], ',').size(), 15u);
  std::size_t undeclared = 0;
  std::size_t by_near_source = 0;
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const auto f = split(lines[k], ',');
    ASSERT_EQ(f.size(), 15u) << lines[k];
    const MissionResult& r = runs.results[k - 1];
    EXPECT_EQ(f[0], std::to_string(k - 1));
    EXPECT_EQ(f[1], std::to_string(r.seed));
    EXPECT_EQ(f[2], cpt::sim::to_string(r.outcome));
    EXPECT_EQ(f[3], r.declared ? "1" : "0");
    if (r.declared) {
      EXPECT_EQ(std::stod(f[6]), r.error_m);  // shortest round-trip form
      EXPECT_EQ(std::stod(f[7]), r.identification_time_s);
      EXPECT_EQ(f[12], cpt::app::to_string(r.declared_by));
      EXPECT_TRUE(f[12] == "siz_f" || f[12] == "near_source" || f[12] == "deadline") << lines[k];
      by_near_source += f[12] == "near_source" ? 1 : 0;
    } else {
      ++undeclared;
      EXPECT_TRUE(f[4].empty() && f[5].empty() && f[6].empty() && f[7].empty() &&
                  f[12].empty())
          << lines[k];
    }
    EXPECT_EQ(f[8], std::to_string(r.lcdps));
    EXPECT_EQ(std::stod(f[9]), r.distance_m);
    EXPECT_EQ(std::stod(f[11]), r.mission_time_s);
    EXPECT_EQ(std::stod(f[13]), r.true_source_m.x);
    EXPECT_EQ(std::stod(f[14]), r.true_source_m.y);
  }
  EXPECT_GT(undeclared, 0u);
  EXPECT_GT(by_near_source, 0u);
}

TEST(CampaignRunCsv, AnUnwritablePathIsAnError) {
  EXPECT_THROW(write_runs_csv("/nonexistent/dir/runs.csv", CampaignRuns{}), std::runtime_error);
}

// ---- progress display ---------------------------------------------------------------------

Progress at(std::size_t done, std::size_t total, double elapsed_s) {
  Progress p;
  p.done = done;
  p.total = total;
  p.successes = done * 9 / 10;
  p.elapsed_s = elapsed_s;
  p.eta_s = done == 0 ? 0.0 : elapsed_s / static_cast<double>(done) * static_cast<double>(total - done);
  return p;
}

TEST(CampaignProgressReporter, LinesEveryTenthWhenFast) {
  std::ostringstream out;
  ProgressReporter r(out, ProgressStyle::kLines);
  for (std::size_t d = 1; d <= 100; ++d) r.update(at(d, 100, 0.01 * static_cast<double>(d)));
  r.finish();
  const std::string s = out.str();
  EXPECT_EQ(std::count(s.begin(), s.end(), '\n'), 10) << s;
  EXPECT_NE(s.find("campaign: 10/100 runs (10.0 %), success 90.0 %, elapsed 0:00, ETA 0:01\n"),
            std::string::npos)
      << s;
  EXPECT_NE(s.find("campaign: 100/100 runs (100.0 %), success 90.0 %, elapsed 0:01\n"),
            std::string::npos)
      << s;
  EXPECT_EQ(s.find('\r'), std::string::npos);
}

TEST(CampaignProgressReporter, LinesEveryFiveSecondsWhenSlow) {
  std::ostringstream out;
  ProgressReporter r(out, ProgressStyle::kLines, "tune");
  // 1000 runs, one every 1 s: 0.1 % each, so only the 5 s rule (and the tenths) print.
  for (std::size_t d = 1; d <= 20; ++d) r.update(at(d, 1000, static_cast<double>(d)));
  const std::string s = out.str();
  EXPECT_EQ(std::count(s.begin(), s.end(), '\n'), 4) << s;  // at 5, 10, 15, 20 s
  EXPECT_EQ(s.rfind("tune: 5/1000 runs", 0), 0u) << s;
}

TEST(CampaignProgressReporter, BarRedrawsInPlaceAndFinishEndsTheLine) {
  std::ostringstream out;
  ProgressReporter r(out, ProgressStyle::kBar);
  r.update(at(1, 4, 0.0));
  r.update(at(2, 4, 0.01));  // within 0.1 s of the last draw: skipped
  r.update(at(3, 4, 0.5));
  r.update(at(4, 4, 0.51));  // the last one is always drawn
  r.finish();
  r.finish();
  const std::string s = out.str();
  EXPECT_EQ(std::count(s.begin(), s.end(), '\r'), 3) << s;
  EXPECT_EQ(std::count(s.begin(), s.end(), '\n'), 1) << s;
  EXPECT_NE(s.find("[=======>                      ]  1/4  25.0 %  success 0.0 %  ETA 0:00"),
            std::string::npos)
      << s;
  EXPECT_NE(s.find("[==============================]  4/4  100.0 %  success 75.0 %  done in 0:01"),
            std::string::npos)
      << s;
}

// Under MPI rank 0 sees its own runs only: the lines and the bar say whose runs they count.
TEST(CampaignProgressReporter, AShareOfTheRunsIsShownAsWhoseShareItIs) {
  std::ostringstream lines, bar;
  ProgressReporter l(lines, ProgressStyle::kLines, "campaign", "rank 0 of 2");
  ProgressReporter b(bar, ProgressStyle::kBar, "campaign", "rank 0 of 2");
  l.update(at(1, 10, 0.5));
  b.update(at(1, 10, 0.5));
  EXPECT_EQ(lines.str().rfind("campaign, rank 0 of 2: 1/10 of its runs (10.0 %), success ", 0), 0u)
      << lines.str();
  EXPECT_NE(bar.str().find("]  rank 0 of 2: 1/10 of its runs  10.0 %  success "), std::string::npos)
      << bar.str();
}

TEST(CampaignProgressReporter, NoneIsSilentAndAutoFollowsTheTerminal) {
  std::ostringstream out;
  ProgressReporter r(out, ProgressStyle::kNone);
  r.update(at(1, 1, 0));
  r.finish();
  EXPECT_TRUE(out.str().empty());
  EXPECT_THROW(ProgressReporter(out, ProgressStyle::kAuto), std::invalid_argument);
  EXPECT_EQ(resolve_style(ProgressStyle::kAuto, -1), ProgressStyle::kLines);  // not a terminal
  EXPECT_EQ(resolve_style(ProgressStyle::kBar, -1), ProgressStyle::kBar);
}

TEST(CampaignProgressReporter, Durations) {
  EXPECT_EQ(format_duration(0), "0:00");
  EXPECT_EQ(format_duration(83.4), "1:23");
  EXPECT_EQ(format_duration(3600 * 12 + 187), "12:03:07");
  EXPECT_EQ(format_duration(-1), "?");
  EXPECT_EQ(format_duration(std::numeric_limits<double>::infinity()), "?");
}

// ---- records and ranks --------------------------------------------------------------------

TEST(CampaignRecordCodec, RoundTripsEveryBit) {
  RunRecord r;
  r.position = 123456;
  r.result = cpt::test::synthetic_mission(77, 0);
  r.result.source_m = {-0.0, std::numeric_limits<double>::denorm_min()};
  r.result.true_source_m = {std::numeric_limits<double>::max(), -0.0};
  r.result.error_m = std::nan("0x1234");
  r.result.lcdps = 0xFFFF'FFFFu;
  r.result.home_reached = true;
  for (Outcome o : {Outcome::kSuccess, Outcome::kDeclaredWrong, Outcome::kOverTime, Outcome::kAborted}) {
    r.result.outcome = o;
    r.result.declared = o == Outcome::kSuccess || o == Outcome::kDeclaredWrong;
    r.result.declared_by = o == Outcome::kSuccess         ? cpt::app::DeclaredBy::kSizF
                           : o == Outcome::kDeclaredWrong ? cpt::app::DeclaredBy::kNearSource
                                                          : cpt::app::DeclaredBy::kNone;
    const RunRecord back = decode(encode(r));
    EXPECT_EQ(encode(back), encode(r));
    EXPECT_EQ(back.position, r.position);
    EXPECT_EQ(back.result.outcome, o);
    EXPECT_EQ(back.result.declared, r.result.declared);
    EXPECT_EQ(back.result.declared_by, r.result.declared_by);
    EXPECT_TRUE(std::signbit(back.result.source_m.x));
    EXPECT_EQ(back.result.true_source_m.x, std::numeric_limits<double>::max());
    EXPECT_TRUE(std::signbit(back.result.true_source_m.y));
    EXPECT_TRUE(std::isnan(back.result.error_m));
  }
  RecordWords w = encode(r);
  w[5] ^= 1;
  EXPECT_THROW((void)decode(w), std::runtime_error);
}

TEST(CampaignRecordCodec, RefusesARuleThatDoesNotExist) {
  RunRecord r;
  r.result = cpt::test::synthetic_mission(5, 0);
  r.result.declared = true;
  r.result.declared_by = static_cast<cpt::app::DeclaredBy>(4);  // one past kDeadline
  EXPECT_THROW((void)decode(encode(r)), std::runtime_error);
  r.result.declared_by = cpt::app::DeclaredBy::kNone;  // declared, but by no rule
  EXPECT_THROW((void)decode(encode(r)), std::runtime_error);
  r.result.declared = false;
  r.result.declared_by = cpt::app::DeclaredBy::kSizF;  // a rule, but nothing declared
  EXPECT_THROW((void)decode(encode(r)), std::runtime_error);
}

// P ranks simulated by P threads of this process: the collectives meet at a barrier.
class FakeWorld {
 public:
  explicit FakeWorld(int size) : size_(size), sync_(size), slots_(static_cast<std::size_t>(size)),
                                 flags_(static_cast<std::size_t>(size)) {}

  class Rank final : public Cluster {
   public:
    Rank(FakeWorld& w, int rank) : w_(w), rank_(rank) {}
    int rank() const override { return rank_; }
    int size() const override { return w_.size_; }
    int local_size() const override { return w_.size_; }
    std::string description() const override { return "fake"; }
    std::vector<RunRecord> all_gather(const std::vector<RunRecord>& mine) override {
      // Through the wire form, as MPI would carry them.
      std::vector<RunRecord> wire;
      for (const auto& r : mine) wire.push_back(decode(encode(r)));
      w_.slots_[static_cast<std::size_t>(rank_)] = wire;
      w_.sync_.arrive_and_wait();
      std::vector<RunRecord> all;
      for (const auto& s : w_.slots_) all.insert(all.end(), s.begin(), s.end());
      w_.sync_.arrive_and_wait();
      return all;
    }
    bool any(bool flag) override {
      w_.flags_[static_cast<std::size_t>(rank_)] = flag ? 1 : 0;
      w_.sync_.arrive_and_wait();
      const bool result = std::any_of(w_.flags_.begin(), w_.flags_.end(), [](int f) { return f != 0; });
      w_.sync_.arrive_and_wait();
      return result;
    }

   private:
    FakeWorld& w_;
    int rank_;
  };

  // Runs body(cluster) on every rank; returns each rank's result.
  template <typename T, typename Body>
  std::vector<T> run(Body body) {
    std::vector<T> out(static_cast<std::size_t>(size_));
    std::vector<std::jthread> ranks;
    for (int r = 0; r < size_; ++r) {
      ranks.emplace_back([&, r] {
        Rank cluster(*this, r);
        out[static_cast<std::size_t>(r)] = body(cluster);
      });
    }
    ranks.clear();  // join
    return out;
  }

 private:
  int size_;
  std::barrier<> sync_;
  std::vector<std::vector<RunRecord>> slots_;
  std::vector<int> flags_;
};

TEST(CampaignDistributed, EveryRankGetsTheSingleProcessCampaign) {
  RunnerOptions o;
  o.jobs = 2;
  SingleProcess single;
  const auto reference = run_campaign(synthetic_fn(cpt::test::sleeping(100)), 31, 47, o, single);
  const std::string ref_json = to_json(summarize(reference.results, reference.requested)).dump();
  const std::string ref_csv = csv_of(reference);
  for (int ranks : {2, 3}) {
    FakeWorld world(ranks);
    const auto all = world.run<CampaignRuns>([&](Cluster& c) {
      return run_campaign(synthetic_fn(cpt::test::sleeping(100)), 31, 47, o, c);
    });
    for (const auto& runs : all) {
      EXPECT_EQ(to_json(summarize(runs.results, runs.requested)).dump(), ref_json) << ranks;
      EXPECT_EQ(csv_of(runs), ref_csv) << ranks;
    }
  }
}

TEST(CampaignDistributed, RunDistributedKeepsTheOrderOfTheSeeds) {
  const std::vector<std::uint64_t> seeds = {9, 1, 8, 2, 7, 3, 6};
  FakeWorld world(3);
  const auto all = world.run<std::vector<MissionResult>>(
      [&](Cluster& c) { return run_distributed(synthetic_fn(), seeds, {}, c); });
  for (const auto& results : all) {
    ASSERT_EQ(results.size(), seeds.size());
    for (std::size_t k = 0; k < seeds.size(); ++k) {
      EXPECT_EQ(encode({k, results[k]}), encode({k, cpt::test::synthetic_mission(seeds[k], k)}));
    }
  }
  SingleProcess single;
  EXPECT_EQ(run_distributed(synthetic_fn(), seeds, {}, single).size(), seeds.size());
}

TEST(CampaignDistributed, AFailureOnOneRankFailsEveryRank) {
  FakeWorld world(2);
  const auto messages = world.run<std::string>([&](Cluster& c) -> std::string {
    try {
      (void)run_campaign(synthetic_fn(cpt::test::throwing_at(3)), 1, 10, {}, c);  // run 3: rank 1
      return "no exception";
    } catch (const MissionError& e) {
      return "mission error " + std::to_string(e.index());
    } catch (const std::runtime_error& e) {
      return e.what();
    }
  });
  EXPECT_EQ(messages[1], "mission error 3");
  EXPECT_NE(messages[0].find("another MPI rank"), std::string::npos) << messages[0];
}

TEST(CampaignDistributed, AnInterruptedBatchThrowsInterrupted) {
  std::atomic<bool> cancel{true};
  RunnerOptions o;
  o.cancel = &cancel;
  SingleProcess single;
  EXPECT_THROW((void)run_distributed(synthetic_fn(), {1, 2, 3}, o, single), Interrupted);
}

TEST(CampaignDistributed, DefaultJobsShareTheCoresOfAMachine) {
  SingleProcess single;
  EXPECT_EQ(default_jobs_per_rank(single), default_jobs());
  FakeWorld world(64);
  FakeWorld::Rank r(world, 0);
  EXPECT_EQ(default_jobs_per_rank(r), std::max<std::size_t>(1, default_jobs() / 64));
}

TEST(CampaignCluster, AProcessNotStartedByMpiIsASingleProcess) {
  if (launched_by_mpi()) GTEST_SKIP() << "running under an MPI launcher";
  Cluster& c = process_cluster();
  EXPECT_EQ(c.size(), 1);
  EXPECT_EQ(c.rank(), 0);
  EXPECT_EQ(c.description(), "single process");
}

// Without MPI, each of P ranks that mpirun started would fly the whole campaign and write
// the same files: refused. (The MPI build is tested under mpirun itself.)
TEST(CampaignCluster, ABuildWithoutMpiRefusesToRunAsOneOfSeveralRanks) {
  if (built_with_mpi()) GTEST_SKIP() << "this build has the MPI back end";
  if (launched_by_mpi()) GTEST_SKIP() << "running under an MPI launcher";
  ::setenv("OMPI_COMM_WORLD_SIZE", "2", 1);
  EXPECT_THROW((void)process_cluster(), ClusterError);
  ::setenv("OMPI_COMM_WORLD_SIZE", "1", 1);  // mpirun -n 1: one process, fine
  EXPECT_EQ(process_cluster().size(), 1);
  ::unsetenv("OMPI_COMM_WORLD_SIZE");
}

// A PMIx-only launcher (srun --mpi=pmix) gives each rank its number and not how many there
// are: every rank after the first refuses, so the job fails instead of flying P campaigns.
TEST(CampaignCluster, ABuildWithoutMpiRefusesToRunAsASecondRank) {
  if (built_with_mpi()) GTEST_SKIP() << "this build has the MPI back end";
  if (launched_by_mpi()) GTEST_SKIP() << "running under an MPI launcher";
  for (const char* name : {"PMIX_RANK", "PMI_RANK", "OMPI_COMM_WORLD_RANK"}) {
    ::setenv(name, "1", 1);
    try {
      (void)process_cluster();
      ADD_FAILURE() << name << "=1 was not refused";
    } catch (const ClusterError& e) {
      EXPECT_NE(std::string(e.what()).find("as rank 1, but this build has no MPI"),
                std::string::npos) << e.what();
    }
    ::setenv(name, "0", 1);  // the first rank cannot tell: it runs
    EXPECT_EQ(process_cluster().size(), 1) << name;
    ::unsetenv(name);
  }
}

}  // namespace
