// The NLopt loop on synthetic problems with a known optimum: it improves a deliberately bad
// start, rounds integers, never re-evaluates a rounded point (but logs the repeat), never
// flies a candidate that fails validate(), keeps the running best, and is deterministic.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "firmware/config/key_units.hpp"
#include "host_sim/campaign/distributed.hpp"
#include "host_sim/scenario/firmware_params_json.hpp"
#include "host_sim/tuning/tune_trace_csv.hpp"
#include "host_sim/tuning/tuner.hpp"

namespace {

using namespace cpt::sim::tuning;
using cpt::app::PayloadParams;
using cpt::config::degrees_to_rad;
using cpt::config::rad_to_degrees;

// The optimum of the synthetic problem: eps_F = 31.7 m, N_min = 4 (of N_ini = 20).
constexpr double kBestEps = 31.7;
constexpr double kBestNMin = 4.0;

EvalResult synthetic_result(double objective) {
  EvalResult r;
  r.runs = 1;
  r.objective = objective;
  return r;
}

// A smooth bowl over eps_F and N_min, scaled so both matter about equally.
double bowl(const PayloadParams& p) {
  const double de = (p.siz.eps_f_m - kBestEps) / 48.0;
  const double dn = (p.siz.n_min - kBestNMin) / 10.0;
  return de * de + dn * dn;
}

// Counts its calls and records what it was asked.
struct CountingEval {
  int calls = 0;
  std::vector<PayloadParams> seen;
  EvalFn fn(double (*f)(const PayloadParams&)) {
    return [this, f](const PayloadParams& p) {
      ++calls;
      seen.push_back(p);
      return synthetic_result(f(p));
    };
  }
};

PayloadParams bad_start() {
  PayloadParams p;
  p.siz.n_ini = 20;
  p.siz.eps_f_m = 2.0;  // both at the far corners of their bounds from the optimum
  p.siz.n_min = 12;
  return p;
}

std::vector<TunedParameter> eps_and_n_min() {
  return {parse_parameter_spec("siz.eps_f_m=2:50"), parse_parameter_spec("siz.n_min=2:12")};
}

TunerOptions with(Algorithm a, std::size_t max_evals) {
  TunerOptions o;
  o.algorithm = a;
  o.max_evals = max_evals;
  return o;
}

std::string csv_of(const TuneResult& r) {
  std::string s;
  for (const TraceRow& row : r.trace) s += trace_csv_row(row) + "\n";
  return s;
}

std::string name_of(const ::testing::TestParamInfo<Algorithm>& info) { return to_string(info.param); }

// BOBYQA and Subplex find the optimum of the bowl, the integer included, in 60 evaluations.
class TuningLoopFindsTheOptimum : public ::testing::TestWithParam<Algorithm> {};

TEST_P(TuningLoopFindsTheOptimum, FromABadStartOnABowlWithAnIntegerParameter) {
  CountingEval eval;
  const TuneResult r = tune(bad_start(), eps_and_n_min(), eval.fn(bowl), with(GetParam(), 60));
  ASSERT_TRUE(r.best_row.has_value());
  const double start_j = bowl(bad_start());
  EXPECT_EQ(r.trace.front().values, (std::vector<double>{2.0, 12.0}));  // local: x0 comes first
  EXPECT_DOUBLE_EQ(r.trace.front().result.objective, start_j);
  EXPECT_LT(r.trace[*r.best_row].result.objective, 0.01 * start_j);
  EXPECT_EQ(r.best_params.siz.n_min, kBestNMin);
  EXPECT_NEAR(r.best_params.siz.eps_f_m, kBestEps, 2.0);
  EXPECT_EQ(r.best_params.siz.n_ini, 20);  // untuned fields keep the start's values
  EXPECT_LE(r.trace.size(), 60u);
}

INSTANTIATE_TEST_SUITE_P(Algorithms, TuningLoopFindsTheOptimum,
                         ::testing::Values(Algorithm::kBobyqa, Algorithm::kSbplx), name_of);

// The first evaluation of a local optimiser is the start the user gave, even one that lies
// closer to a bound than a quarter of the range (BOBYQA moved such a start by itself).
class TheFirstEvaluationIsTheStart : public ::testing::TestWithParam<Algorithm> {};

TEST_P(TheFirstEvaluationIsTheStart, WhenItLiesNearABound) {
  PayloadParams start = bad_start();
  start.siz.eps_f_m = 3.5;  // 1.5 m above the lower bound of [2, 50]
  start.siz.n_min = 11;     // 1 below the upper bound of [2, 12]
  CountingEval eval;
  const TuneResult r = tune(start, eps_and_n_min(), eval.fn(bowl), with(GetParam(), 10));
  ASSERT_FALSE(r.trace.empty());
  EXPECT_EQ(r.trace.front().values, (std::vector<double>{3.5, 11.0}));
  ASSERT_FALSE(eval.seen.empty());
  EXPECT_EQ(eval.seen.front().siz.eps_f_m, 3.5);
}

INSTANTIATE_TEST_SUITE_P(LocalAlgorithms, TheFirstEvaluationIsTheStart,
                         ::testing::Values(Algorithm::kBobyqa, Algorithm::kCobyla,
                                           Algorithm::kSbplx, Algorithm::kNelderMead),
                         name_of);

// A log10 parameter's start flies as given, not as 10^log10 of it: 6e9 would come back as
// 6000000000.000003, and the start's figure would not be the one its params file gives.
TEST(TuningLoop, ALogScaleStartFliesWithItsExactValue) {
  PayloadParams start;
  start.detector.threshold = 6e9;
  ASSERT_NE(std::pow(10.0, std::log10(6e9)), 6e9);  // what the test guards against
  CountingEval eval;
  const std::vector<TunedParameter> threshold = {parse_parameter_spec("detector.threshold")};
  const TuneResult r = tune(start, threshold, eval.fn(bowl), with(Algorithm::kBobyqa, 3));
  ASSERT_FALSE(eval.seen.empty());
  EXPECT_EQ(eval.seen.front().detector.threshold, 6e9);
  EXPECT_EQ(r.trace.front().values, (std::vector<double>{6e9}));
  EXPECT_FALSE(r.trace.front().cached);
}

// A bowl over the near-source rule's sample count, lowest at 1, and the detection threshold.
double confirm_bowl(const PayloadParams& p) {
  const double dc = p.near_source.confirm_samples - 1.0;
  const double dt = std::log10(p.detector.threshold) - 9.0;
  return dc * dc + dt * dt;
}

// An integer with a range of 2 started inside it (2 in [1, 3]) next to a log10 parameter:
// a first step of half the range made BOBYQA refuse to start ("insufficient space between
// the bounds") once it had rescaled the steps. BOBYQA now starts, and its first steps reach
// both neighbours.
TEST(TuningLoop, BobyqaStartsOnAnIntegerWithARangeOfTwo) {
  PayloadParams start;
  start.detector.threshold = 6e9;
  start.near_source.concentration = 3.5e10;
  start.near_source.confirm_samples = 2;
  const std::vector<TunedParameter> params = {
      parse_parameter_spec("detector.threshold"),
      parse_parameter_spec("near_source.confirm_samples=1:3")};
  CountingEval eval;
  TuneResult r;
  ASSERT_NO_THROW(r = tune(start, params, eval.fn(confirm_bowl), with(Algorithm::kBobyqa, 8)));
  ASSERT_GE(eval.seen.size(), 3u);
  std::vector<int> counts;
  for (const PayloadParams& p : eval.seen) counts.push_back(p.near_source.confirm_samples);
  EXPECT_EQ(counts.front(), 2);
  EXPECT_NE(std::find(counts.begin(), counts.end(), 1), counts.end());
  EXPECT_NE(std::find(counts.begin(), counts.end(), 3), counts.end());
  ASSERT_TRUE(r.best_row.has_value());
  EXPECT_EQ(r.best_params.near_source.confirm_samples, 1);
}

// A bowl lowest at one confirming sample.
double one_sample_bowl(const PayloadParams& p) {
  const double dc = p.near_source.confirm_samples - 1.0;
  return dc * dc;
}

// The other algorithms take one first step from a bound, not BOBYQA's two: a range-1
// integer's step of 0.45 (BOBYQA's limit) rounded back onto the start, so they never saw the
// other integer. They step 1 and reach it at once.
class ARangeOneInteger : public ::testing::TestWithParam<Algorithm> {};

TEST_P(ARangeOneInteger, ReachesItsOtherValueInTheFirstSteps) {
  PayloadParams start;
  start.near_source.concentration = 3.5e10;
  start.near_source.confirm_samples = 2;
  const std::vector<TunedParameter> params = {
      parse_parameter_spec("near_source.confirm_samples=1:2")};
  CountingEval eval;
  const TuneResult r = tune(start, params, eval.fn(one_sample_bowl), with(GetParam(), 4));
  ASSERT_FALSE(eval.seen.empty());
  EXPECT_EQ(eval.seen.front().near_source.confirm_samples, 2);
  EXPECT_EQ(r.best_params.near_source.confirm_samples, 1) << r.trace.size() << " rows";
}

INSTANTIATE_TEST_SUITE_P(LocalAlgorithms, ARangeOneInteger,
                         ::testing::Values(Algorithm::kBobyqa, Algorithm::kCobyla,
                                           Algorithm::kSbplx, Algorithm::kNelderMead),
                         name_of);

// A bowl over three parameters whose first steps differ (NLopt then rescales them).
double three_bowl(const PayloadParams& p) {
  const double ds = (p.find_plume.lane_spacing_m - 30.0) / 48.0;
  const double dl = (p.behaviour.lambda_s - 12.0) / 27.0;
  const double dc = std::log10(p.near_source.concentration) - 10.7;
  return ds * ds + dl * dl + dc * dc;
}

// BOBYQA searches x / s and calls back with (x / s) * s, an ulp or two off the start's own
// variable where it did not move it (3.5e10 came back as 34999999999.99986, lambda 10 s as
// 9.999999999999998): every value it flies at the start's variable is the start's value to
// the bit, the first row among them, so the start's figure is the one its params file gives.
TEST(TuningLoop, ARescaledStartFliesWithItsExactValues) {
  PayloadParams start;
  start.find_plume.lane_spacing_m = 25.0;
  start.behaviour.lambda_s = 10.0;
  start.near_source.concentration = 3.5e10;
  const std::vector<TunedParameter> params = {parse_parameter_spec("find_plume.lane_spacing_m"),
                                              parse_parameter_spec("behaviour.lambda_s"),
                                              parse_parameter_spec("near_source.concentration")};
  CountingEval eval;
  tune(start, params, eval.fn(three_bowl), with(Algorithm::kBobyqa, 12));
  ASSERT_GE(eval.seen.size(), 7u);
  EXPECT_EQ(eval.seen.front().find_plume.lane_spacing_m, 25.0);
  EXPECT_EQ(eval.seen.front().behaviour.lambda_s, 10.0);
  EXPECT_EQ(eval.seen.front().near_source.concentration, 3.5e10);
  for (const PayloadParams& p : eval.seen) {
    // Either the start's value or a real step away from it, never an ulp off.
    const double lambda = p.behaviour.lambda_s;
    EXPECT_TRUE(lambda == 10.0 || std::abs(lambda - 10.0) > 1e-9) << lambda;
    const double c = p.near_source.concentration;
    EXPECT_TRUE(c == 3.5e10 || std::abs(c - 3.5e10) > 1.0) << c;
  }
}

// BOBYQA keeps one trust radius for every variable and stops at the coarsest tolerance: an
// integer's tolerance as coarse as 0.05 stopped it with eps_F still moving by half a metre.
// With an integer in the set it now pins eps_F as closely as without one.
TEST(TuningLoop, AnIntegerInTheSetDoesNotStopTheOthersEarly) {
  CountingEval eval;
  const TuneResult r = tune(bad_start(), eps_and_n_min(), eval.fn(bowl),
                            with(Algorithm::kBobyqa, 300));
  EXPECT_EQ(r.best_params.siz.n_min, kBestNMin);
  EXPECT_NEAR(r.best_params.siz.eps_f_m, kBestEps, 0.05) << r.stop_reason;
}

// A bowl over the cast angle, lowest at 40 degrees.
double cast_bowl(const PayloadParams& p) {
  const double d = p.behaviour.cast_rad - degrees_to_rad(40.0);
  return d * d;
}

// Radians * 180 / pi, the plain conversion, which misses the file's degrees for about one
// angle in 30 (37.5's radians give 37.50000000000001).
double plain_degrees(double rad) { return rad * 180.0 / std::numbers::pi; }

// An angle's start flies with the radians the start holds, not as the plain conversion to
// degrees and back would give them: a params file's 37.5 used to fly an ulp away from itself.
TEST(TuningLoop, AnAngleStartFliesWithItsExactRadians) {
  PayloadParams start;
  start.behaviour.cast_rad = degrees_to_rad(37.5);
  ASSERT_NE(degrees_to_rad(plain_degrees(start.behaviour.cast_rad)), start.behaviour.cast_rad);
  EXPECT_EQ(rad_to_degrees(start.behaviour.cast_rad), 37.5);
  CountingEval eval;
  const std::vector<TunedParameter> cast = {parse_parameter_spec("behaviour.cast_deg=30:45")};
  const TuneResult r = tune(start, cast, eval.fn(cast_bowl), with(Algorithm::kBobyqa, 3));
  ASSERT_FALSE(eval.seen.empty());
  EXPECT_EQ(eval.seen.front().behaviour.cast_rad, start.behaviour.cast_rad);
  EXPECT_EQ(r.start_params.behaviour.cast_rad, start.behaviour.cast_rad);
  EXPECT_EQ(r.trace.front().values, r.start_values);
  EXPECT_FALSE(r.trace.front().cached);
}

// ... also from a bound that the start's radians used to read as an ulp beyond (a file's 75
// as 75.00000000000001), under every local algorithm.
TEST(TuningLoop, AnAngleStartOnABoundFliesWithItsExactRadians) {
  PayloadParams start;
  start.behaviour.cast_rad = degrees_to_rad(75.0);
  const std::vector<TunedParameter> cast = {parse_parameter_spec("behaviour.cast_deg=30:75")};
  ASSERT_GT(plain_degrees(start.behaviour.cast_rad), 75.0);
  EXPECT_EQ(rad_to_degrees(start.behaviour.cast_rad), 75.0);
  for (Algorithm a : {Algorithm::kBobyqa, Algorithm::kCobyla, Algorithm::kSbplx,
                      Algorithm::kNelderMead}) {
    CountingEval eval;
    const TuneResult r = tune(start, cast, eval.fn(cast_bowl), with(a, 3));
    ASSERT_FALSE(eval.seen.empty()) << to_string(a);
    EXPECT_EQ(eval.seen.front().behaviour.cast_rad, start.behaviour.cast_rad) << to_string(a);
    for (const PayloadParams& p : eval.seen) {
      EXPECT_LE(p.behaviour.cast_rad, start.behaviour.cast_rad) << to_string(a);
    }
  }
}

// The params file a tune writes must fly what the tuner scored: every angle it flies reads
// back from a params file of that candidate to the bit, and so does the value its trace
// shows. From 30 in [30, 45] BOBYQA's first steps reach 33.75 and 37.5, whose radians the
// plain conversion to degrees did not give back.
TEST(TuningLoop, EveryAngleItFliesIsTheOneItsTraceAndItsParamsFileGive) {
  PayloadParams start;
  start.behaviour.cast_rad = degrees_to_rad(30.0);
  CountingEval eval;
  const std::vector<TunedParameter> cast = {parse_parameter_spec("behaviour.cast_deg=30:45")};
  const TuneResult r = tune(start, cast, eval.fn(cast_bowl), with(Algorithm::kBobyqa, 12));
  std::size_t flown = 0;
  for (const TraceRow& row : r.trace) {
    if (row.cached || !row.result.valid) continue;
    ASSERT_LT(flown, eval.seen.size());
    const PayloadParams& p = eval.seen[flown++];
    const auto file = cpt::sim::firmware_params_to_json(p);
    const PayloadParams back = cpt::sim::load_params_text(file.dump(), "written", PayloadParams{});
    EXPECT_EQ(back.behaviour.cast_rad, p.behaviour.cast_rad) << "eval " << row.eval;
    EXPECT_EQ(degrees_to_rad(row.values[0]), p.behaviour.cast_rad) << "eval " << row.eval;
  }
  EXPECT_EQ(flown, eval.seen.size());
  // The best is one of the candidates flown, and so is its params file read back.
  const double best_rad = r.best_params.behaviour.cast_rad;
  EXPECT_TRUE(std::any_of(eval.seen.begin(), eval.seen.end(),
                          [&](const PayloadParams& p) { return p.behaviour.cast_rad == best_rad; }));
  const auto best_file = cpt::sim::firmware_params_to_json(r.best_params);
  EXPECT_EQ(cpt::sim::load_params_text(best_file.dump(), "best", PayloadParams{}).behaviour.cast_rad,
            best_rad);
}

// A start outside the bounds starts clamped into them; start_params is that start, the
// parameters the first evaluation flies, and keeps every untuned field of the given start.
TEST(TuningLoop, TheStartIsClampedIntoTheBoundsAndFlownAsStartParams) {
  PayloadParams start = bad_start();
  start.siz.eps_f_m = 60.0;  // above [2, 50]
  start.siz.n_min = 1;       // below [2, 12]
  CountingEval eval;
  const TuneResult r = tune(start, eps_and_n_min(), eval.fn(bowl), with(Algorithm::kBobyqa, 3));
  EXPECT_EQ(r.start_values, (std::vector<double>{50.0, 2.0}));
  EXPECT_EQ(r.start_params.siz.eps_f_m, 50.0);
  EXPECT_EQ(r.start_params.siz.n_min, 2);
  EXPECT_EQ(r.start_params.siz.n_ini, 20);
  ASSERT_FALSE(eval.seen.empty());
  EXPECT_EQ(eval.seen.front().siz.eps_f_m, r.start_params.siz.eps_f_m);
  EXPECT_EQ(eval.seen.front().siz.n_min, r.start_params.siz.n_min);
}

// Every algorithm at least improves the bad start tenfold within the same budget (the
// simplex methods and COBYLA may settle on the neighbouring integer).
class TuningLoopImproves : public ::testing::TestWithParam<Algorithm> {};

TEST_P(TuningLoopImproves, ABadStartTenfold) {
  CountingEval eval;
  const TuneResult r = tune(bad_start(), eps_and_n_min(), eval.fn(bowl), with(GetParam(), 60));
  ASSERT_TRUE(r.best_row.has_value());
  EXPECT_LT(r.trace[*r.best_row].result.objective, 0.1 * bowl(bad_start()));
  EXPECT_LE(r.trace.size(), 60u);
}

INSTANTIATE_TEST_SUITE_P(Algorithms, TuningLoopImproves,
                         ::testing::Values(Algorithm::kBobyqa, Algorithm::kCobyla, Algorithm::kSbplx,
                                           Algorithm::kNelderMead, Algorithm::kCrs2),
                         name_of);

TEST(TuningLoop, EveryEvaluationSeesRoundedIntegers) {
  CountingEval eval;
  (void)tune(bad_start(), eps_and_n_min(), eval.fn(bowl), with(Algorithm::kBobyqa, 30));
  ASSERT_FALSE(eval.seen.empty());
  for (const PayloadParams& p : eval.seen) {
    EXPECT_GE(p.siz.n_min, 2);
    EXPECT_LE(p.siz.n_min, 12);
    EXPECT_GE(p.siz.eps_f_m, 2.0);
    EXPECT_LE(p.siz.eps_f_m, 50.0);
  }
}

TEST(TuningLoop, ARepeatedRoundedPointIsACacheHitNotAnotherEvaluation) {
  // Only an integer parameter: the optimiser's continuous steps keep landing on the integers
  // it has already tried.
  CountingEval eval;
  const std::vector<TunedParameter> params = {parse_parameter_spec("siz.n_min=2:12")};
  const TuneResult r = tune(bad_start(), params, eval.fn(bowl), with(Algorithm::kBobyqa, 25));
  ASSERT_GT(r.cache_hits, 0u);
  EXPECT_EQ(static_cast<std::size_t>(eval.calls), r.evaluated);
  EXPECT_EQ(r.evaluated + r.cache_hits + r.invalid, r.trace.size());
  std::map<std::vector<double>, const TraceRow*> first;
  for (const TraceRow& row : r.trace) {
    const auto [it, fresh] = first.emplace(row.values, &row);
    EXPECT_EQ(row.cached, !fresh) << "eval " << row.eval;
    EXPECT_EQ(row.result, it->second->result) << "eval " << row.eval;  // the recorded result
  }
  EXPECT_EQ(static_cast<std::size_t>(eval.calls), first.size());
  EXPECT_EQ(r.best_params.siz.n_min, kBestNMin);
}

double prefers_large_n_min(const PayloadParams& p) { return (12.0 - p.siz.n_min) / 10.0; }

TEST(TuningLoop, CandidatesFailingValidateAreScoredWithThePenaltyAndNeverEvaluated) {
  PayloadParams start = bad_start();
  start.siz.n_ini = 5;
  start.siz.n_min = 3;
  CountingEval eval;
  TunerOptions o = with(Algorithm::kBobyqa, 20);
  o.invalid_objective = 7.5;
  const std::vector<TunedParameter> params = {parse_parameter_spec("siz.n_min=2:12")};
  const TuneResult r = tune(start, params, eval.fn(prefers_large_n_min), o);
  for (const PayloadParams& p : eval.seen) EXPECT_LE(p.siz.n_min, p.siz.n_ini);  // never > N_ini
  ASSERT_GT(r.invalid, 0u);
  for (const TraceRow& row : r.trace) {
    EXPECT_EQ(row.result.valid, row.values[0] <= 5.0) << "eval " << row.eval;
    if (!row.result.valid) {
      EXPECT_EQ(row.result.objective, 7.5);
    }
  }
  EXPECT_EQ(r.best_params.siz.n_min, 5);  // the best valid value
}

TEST(TuningLoop, BestSoFarIsTheRunningMinimumAndTheBestRowTheFirstToReachIt) {
  CountingEval eval;
  const TuneResult r = tune(bad_start(), eps_and_n_min(), eval.fn(bowl), with(Algorithm::kSbplx, 30));
  double best = INFINITY;
  std::size_t best_row = 0;
  for (std::size_t k = 0; k < r.trace.size(); ++k) {
    EXPECT_EQ(r.trace[k].eval, k + 1);
    if (r.trace[k].result.objective < best) {
      best = r.trace[k].result.objective;
      best_row = k;
    }
    EXPECT_EQ(r.trace[k].best_so_far, best);
  }
  EXPECT_EQ(r.best_row, best_row);
  EXPECT_EQ(r.best_values, r.trace[best_row].values);
  EXPECT_EQ(r.best_params.siz.eps_f_m, r.best_values[0]);
}

TEST(TuningLoop, MaxEvalsBoundsTheObjectiveCalls) {
  CountingEval eval;
  int rows = 0;
  TunerOptions o = with(Algorithm::kBobyqa, 7);
  o.on_eval = [&](const TraceRow&) { ++rows; };
  const TuneResult r = tune(bad_start(), eps_and_n_min(), eval.fn(bowl), o);
  EXPECT_EQ(r.trace.size(), 7u);
  EXPECT_EQ(rows, 7);
  EXPECT_EQ(r.stop_reason, "max-evals reached");
  EXPECT_EQ(tune(bad_start(), eps_and_n_min(), eval.fn(bowl), with(Algorithm::kBobyqa, 1)).trace.size(), 1u);
}

TEST(TuningLoop, TheSameInputsGiveTheSameTrace) {
  for (Algorithm a : {Algorithm::kBobyqa, Algorithm::kCrs2}) {  // CRS2 draws random numbers
    CountingEval e1, e2;
    const TuneResult r1 = tune(bad_start(), eps_and_n_min(), e1.fn(bowl), with(a, 40));
    const TuneResult r2 = tune(bad_start(), eps_and_n_min(), e2.fn(bowl), with(a, 40));
    EXPECT_EQ(csv_of(r1), csv_of(r2)) << to_string(a);
  }
  // ... and CRS2's draws follow the seed.
  CountingEval e3, e4;
  TunerOptions other = with(Algorithm::kCrs2, 40);
  other.rng_seed = 99;
  EXPECT_NE(csv_of(tune(bad_start(), eps_and_n_min(), e3.fn(bowl), with(Algorithm::kCrs2, 40))),
            csv_of(tune(bad_start(), eps_and_n_min(), e4.fn(bowl), other)));
}

// A mission that fails ends the tuning, but not the evaluations already flown: the best so
// far is kept, as after Ctrl-C, with the error for the caller to report.
TEST(TuningLoop, AnEvaluationErrorEndsTheRunKeepingTheBestSoFarAndTheError) {
  int calls = 0;
  const EvalFn failing = [&](const PayloadParams& p) {
    if (++calls == 3) throw std::runtime_error("mission 7 exploded");
    return synthetic_result(bowl(p));
  };
  const TuneResult r = tune(bad_start(), eps_and_n_min(), failing, with(Algorithm::kBobyqa, 20));
  EXPECT_EQ(calls, 3);  // nothing evaluated after the failure
  EXPECT_FALSE(r.interrupted);
  ASSERT_TRUE(r.evaluation_error);
  try {
    std::rethrow_exception(r.evaluation_error);
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "mission 7 exploded");
  }
  EXPECT_EQ(r.stop_reason, "evaluation 3 failed: mission 7 exploded");
  ASSERT_EQ(r.trace.size(), 2u);
  ASSERT_TRUE(r.best_row.has_value());
  EXPECT_EQ(r.best_values, r.trace[*r.best_row].values);
  EXPECT_LE(r.trace[*r.best_row].result.objective, r.trace[0].result.objective);
}

