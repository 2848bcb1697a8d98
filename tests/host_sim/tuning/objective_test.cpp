// The objective J = (1 - success_rate) + w_time * (mean success time / T_max), with a time
// term of 1 when nothing succeeds, on hand-made runs.
#include <gtest/gtest.h>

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

TEST(TuningObjective, AnInvalidCandidateScoresWorseThanAnyFlownOne) {
  for (double w : {0.0, 0.25, 3.0}) {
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
}

}  // namespace
