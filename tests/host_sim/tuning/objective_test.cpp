// The objective J = (1 - success_rate) + w_time * (mean success time / T_max)
// + 10 * max(0, R - success_rate), with a time term of 1 when nothing succeeds, on hand-made
// runs.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "host_sim/tuning/objective.hpp"

namespace {

using namespace cpt::sim::tuning;
using cpt::sim::MissionResult;
using cpt::sim::Outcome;

MissionResult success(double time_s, double error_m) {
  MissionResult r;
  r.outcome = Outcome::kSuccess;
  r.declared = true;
  r.identification_time_s = time_s;
  r.error_m = error_m;
  return r;
}

MissionResult declared_wrong(double time_s, double error_m) {
  MissionResult r = success(time_s, error_m);
  r.outcome = Outcome::kDeclaredWrong;
  return r;
}

MissionResult over_time() {
  MissionResult r;
  r.outcome = Outcome::kOverTime;
  return r;
}

ObjectiveOptions weights(double w, double t_max_s) {
  ObjectiveOptions o;
  o.time_weight = w;
  o.t_max_s = t_max_s;
  return o;
}

TEST(TuningObjective, IsFailureRatePlusWeightedMeanTimeOfTheSuccesses) {
  const std::vector<MissionResult> runs = {success(100, 1), declared_wrong(50, 10), success(300, 2),
                                           over_time()};
  const EvalResult r = score(runs, weights(0.25, 1000));
  EXPECT_TRUE(r.valid);
  EXPECT_EQ(r.runs, 4u);
  EXPECT_EQ(r.successes, 2u);
  EXPECT_DOUBLE_EQ(*r.success_rate, 0.5);
  EXPECT_DOUBLE_EQ(*r.mean_time_s, 200.0);        // the wrong declaration's 50 s does not count
  EXPECT_DOUBLE_EQ(*r.mean_error_m, 13.0 / 3.0);  // every declared source
  EXPECT_DOUBLE_EQ(r.objective, 0.5 + 0.25 * 0.2);
}

TEST(TuningObjective, WithoutSuccessTheTimeTermIsOne) {
  const EvalResult r = score({over_time(), declared_wrong(10, 30)}, weights(0.25, 1000));
  EXPECT_EQ(r.successes, 0u);
  EXPECT_FALSE(r.mean_time_s.has_value());
  EXPECT_DOUBLE_EQ(*r.mean_error_m, 30.0);
  EXPECT_DOUBLE_EQ(r.objective, 1.25);
  // A quick wrong declaration is not rewarded over running out of time.
  EXPECT_DOUBLE_EQ(score({over_time()}, weights(0.25, 1000)).objective, r.objective);
}

TEST(TuningObjective, TheWeightAndTMaxScaleTheTimeTerm) {
  const std::vector<MissionResult> runs = {success(120, 1), over_time()};
  EXPECT_DOUBLE_EQ(score(runs, weights(0.0, 1000)).objective, 0.5);
  EXPECT_DOUBLE_EQ(score(runs, weights(1.0, 600)).objective, 0.5 + 0.2);
  EXPECT_DOUBLE_EQ(score({success(0, 0)}, weights(0.25, 1000)).objective, 0.0);
}

TEST(TuningObjective, FasterSuccessesScoreBetterAtTheSameRate) {
  const auto fast = score({success(100, 1), over_time()}, weights(0.25, 1000));
  const auto slow = score({success(400, 1), over_time()}, weights(0.25, 1000));
  EXPECT_LT(fast.objective, slow.objective);
  // ... but one more success in 50 runs outweighs 80 s of mean time (w 0.25, T_max 1000 s).
  std::vector<MissionResult> a(50, over_time()), b(50, over_time());
  for (int i = 0; i < 10; ++i) a[i] = success(200, 1);
  for (int i = 0; i < 11; ++i) b[i] = success(279, 1);
  EXPECT_LT(score(b, weights(0.25, 1000)).objective, score(a, weights(0.25, 1000)).objective);
}

ObjectiveOptions with_floor(double w, double min_success) {
  ObjectiveOptions o = weights(w, 1000);
  o.min_success = min_success;
  return o;
}

// k successes at time_s in 100 runs, the rest over time.
std::vector<MissionResult> hundred_runs(int k, double time_s) {
  std::vector<MissionResult> runs(100, over_time());
  for (int i = 0; i < k; ++i) runs[i] = success(time_s, 1);
  return runs;
}

TEST(TuningObjective, EachPointOfSuccessBelowTheFloorCostsTenMore) {
  // 88 of 100 against a floor of 90 %: two points short, 10 * 0.02 on top.
  EXPECT_DOUBLE_EQ(score(hundred_runs(88, 400), with_floor(1.0, 0.9)).objective,
                   0.12 + 0.4 + 10 * 0.02);
  // At or above the floor nothing is added, and a floor of 0 is the plain objective.
  EXPECT_DOUBLE_EQ(score(hundred_runs(90, 400), with_floor(1.0, 0.9)).objective, 0.1 + 0.4);
  EXPECT_DOUBLE_EQ(score(hundred_runs(95, 400), with_floor(1.0, 0.9)).objective, 0.05 + 0.4);
  EXPECT_DOUBLE_EQ(score(hundred_runs(88, 400), with_floor(1.0, 0.0)).objective,
                   score(hundred_runs(88, 400), weights(1.0, 1000)).objective);
}

TEST(TuningObjective, WithAFloorTheFastestSetAboveItWins) {
  // Measured shape of the paper scenario (README, "Success against time"): declaring sooner
  // loses successes. With w_time 1 and R 0.9, 90 % in 420 s beats 92 % in 570 s (a point
  // above the floor is worth 10 s) and 87 % in 370 s (a point below it costs 110 s).
  const auto floor = with_floor(1.0, 0.9);
  const double fast_enough = score(hundred_runs(90, 420), floor).objective;
  EXPECT_LT(fast_enough, score(hundred_runs(92, 570), floor).objective);
  EXPECT_LT(fast_enough, score(hundred_runs(87, 370), floor).objective);
  // Without the floor, the same weight prefers the fastest of the three.
  EXPECT_LT(score(hundred_runs(87, 370), weights(1.0, 1000)).objective,
            score(hundred_runs(90, 420), weights(1.0, 1000)).objective);
}

TEST(TuningObjective, AnInvalidCandidateScoresWorseThanAnyFlownOne) {
  for (double w : {0.0, 0.25, 3.0}) {
    for (double floor : {0.5, 1.0}) {
      const EvalResult invalid = invalid_result(with_floor(w, floor));
      EXPECT_DOUBLE_EQ(invalid.objective, 2.0 + w + 10 * floor);
      EXPECT_GT(invalid.objective, score({over_time()}, with_floor(w, floor)).objective);
    }
    const EvalResult invalid = invalid_result(weights(w, 1000));
    EXPECT_FALSE(invalid.valid);
    EXPECT_FALSE(invalid.success_rate.has_value());
    EXPECT_DOUBLE_EQ(invalid.objective, 2.0 + w);
    EXPECT_EQ(invalid_objective(weights(w, 1000)), invalid.objective);
    EXPECT_GT(invalid.objective, score({over_time()}, weights(w, 1000)).objective);  // the worst flown J
  }
}

TEST(TuningObjective, RejectsNoRunsAndBadWeights) {
  EXPECT_THROW(score({}, weights(0.25, 1000)), std::invalid_argument);
  EXPECT_THROW(score({over_time()}, weights(-0.1, 1000)), std::invalid_argument);
  EXPECT_THROW(score({over_time()}, weights(0.25, 0)), std::invalid_argument);
  for (double floor : {-0.1, 1.1, std::nan("")}) {
    EXPECT_THROW(score({over_time()}, with_floor(0.25, floor)), std::invalid_argument) << floor;
  }
}

}  // namespace