// With nothing flown there is nothing to keep: the error is the result.
TEST(TuningLoop, AnErrorInTheFirstEvaluationIsThrown) {
  const EvalFn failing = [](const PayloadParams&) -> EvalResult {
    throw std::runtime_error("the plume dropped 3 filament releases");
  };
  try {
    (void)tune(bad_start(), eps_and_n_min(), failing, with(Algorithm::kBobyqa, 20));
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "the plume dropped 3 filament releases");
  }
}

TEST(TuningLoop, AnInterruptionKeepsTheBestSoFar) {
  int calls = 0;
  const EvalFn interrupted = [&](const PayloadParams& p) {
    if (++calls == 4) throw cpt::sim::campaign::Interrupted("interrupted");
    return synthetic_result(bowl(p));
  };
  const TuneResult r = tune(bad_start(), eps_and_n_min(), interrupted, with(Algorithm::kBobyqa, 20));
  EXPECT_TRUE(r.interrupted);
  EXPECT_EQ(r.stop_reason, "interrupted");
  EXPECT_EQ(r.trace.size(), 3u);
  ASSERT_TRUE(r.best_row.has_value());
  EXPECT_EQ(r.best_values, r.trace[*r.best_row].values);
}

// No comparison orders a NaN: a NaN J first (no valid mission gives one) would have stayed
// the best whatever came after it.
TEST(TuningLoop, ANaNObjectiveIsNeverTheBest) {
  int calls = 0;
  const EvalFn nan_first = [&](const PayloadParams& p) {
    return synthetic_result(++calls == 1 ? std::nan("") : bowl(p));
  };
  const TuneResult r = tune(bad_start(), eps_and_n_min(), nan_first, with(Algorithm::kBobyqa, 10));
  ASSERT_GT(r.trace.size(), 1u);
  EXPECT_TRUE(std::isnan(r.trace.front().result.objective));
  EXPECT_TRUE(std::isnan(r.trace.front().best_so_far));  // nothing better yet
  ASSERT_TRUE(r.best_row.has_value());
  EXPECT_NE(*r.best_row, 0u);
  EXPECT_FALSE(std::isnan(r.trace[*r.best_row].result.objective));
  for (std::size_t k = 1; k < r.trace.size(); ++k) {
    EXPECT_FALSE(std::isnan(r.trace[k].best_so_far)) << "eval " << r.trace[k].eval;
  }
  EXPECT_EQ(r.best_values, r.trace[*r.best_row].values);
}

