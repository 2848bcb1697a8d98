// The flow estimator: flow over ground = bottom velocity - water velocity from believable DVL
// samples, and the up-flow direction from the vector mean of the newest samples.
#include "firmware/sensing/flow_estimator.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string>
#include <type_traits>
#include <vector>

#include "firmware/sensing/angle.hpp"

namespace {

using cpt::hal::DvlSample;
using cpt::hal::Status;
using cpt::hal::Vec2;
using cpt::sensing::FlowEstimate;
using cpt::sensing::FlowEstimateStatus;
using cpt::sensing::FlowEstimator;
using cpt::sensing::FlowEstimatorParams;
using cpt::sensing::kFlowWindowCapacity;
using cpt::sensing::SampleVerdict;

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::uint64_t kPing_us = 400'000;  // 2.5 Hz

// The vehicle moves through the water at this velocity; the DVL sees it plus the flow over
// ground, so the estimator has to subtract to find the flow.
constexpr Vec2 kThroughWater{1.25, -0.5};  // dyadic: exact sums for simple flows

DvlSample ping(std::uint64_t t_us, Vec2 flow) {
  DvlSample s;
  s.time_us = t_us;
  s.water_velocity_mps = kThroughWater;
  s.bottom_velocity_mps = kThroughWater + flow;
  s.bottom_valid = true;
  s.water_valid = true;
  return s;
}

Vec2 polar(double speed, double dir_rad) {
  return {speed * std::cos(dir_rad), speed * std::sin(dir_rad)};
}

// Smallest absolute difference of two angles, in [0, pi].
double angle_error(double a, double b) {
  return std::fabs(cpt::sensing::normalize_angle_rad(a - b));
}

// Feeds flows at kPing_us intervals starting at t0; returns the time of the last one.
std::uint64_t feed(FlowEstimator& f, std::uint64_t t0, std::initializer_list<Vec2> flows) {
  std::uint64_t t = t0;
  for (const Vec2& v : flows) {
    EXPECT_EQ(f.update(ping(t, v), t), SampleVerdict::kAccepted);
    t += kPing_us;
  }
  return t - kPing_us;
}

FlowEstimatorParams window(std::uint16_t samples, std::uint16_t min_samples) {
  FlowEstimatorParams p;
  p.window_samples = samples;
  p.min_samples = min_samples;
  return p;
}

// --- Parameters -----------------------------------------------------------------------------

TEST(SensingFlowEstimator, DefaultsAreValidAndAsDocumented) {
  const FlowEstimatorParams p;
  EXPECT_EQ(p.validate(), Status::kOk);
  EXPECT_EQ(p.max_sample_age_us, 2'000'000u);
  EXPECT_EQ(p.max_flow_speed_mps, 5.0);
  EXPECT_EQ(p.window_samples, 10);
  EXPECT_EQ(p.min_samples, 3);
  EXPECT_EQ(kFlowWindowCapacity, 64u);
  // A plain aggregate, so a scenario loader can fill it field by field.
  static_assert(std::is_aggregate_v<FlowEstimatorParams>);
}

TEST(SensingFlowEstimator, ParamsRejectEveryFieldOutsideItsRange) {
  using P = FlowEstimatorParams;
  struct Bad {
    const char* what;
    void (*spoil)(P&);
  };
  const Bad cases[] = {
      {"sample age too small", [](P& p) { p.max_sample_age_us = P::kMinAge_us - 1; }},
      {"sample age too large", [](P& p) { p.max_sample_age_us = P::kMaxSampleAge_us + 1; }},
      {"max flow zero", [](P& p) { p.max_flow_speed_mps = 0.0; }},
      {"max flow NaN", [](P& p) { p.max_flow_speed_mps = kNaN; }},
      {"max flow too large", [](P& p) { p.max_flow_speed_mps = P::kMaxSpeedLimit_mps * 2; }},
      {"max dvl negative", [](P& p) { p.max_dvl_speed_mps = -1.0; }},
      {"max dvl infinite", [](P& p) { p.max_dvl_speed_mps = kInf; }},
      {"window zero", [](P& p) { p.window_samples = 0; }},
      {"window above capacity",
       [](P& p) { p.window_samples = static_cast<std::uint16_t>(kFlowWindowCapacity + 1); }},
      {"window age too small", [](P& p) { p.window_max_age_us = P::kMinAge_us - 1; }},
      {"window age too large", [](P& p) { p.window_max_age_us = P::kMaxWindowAge_us + 1; }},
      {"min samples zero", [](P& p) { p.min_samples = 0; }},
      {"min samples above window", [](P& p) { p.min_samples = 11; }},
      {"ratio zero", [](P& p) { p.min_resultant_ratio = 0.0; }},
      {"ratio above one", [](P& p) { p.min_resultant_ratio = 1.01; }},
      {"ratio NaN", [](P& p) { p.min_resultant_ratio = kNaN; }},
      {"min mean flow zero", [](P& p) { p.min_mean_flow_mps = 0.0; }},
      {"min mean flow NaN", [](P& p) { p.min_mean_flow_mps = kNaN; }},
      {"min mean flow above max flow", [](P& p) { p.min_mean_flow_mps = 6.0; }},
  };
  for (const Bad& c : cases) {
    P p;
    c.spoil(p);
    EXPECT_EQ(p.validate(), Status::kInvalidArgument) << c.what;
  }
  P edges;
  edges.window_samples = kFlowWindowCapacity;
  edges.min_samples = kFlowWindowCapacity;
  edges.min_resultant_ratio = 1.0;
  edges.min_mean_flow_mps = edges.max_flow_speed_mps;
  EXPECT_EQ(edges.validate(), Status::kOk);
}

TEST(SensingFlowEstimator, ConfigureKeepsThePreviousParametersOnError) {
  FlowEstimator f;
  ASSERT_EQ(f.configure(window(5, 2)), Status::kOk);
  EXPECT_EQ(f.configure(window(5, 9)), Status::kInvalidArgument);
  EXPECT_EQ(f.params().window_samples, 5);
  EXPECT_EQ(f.params().min_samples, 2);
}

// --- One sample -----------------------------------------------------------------------------

TEST(SensingFlowEstimator, TheFlowIsBottomVelocityMinusWaterVelocity) {
  FlowEstimator f;
  DvlSample s;
  s.time_us = 1'000;
  s.bottom_velocity_mps = {2.0, 0.5};  // over ground
  s.water_velocity_mps = {1.5, 0.75};  // through the water
  s.bottom_valid = s.water_valid = true;
  ASSERT_EQ(f.update(s, 1'000), SampleVerdict::kAccepted);
  EXPECT_EQ(f.latest_flow_mps(), (Vec2{0.5, -0.25}));
  EXPECT_EQ(f.stored(), 1u);
}

// Fills the window with three eastward pings, then feeds `bad`: it must be rejected as
// `expected` and change neither the stored samples nor the estimate.
void expect_rejected_and_unused(const DvlSample& bad, std::uint64_t now, SampleVerdict expected) {
  FlowEstimator f;
  const std::uint64_t last = feed(f, 1'000'000, {{1, 0}, {1, 0}, {1, 0}});
  const FlowEstimate before = f.estimate(now);
  ASSERT_TRUE(before.valid);
  const std::uint32_t rejected_before = f.health().counters().rejected();
  EXPECT_EQ(f.update(bad, now), expected);
  EXPECT_EQ(f.health().counters().rejected(), rejected_before + 1);
  EXPECT_EQ(f.stored(), 3u);
  EXPECT_EQ(f.health().last_accepted_us(), last);
  EXPECT_EQ(f.latest_flow_mps(), (Vec2{1, 0}));
  const FlowEstimate after = f.estimate(now);
  EXPECT_EQ(after.samples, before.samples);
  EXPECT_EQ(after.mean_flow_mps, before.mean_flow_mps);
  EXPECT_EQ(after.upflow_rad, before.upflow_rad);
}

constexpr std::uint64_t kNext = 1'000'000 + 3 * kPing_us;  // the ping after the three above

TEST(SensingFlowEstimator, ASampleWithEitherTrackInvalidIsRejectedAndNotUsed) {
  DvlSample s = ping(kNext, {0, 3});
  s.bottom_valid = false;
  expect_rejected_and_unused(s, kNext, SampleVerdict::kRejectedInvalid);
  s = ping(kNext, {0, 3});
  s.water_valid = false;
  expect_rejected_and_unused(s, kNext, SampleVerdict::kRejectedInvalid);
}

TEST(SensingFlowEstimator, ASampleWithANonFiniteComponentIsRejectedAndNotUsed) {
  for (double bad : {kNaN, kInf, -kInf}) {
    DvlSample s = ping(kNext, {0, 3});
    s.bottom_velocity_mps.x = bad;
    expect_rejected_and_unused(s, kNext, SampleVerdict::kRejectedNonFinite);
    s = ping(kNext, {0, 3});
    s.water_velocity_mps.y = bad;
    expect_rejected_and_unused(s, kNext, SampleVerdict::kRejectedNonFinite);
  }
}

TEST(SensingFlowEstimator, AFlowFasterThanTheMaximumIsRejectedOutOfRange) {
  expect_rejected_and_unused(ping(kNext, {3.0, 4.0001}), kNext, SampleVerdict::kRejectedOutOfRange);
  // Exactly the maximum (|(3, 4)| = 5 m/s) is believable.
  FlowEstimator f;
  EXPECT_EQ(f.update(ping(1'000, {3.0, 4.0}), 1'000), SampleVerdict::kAccepted);
}

TEST(SensingFlowEstimator, HugeVelocitiesAreRejectedEvenWhenTheirDifferenceLooksPlausible) {
  DvlSample s = ping(kNext, {0, 0});
  s.bottom_velocity_mps = {1e6 + 1.0, 0.0};
  s.water_velocity_mps = {1e6, 0.0};  // "flow" 1 m/s, out of garbage
  expect_rejected_and_unused(s, kNext, SampleVerdict::kRejectedOutOfRange);
}

TEST(SensingFlowEstimator, AStaleSampleIsRejectedAndNotUsed) {
  // Age exactly 2 s is accepted; one microsecond more is stale.
  expect_rejected_and_unused(ping(kNext, {0, 3}), kNext + 2'000'001, SampleVerdict::kRejectedStale);
  FlowEstimator f;
  EXPECT_EQ(f.update(ping(1'000, {0, 3}), 2'001'000), SampleVerdict::kAccepted);
}

TEST(SensingFlowEstimator, AnOlderSampleIsRejectedOutOfOrderAndNotUsed) {
  expect_rejected_and_unused(ping(1'000'000 + kPing_us, {0, 3}), kNext,
                             SampleVerdict::kRejectedOutOfOrder);
}

TEST(SensingFlowEstimator, ASampleStampedAfterNowIsRejectedAndNotUsed) {
  expect_rejected_and_unused(ping(kNext + 1, {0, 3}), kNext, SampleVerdict::kRejectedFuture);
}

TEST(SensingFlowEstimator, ARepeatedSampleIsADuplicateAndIsStoredOnce) {
  FlowEstimator f;
  ASSERT_EQ(f.configure(window(10, 1)), Status::kOk);
  const DvlSample s = ping(1'000, {0, 1});
  ASSERT_EQ(f.update(s, 1'000), SampleVerdict::kAccepted);
  for (std::uint64_t now = 2'000; now < 10'000; now += 1'000) {
    EXPECT_EQ(f.update(s, now), SampleVerdict::kDuplicate);
  }
  EXPECT_EQ(f.stored(), 1u);
  EXPECT_EQ(f.estimate(10'000).samples, 1);
  EXPECT_EQ(f.health().counters().duplicates, 8u);
  EXPECT_EQ(f.health().counters().rejected(), 0u);
}

// --- The filtered direction -----------------------------------------------------------------

TEST(SensingFlowEstimator, NoDirectionBeforeMinSamplesAndTheShortWindowsAreCounted) {
  FlowEstimator f;  // min_samples 3
  EXPECT_EQ(f.estimate(0).status, FlowEstimateStatus::kTooFewSamples);
  EXPECT_FALSE(f.estimate(0).valid);
  std::uint64_t t = feed(f, 0, {{1, 0}, {1, 0}});
  EXPECT_EQ(f.estimate(t).status, FlowEstimateStatus::kTooFewSamples);
  EXPECT_EQ(f.estimate(t).samples, 2);
  EXPECT_EQ(f.windows_too_few(), 2u);
  t = feed(f, t + kPing_us, {{1, 0}});
  EXPECT_TRUE(f.estimate(t).valid);
  EXPECT_EQ(f.windows_too_few(), 2u);
}

TEST(SensingFlowEstimator, UpflowIsOppositeTheFlowInMinusPiToPi) {
  struct Case {
    double flow_dir;
    double upflow;
  };
  // Flow toward east: the source lies west, up-flow is +pi (never -pi).
  const Case cases[] = {{0.0, kPi}, {kPi / 2, -kPi / 2}, {-kPi / 2, kPi / 2}, {kPi, 0.0},
                        {kPi / 4, -3 * kPi / 4}, {-3 * kPi / 4, kPi / 4}};
  for (const Case& c : cases) {
    FlowEstimator f;
    const Vec2 v = polar(1.0, c.flow_dir);
    const std::uint64_t t = feed(f, 0, {v, v, v});
    const FlowEstimate e = f.estimate(t);
    ASSERT_TRUE(e.valid);
    EXPECT_NEAR(e.upflow_rad, c.upflow, 1e-12) << c.flow_dir;
    EXPECT_NEAR(angle_error(e.flow_direction_rad, c.flow_dir), 0.0, 1e-12);
    EXPECT_GT(e.upflow_rad, -kPi);
    EXPECT_LE(e.upflow_rad, kPi);
  }
  // An exactly eastward flow: up-flow is exactly +pi.
  FlowEstimator f;
  const std::uint64_t t = feed(f, 0, {{1, 0}, {1, 0}, {1, 0}});
  EXPECT_EQ(f.estimate(t).upflow_rad, kPi);
  EXPECT_EQ(f.estimate(t).flow_direction_rad, 0.0);
}

TEST(SensingFlowEstimator, TheMeanIsCircularAcrossThePlusMinusPiWrap) {
  // Flows toward 179 deg and -179 deg: both nearly west, so the mean flow is toward 180 deg
  // and up-flow is 0 deg (east). The arithmetic mean of the angles would say flow 0 deg.
  FlowEstimator f;
  const Vec2 a = polar(1.0, 179 * kDeg);
  const Vec2 b = polar(1.0, -179 * kDeg);
  const std::uint64_t t = feed(f, 0, {a, b, a, b});
  const FlowEstimate e = f.estimate(t);
  ASSERT_TRUE(e.valid);
  EXPECT_NEAR(angle_error(e.flow_direction_rad, kPi), 0.0, 1e-12);
  EXPECT_NEAR(e.upflow_rad, 0.0, 1e-12);
  EXPECT_NEAR(e.mean_speed_mps, 1.0, 1e-12);
  EXPECT_NEAR(e.resultant_ratio, std::cos(1 * kDeg), 1e-12);
}

TEST(SensingFlowEstimator, UpflowIsCircularAcrossThePlusMinusPiWrapToo) {
  // Flows toward +2 deg and -2 deg: up-flow near 180 deg, reported as close to +pi.
  FlowEstimator f;
  const Vec2 a = polar(1.0, 2 * kDeg);
  const Vec2 b = polar(1.0, -2 * kDeg);
  const std::uint64_t t = feed(f, 0, {a, b, a, b, a, b});
  const FlowEstimate e = f.estimate(t);
  ASSERT_TRUE(e.valid);
  EXPECT_NEAR(angle_error(e.upflow_rad, kPi), 0.0, 1e-12);
  EXPECT_NEAR(e.flow_direction_rad, 0.0, 1e-12);
}

TEST(SensingFlowEstimator, TheVectorMeanWeightsEachDirectionBySpeed) {
  // The chosen estimator: a fast eastward ping and a slow northward one average to the
  // direction of their vector sum (5.7 deg), not to the 45 deg a unit-vector mean would give.
  FlowEstimator f;
  ASSERT_EQ(f.configure(window(2, 2)), Status::kOk);
  const std::uint64_t t = feed(f, 0, {{1.0, 0.0}, {0.0, 0.1}});
  const FlowEstimate e = f.estimate(t);
  ASSERT_TRUE(e.valid);
  EXPECT_NEAR(e.flow_direction_rad, std::atan2(0.1, 1.0), 1e-12);
  EXPECT_NEAR(e.mean_speed_mps, 0.55, 1e-12);
  EXPECT_NEAR(e.mean_flow_mps.x, 0.5, 1e-15);
  EXPECT_NEAR(e.mean_flow_mps.y, 0.05, 1e-15);
}

TEST(SensingFlowEstimator, TheWindowSlidesOverTheNewestSamples) {
  FlowEstimator f;
  ASSERT_EQ(f.configure(window(3, 3)), Status::kOk);
  std::uint64_t t = feed(f, 0, {{1, 0}, {1, 0}, {1, 0}});
  EXPECT_NEAR(f.estimate(t).flow_direction_rad, 0.0, 1e-15);
  // Three northward pings push the eastward ones out one at a time.
  t = feed(f, t + kPing_us, {{0, 1}});
  EXPECT_NEAR(f.estimate(t).flow_direction_rad, std::atan2(1.0, 2.0), 1e-12);
  t = feed(f, t + kPing_us, {{0, 1}});
  EXPECT_NEAR(f.estimate(t).flow_direction_rad, std::atan2(2.0, 1.0), 1e-12);
  t = feed(f, t + kPing_us, {{0, 1}});
  EXPECT_EQ(f.estimate(t).flow_direction_rad, kPi / 2);
  EXPECT_EQ(f.estimate(t).samples, 3);
}

TEST(SensingFlowEstimator, AtMostTheCapacityIsKeptAndUsed) {
  FlowEstimator f;
  FlowEstimatorParams p = window(static_cast<std::uint16_t>(kFlowWindowCapacity), 3);
  p.window_max_age_us = FlowEstimatorParams::kMaxWindowAge_us;
  ASSERT_EQ(f.configure(p), Status::kOk);
  std::uint64_t t = 0;
  for (int i = 0; i < 100; ++i, t += kPing_us) {
    // 36 westward pings, then 64 eastward ones: only the eastward ones remain.
    ASSERT_EQ(f.update(ping(t, i < 36 ? Vec2{-1, 0} : Vec2{1, 0}), t), SampleVerdict::kAccepted);
  }
  t -= kPing_us;
  EXPECT_EQ(f.stored(), kFlowWindowCapacity);
  const FlowEstimate e = f.estimate(t);
  EXPECT_EQ(e.samples, kFlowWindowCapacity);
  EXPECT_EQ(e.mean_flow_mps, (Vec2{1, 0}));
}

TEST(SensingFlowEstimator, AShorterWindowAppliesAtOnce) {
  FlowEstimator f;
  const std::uint64_t t = feed(f, 0, {{-1, 0}, {-1, 0}, {-1, 0}, {0, 1}, {0, 1}, {0, 1}});
  EXPECT_EQ(f.estimate(t).samples, 6);
  ASSERT_EQ(f.configure(window(3, 3)), Status::kOk);
  EXPECT_EQ(f.estimate(t).samples, 3);
  EXPECT_EQ(f.estimate(t).flow_direction_rad, kPi / 2);
}

TEST(SensingFlowEstimator, SamplesOlderThanTheWindowAgeLeaveTheWindow) {
  // A DVL that falls silent must not keep an old direction alive.
  FlowEstimator f;  // window_max_age 8 s
  const std::uint64_t t = feed(f, 0, {{1, 0}, {1, 0}, {1, 0}});  // last at 0.8 s
  EXPECT_TRUE(f.estimate(t + 8'000'000 - 2 * kPing_us).valid);   // the oldest is exactly 8 s
  const FlowEstimate later = f.estimate(t + 8'000'000 - 2 * kPing_us + 1);
  EXPECT_FALSE(later.valid);
  EXPECT_EQ(later.status, FlowEstimateStatus::kTooFewSamples);
  EXPECT_EQ(later.samples, 2);
  EXPECT_EQ(f.estimate(t + 8'000'001).samples, 0);
}

TEST(SensingFlowEstimator, AnEstimateForAnEarlierTimeSeesOnlyWhatWasKnownThen) {
  FlowEstimator f;
  ASSERT_EQ(f.configure(window(10, 1)), Status::kOk);
  const std::uint64_t t = feed(f, 0, {{1, 0}, {0, 1}});
  EXPECT_EQ(f.estimate(t - 1).samples, 1);
  EXPECT_EQ(f.estimate(t - 1).flow_direction_rad, 0.0);
  EXPECT_EQ(f.estimate(t).samples, 2);
}

TEST(SensingFlowEstimator, FlowsThatCancelGiveNoDirectionAndAreCounted) {
  FlowEstimator f;
  ASSERT_EQ(f.configure(window(4, 4)), Status::kOk);
  const std::uint64_t t = feed(f, 0, {{1, 0}, {-1, 0}, {1, 0}, {-1, 0}});
  const FlowEstimate e = f.estimate(t);
  EXPECT_FALSE(e.valid);
  EXPECT_EQ(e.status, FlowEstimateStatus::kCancelled);
  EXPECT_EQ(e.resultant_ratio, 0.0);
  EXPECT_EQ(e.mean_speed_mps, 1.0);  // the water moves; it just has no mean direction
  EXPECT_EQ(e.upflow_rad, 0.0);      // left at zero, never atan2(0, 0) dressed up as valid
  EXPECT_EQ(f.windows_cancelled(), 1u);
  EXPECT_EQ(f.windows_too_few(), 3u);
}

TEST(SensingFlowEstimator, NearlyCancellingFlowsBelowTheMinimumRatioGiveNoDirection) {
  FlowEstimator f;
  FlowEstimatorParams p = window(2, 2);
  p.min_resultant_ratio = 0.25;
  ASSERT_EQ(f.configure(p), Status::kOk);
  // Ratio (1.0 - 0.6) / 1.6 = 0.25: just enough.
  std::uint64_t t = feed(f, 0, {{1.0, 0}, {-0.6, 0}});
  EXPECT_TRUE(f.estimate(t).valid);
  // Ratio (1.0 - 0.61) / 1.61 = 0.242: not.
  t = feed(f, t + kPing_us, {{1.0, 0}, {-0.61, 0}});
  EXPECT_EQ(f.estimate(t).status, FlowEstimateStatus::kCancelled);
}

TEST(SensingFlowEstimator, SlackWaterHasNoDirection) {
  FlowEstimator f;
  std::uint64_t t = feed(f, 0, {{0, 0}, {0, 0}, {0, 0}});
  EXPECT_EQ(f.estimate(t).status, FlowEstimateStatus::kTooSlow);
  EXPECT_EQ(f.estimate(t).resultant_ratio, 0.0);
  EXPECT_EQ(f.windows_too_slow(), 1u);
  // Parallel but slower than min_mean_flow_mps (0.02 m/s): DVL noise, not a current.
  FlowEstimator g;
  t = feed(g, 0, {{0.01, 0}, {0.01, 0}, {0.01, 0}});
  EXPECT_EQ(g.estimate(t).status, FlowEstimateStatus::kTooSlow);
  EXPECT_NEAR(g.estimate(t).resultant_ratio, 1.0, 1e-15);
}

TEST(SensingFlowEstimator, MeanSpeedIsTheMeanOfTheSampleSpeeds) {
  FlowEstimator f;
  const std::uint64_t t = feed(f, 0, {{0.3, 0.4}, {0, 1.0}, {-1.5, 0}});
  const FlowEstimate e = f.estimate(t);
  EXPECT_NEAR(e.mean_speed_mps, (0.5 + 1.0 + 1.5) / 3, 1e-15);
  EXPECT_NEAR(e.mean_flow_mps.x, -1.2 / 3, 1e-15);
  EXPECT_NEAR(e.mean_flow_mps.y, 1.4 / 3, 1e-15);
}

// A fixed pseudo-random sequence (SplitMix64) and Box-Muller normals: written here so that
// the sequence does not depend on the standard library's distributions.
class TestNoise {
 public:
  explicit TestNoise(std::uint64_t seed) : state_(seed) {}
  double uniform() {  // (0, 1)
    state_ += 0x9E3779B97F4A7C15ull;
    std::uint64_t z = state_;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return (static_cast<double>(z >> 11) + 0.5) * 0x1.0p-53;
  }
  double normal() {
    const double r = std::sqrt(-2.0 * std::log(uniform()));
    return r * std::cos(2.0 * kPi * uniform());
  }

 private:
  std::uint64_t state_;
};

TEST(SensingFlowEstimator, AveragingTheWindowShrinksTheDirectionNoiseBySqrtN) {
  // True flow 1 m/s toward 30 deg; every ping's flow carries white noise of 0.3 m/s per
  // component, so one ping's direction is off by about 0.3 rad (17 deg) RMS. The mean of a
  // 10-ping window is off by about 0.3 / sqrt(10) = 0.095 rad (5.4 deg) RMS. Over 300
  // independent windows the RMS error must be within 25 % of that, and far below a single
  // ping's.
  constexpr double kTrueDir = 30 * kDeg;
  constexpr double kSigma = 0.3;
  constexpr int kWindow = 10;
  constexpr int kWindows = 300;
  const double expected_rms = kSigma / std::sqrt(static_cast<double>(kWindow));

  FlowEstimator f;
  ASSERT_EQ(f.configure(window(kWindow, kWindow)), Status::kOk);
  TestNoise noise(20260101);
  double sum_sq_window = 0.0;
  double sum_sq_single = 0.0;
  double worst = 0.0;
  std::uint64_t t = 0;
  for (int w = 0; w < kWindows; ++w) {
    for (int k = 0; k < kWindow; ++k, t += kPing_us) {
      const Vec2 error{kSigma * noise.normal(), kSigma * noise.normal()};  // x, then y
      const Vec2 flow = polar(1.0, kTrueDir) + error;
      ASSERT_EQ(f.update(ping(t, flow), t), SampleVerdict::kAccepted);
      const double e1 = angle_error(std::atan2(flow.y, flow.x), kTrueDir);
      sum_sq_single += e1 * e1;
    }
    const FlowEstimate e = f.estimate(t - kPing_us);  // the window holds exactly these 10
    ASSERT_TRUE(e.valid);
    ASSERT_EQ(e.samples, kWindow);
    const double err = angle_error(e.flow_direction_rad, kTrueDir);
    sum_sq_window += err * err;
    worst = std::fmax(worst, err);
    EXPECT_NEAR(angle_error(e.upflow_rad, kTrueDir + kPi), err, 1e-12);
  }
  const double rms_window = std::sqrt(sum_sq_window / kWindows);
  const double rms_single = std::sqrt(sum_sq_single / (kWindows * kWindow));
  RecordProperty("rms_window_deg", std::to_string(rms_window / kDeg));
  RecordProperty("rms_single_deg", std::to_string(rms_single / kDeg));
  RecordProperty("worst_window_deg", std::to_string(worst / kDeg));
  EXPECT_NEAR(rms_window, expected_rms, 0.25 * expected_rms);
  EXPECT_LT(rms_window, rms_single / 2.5);  // sqrt(10) = 3.16 in theory
  EXPECT_LT(worst, 4.5 * expected_rms);     // no window is wildly off
}

// Everything an estimate holds, as bits: equal doubles with different bits (0.0 and -0.0)
// count as different here.
std::vector<std::uint64_t> bits_of(const FlowEstimate& e) {
  return {static_cast<std::uint64_t>(e.status),
          static_cast<std::uint64_t>(e.valid),
          std::bit_cast<std::uint64_t>(e.flow_direction_rad),
          std::bit_cast<std::uint64_t>(e.upflow_rad),
          std::bit_cast<std::uint64_t>(e.mean_flow_mps.x),
          std::bit_cast<std::uint64_t>(e.mean_flow_mps.y),
          std::bit_cast<std::uint64_t>(e.mean_speed_mps),
          std::bit_cast<std::uint64_t>(e.resultant_ratio),
          e.samples};
}

// Ping i of a noisy sequence with dropouts, repeats and bad values. The noise draws are
// sequenced explicitly (the operands of + are not), so the sequence is the same everywhere.
struct ScriptedPing {
  DvlSample sample;
  std::uint64_t now_us;
};
ScriptedPing scripted_ping(TestNoise& noise, int i) {
  const std::uint64_t t = static_cast<std::uint64_t>(i + 1) * kPing_us;
  const double dir = 1.0 + 0.5 * noise.normal();
  const double gust = 0.1 * noise.normal();
  DvlSample s = ping(t, polar(0.8, dir) + Vec2{gust, 0.0});
  if (i % 17 == 0) s.water_valid = false;
  if (i % 23 == 0) s.bottom_velocity_mps.y = kNaN;
  if (i % 29 == 0) s.time_us = t - kPing_us;            // a repeat, or older
  const std::uint64_t now = t + (i % 31 == 0 ? 3'000'000 : 0);  // a late poll: stale
  return {s, now};
}

TEST(SensingFlowEstimator, TheSameInputsGiveTheSameOutputsBitForBit) {
  constexpr int kPings = 2000;
  FlowEstimator a;
  FlowEstimator b;
  TestNoise noise_a(7);
  TestNoise noise_b(7);
  std::uint64_t now = 0;
  for (int i = 0; i < kPings; ++i) {
    const ScriptedPing pa = scripted_ping(noise_a, i);
    const ScriptedPing pb = scripted_ping(noise_b, i);
    now = pa.now_us;
    ASSERT_EQ(a.update(pa.sample, pa.now_us), b.update(pb.sample, pb.now_us)) << i;
    ASSERT_EQ(bits_of(a.estimate(now)), bits_of(b.estimate(now))) << i;
  }
  EXPECT_EQ(a.health().counters(), b.health().counters());
  EXPECT_EQ(a.windows_too_few(), b.windows_too_few());
  EXPECT_EQ(a.windows_cancelled(), b.windows_cancelled());
  EXPECT_EQ(a.windows_too_slow(), b.windows_too_slow());
  // The script did exercise the rejections.
  EXPECT_GT(a.health().counters().accepted, 1000u);
  EXPECT_GT(a.health().counters().rejected_invalid, 0u);
  EXPECT_GT(a.health().counters().rejected_non_finite, 0u);
  EXPECT_GT(a.health().counters().rejected_stale, 0u);
  EXPECT_GT(a.health().counters().rejected_out_of_order + a.health().counters().duplicates, 0u);

  // A replay on a reset estimator ends in the same state.
  a.reset();
  TestNoise noise_c(7);
  for (int i = 0; i < kPings; ++i) {
    const ScriptedPing p = scripted_ping(noise_c, i);
    (void)a.update(p.sample, p.now_us);
  }
  EXPECT_EQ(bits_of(a.estimate(now)), bits_of(b.estimate(now)));
  EXPECT_EQ(a.health().counters(), b.health().counters());
}

TEST(SensingFlowEstimator, ResetForgetsEverythingButTheParameters) {
  FlowEstimator f;
  ASSERT_EQ(f.configure(window(4, 2)), Status::kOk);
  (void)feed(f, 1'000'000, {{1, 0}, {1, 0}});
  f.reset();
  EXPECT_EQ(f.params().window_samples, 4);
  EXPECT_EQ(f.stored(), 0u);
  EXPECT_EQ(f.estimate(2'000'000).samples, 0);
  EXPECT_FALSE(f.health().has_accepted());
  EXPECT_EQ(f.windows_too_few(), 0u);
  EXPECT_EQ(f.update(ping(0, {1, 0}), 0), SampleVerdict::kAccepted);  // no "out of order"
}

TEST(SensingFlowEstimator, StatusesHaveStableNames) {
  EXPECT_STREQ(to_string(FlowEstimateStatus::kValid), "valid");
  EXPECT_STREQ(to_string(FlowEstimateStatus::kTooFewSamples), "too_few_samples");
  EXPECT_STREQ(to_string(FlowEstimateStatus::kCancelled), "cancelled");
  EXPECT_STREQ(to_string(FlowEstimateStatus::kTooSlow), "too_slow");
}

// --- Angles ---------------------------------------------------------------------------------

TEST(SensingAngle, NormalisationMapsOntoMinusPiExclusiveToPiInclusive) {
  using cpt::sensing::normalize_angle_rad;
  EXPECT_EQ(normalize_angle_rad(0.0), 0.0);
  EXPECT_EQ(normalize_angle_rad(kPi), kPi);
  EXPECT_EQ(normalize_angle_rad(-kPi), kPi);  // the same direction, one representation
  EXPECT_EQ(normalize_angle_rad(3 * kPi), kPi);
  EXPECT_EQ(normalize_angle_rad(-3 * kPi), kPi);
  EXPECT_NEAR(normalize_angle_rad(-kPi / 2 - 4 * kPi), -kPi / 2, 1e-15);
  EXPECT_EQ(normalize_angle_rad(0.25), 0.25);  // inside (-pi, pi]: unchanged, bit for bit
  EXPECT_NEAR(normalize_angle_rad(2 * kPi + 0.5), 0.5, 1e-15);
  EXPECT_NEAR(normalize_angle_rad(-2 * kPi - 0.5), -0.5, 1e-15);
  EXPECT_NEAR(normalize_angle_rad(181 * kDeg), -179 * kDeg, 1e-15);
  EXPECT_TRUE(std::isnan(normalize_angle_rad(kNaN)));
}

TEST(SensingAngle, DirectionOfAWestwardVectorIsPlusPiWhateverTheSignOfZero) {
  using cpt::sensing::direction_rad;
  EXPECT_EQ(direction_rad(-1.0, 0.0), kPi);
  EXPECT_EQ(direction_rad(-1.0, -0.0), kPi);      // atan2 alone says -pi
  EXPECT_EQ(direction_rad(-1.0, -1e-300), kPi);   // rounds to -pi in atan2
  EXPECT_EQ(direction_rad(0.0, 1.0), kPi / 2);
}

}  // namespace