// Nelder-Mead gives up (NLOPT_FAILURE) when its first simplex is too small to tell from the
// start: here in the anchor shift's range of 1e-12 m, after it has flown the start and its
// first step in eps_F. The run ends there with what it evaluated, and says why.
TEST(TuningLoop, AnNLoptFailureEndsTheRunWithTheBestSoFar) {
  const std::vector<TunedParameter> params = {parse_parameter_spec("siz.eps_f_m=2:50"),
                                              parse_parameter_spec("siz.anchor_shift_m=4:4.000000000001")};
  CountingEval eval;
  const TuneResult r = tune(bad_start(), params, eval.fn(bowl), with(Algorithm::kNelderMead, 20));
  EXPECT_EQ(r.trace.size(), 2u);
  EXPECT_EQ(eval.calls, 2);
  EXPECT_EQ(r.stop_reason.rfind("NLopt failed: ", 0), 0u) << r.stop_reason;
  EXPECT_GT(r.stop_reason.size(), std::string("NLopt failed: ").size());  // NLopt's message
  EXPECT_FALSE(r.interrupted);
  ASSERT_TRUE(r.best_row.has_value());
  EXPECT_EQ(r.best_values, r.trace[*r.best_row].values);
  EXPECT_EQ(r.best_params.siz.eps_f_m, r.best_values[0]);
}

TEST(TuningLoop, RejectsNoParametersAndNoBudget) {
  CountingEval eval;
  EXPECT_THROW(tune(bad_start(), {}, eval.fn(bowl), with(Algorithm::kBobyqa, 5)), TuningError);
  EXPECT_THROW(tune(bad_start(), eps_and_n_min(), eval.fn(bowl), with(Algorithm::kBobyqa, 0)), TuningError);
  EXPECT_EQ(eval.calls, 0);
}

TEST(TuningAlgorithm, NamesMapBothWays) {
  EXPECT_EQ(algorithm_names(), "bobyqa, cobyla, sbplx, neldermead, crs2");
  for (Algorithm a : {Algorithm::kBobyqa, Algorithm::kCobyla, Algorithm::kSbplx,
                      Algorithm::kNelderMead, Algorithm::kCrs2}) {
    EXPECT_EQ(parse_algorithm(to_string(a)), a);
  }
  EXPECT_FALSE(parse_algorithm("BOBYQA").has_value());
  EXPECT_FALSE(parse_algorithm("lbfgs").has_value());
}

}  // namespace
