// The response compensator: undoes a first-order sensor lag, exactly for a concentration held
// over each sample interval; passes a reading through when it cannot (off, first reading, a
// gap); never returns a negative concentration, nor a non-finite one.
#include "firmware/sensing/response_compensator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace {

using cpt::sensing::ResponseCompensator;

constexpr std::uint64_t kInterval_us = 100'000;  // 10 Hz
constexpr std::uint64_t kMaxGap_us = 1'000'000;
constexpr double kTau_s = 0.5;  // the simulated fluorometer's response time

// A first-order lag with time constant tau_s, fed a concentration held over each interval:
// what the instrument reads at the end of the interval.
double lagged(double previous_reading, double concentration, double dt_s, double tau_s) {
  const double a = std::exp(-dt_s / tau_s);
  return a * previous_reading + (1.0 - a) * concentration;
}

TEST(SensingResponseCompensator, RecoversTheConcentrationBehindALaggedReading) {
  ResponseCompensator c;
  // A filament crossed in one interval: 1e11 for 0.1 s, then clean water.
  const double truth[] = {0.0, 0.0, 1e11, 0.0, 0.0, 3e9, 3e9, 3e9};
  double reading = 0.0;
  std::uint64_t t = 1'000'000;
  for (double concentration : truth) {
    reading = lagged(reading, concentration, 0.1, 0.5);
    const double estimate = c.update(reading, t, kTau_s, kMaxGap_us);
    EXPECT_NEAR(estimate, concentration, 1e-3 * 1e11) << "at t = " << t;
    t += kInterval_us;
  }
}

TEST(SensingResponseCompensator, ALaggedPeakReadsAFifthOfTheFilamentAndTheEstimateAllOfIt) {
  // Why it exists: a 0.5 s lag shows a 0.1 s crossing as under a fifth of its concentration.
  const double reading = lagged(0.0, 1e11, 0.1, 0.5);
  EXPECT_LT(reading, 0.2e11);
  ResponseCompensator c;
  EXPECT_EQ(c.update(0.0, 0, kTau_s, kMaxGap_us), 0.0);
  EXPECT_NEAR(c.update(reading, kInterval_us, kTau_s, kMaxGap_us), 1e11, 1.0);
}

TEST(SensingResponseCompensator, UsesTheActualIntervalBetweenReadings) {
  // A lost sample makes a 0.2 s interval; the estimate uses 0.2 s, not the nominal 0.1 s.
  ResponseCompensator c;
  EXPECT_EQ(c.update(1e9, 0, kTau_s, kMaxGap_us), 1e9);
  const double reading = lagged(1e9, 5e10, 0.2, 0.5);
  EXPECT_NEAR(c.update(reading, 2 * kInterval_us, kTau_s, kMaxGap_us), 5e10, 1.0);
}

TEST(SensingResponseCompensator, OffPassesEveryReadingThrough) {
  ResponseCompensator c;
  EXPECT_EQ(c.update(0.0, 0, 0.0, kMaxGap_us), 0.0);
  EXPECT_EQ(c.update(7e9, kInterval_us, 0.0, kMaxGap_us), 7e9);
  EXPECT_EQ(c.update(2e9, 2 * kInterval_us, 0.0, kMaxGap_us), 2e9);
}

TEST(SensingResponseCompensator, TheFirstReadingAndOneAfterAGapPassThrough) {
  ResponseCompensator c;
  EXPECT_EQ(c.update(4e9, 5'000'000, kTau_s, kMaxGap_us), 4e9);  // nothing before it
  // Exactly the longest gap still compensates; one microsecond more does not: the lag's state
  // over a gap that long is unknown.
  EXPECT_NE(c.update(8e9, 5'000'000 + kMaxGap_us, kTau_s, kMaxGap_us), 8e9);
  EXPECT_EQ(c.update(9e9, 5'000'000 + 2 * kMaxGap_us + 1, kTau_s, kMaxGap_us), 9e9);
}

TEST(SensingResponseCompensator, AReadingAtOrBeforeThePreviousPassesThrough) {
  // The detector only passes newer samples, but the compensator does not divide by zero or
  // wrap an unsigned difference if it is handed one.
  ResponseCompensator c;
  EXPECT_EQ(c.update(4e9, 1'000'000, kTau_s, kMaxGap_us), 4e9);
  EXPECT_EQ(c.update(6e9, 1'000'000, kTau_s, kMaxGap_us), 6e9);
  EXPECT_EQ(c.update(5e9, 900'000, kTau_s, kMaxGap_us), 5e9);
}

TEST(SensingResponseCompensator, AFallFasterThanTheLagIsClampedToZero) {
  // A reading that falls faster than the lag allows (noise, or a model mismatch) would give a
  // negative concentration; the estimate is 0, which the detector accepts as clean water.
  ResponseCompensator c;
  EXPECT_EQ(c.update(1e10, 0, kTau_s, kMaxGap_us), 1e10);
  EXPECT_EQ(c.update(1e9, kInterval_us, kTau_s, kMaxGap_us), 0.0);
}

// 1/(1 - a) is about 100 at 10 s and 10 Hz: a finite reading can overflow the division. The
// estimate stays a finite number above every threshold instead of becoming +inf.
TEST(SensingResponseCompensator, AnEstimateThatOverflowsIsTheLargestFiniteNumber) {
  ResponseCompensator c;
  EXPECT_EQ(c.update(0.0, 0, 10.0, kMaxGap_us), 0.0);
  const double estimate = c.update(1e307, kInterval_us, 10.0, kMaxGap_us);
  EXPECT_TRUE(std::isfinite(estimate));
  EXPECT_EQ(estimate, ResponseCompensator::kMaxEstimate);
  EXPECT_EQ(ResponseCompensator::kMaxEstimate, std::numeric_limits<double>::max());
  // And a fall after it is clamped at 0 as ever, not -inf or NaN.
  EXPECT_EQ(c.update(0.0, 2 * kInterval_us, 10.0, kMaxGap_us), 0.0);
}

TEST(SensingResponseCompensator, ReadingsWithinTheFullScaleNeverComeNearTheClamp) {
  // The largest gain: the slowest response the detector allows and a 1 us interval.
  ResponseCompensator c;
  EXPECT_EQ(c.update(0.0, 0, 10.0, kMaxGap_us), 0.0);
  const double estimate = c.update(1e30, 1, 10.0, kMaxGap_us);  // the largest full scale
  EXPECT_NEAR(estimate, 1e37, 1e31);  // 1e30 / (1 - exp(-1e-7))
}

TEST(SensingResponseCompensator, NoReadingGivesANonFiniteEstimate) {
  // Outside the contract (the detector passes only finite readings), still a number.
  constexpr double kInf = std::numeric_limits<double>::infinity();
  ResponseCompensator c;
  EXPECT_EQ(c.update(kInf, 0, kTau_s, kMaxGap_us), ResponseCompensator::kMaxEstimate);
  EXPECT_EQ(c.update(1e9, kInterval_us, kTau_s, kMaxGap_us), 0.0);  // inf before: -inf
  EXPECT_EQ(c.update(std::nan(""), 2 * kInterval_us, kTau_s, kMaxGap_us), 0.0);
  EXPECT_EQ(c.update(-kInf, 3 * kInterval_us, 0.0, kMaxGap_us), 0.0);
  EXPECT_EQ(c.update(kInf, 4 * kInterval_us, 0.0, kMaxGap_us), ResponseCompensator::kMaxEstimate);
}

TEST(SensingResponseCompensator, ResetForgetsThePreviousReading) {
  ResponseCompensator c;
  EXPECT_EQ(c.update(1e9, 0, kTau_s, kMaxGap_us), 1e9);
  c.reset();
  EXPECT_EQ(c.update(3e9, kInterval_us, kTau_s, kMaxGap_us), 3e9);
}

// A response time other than the fluorometer's and readings a millisecond or two late, as a
// real sample clock gives them: every estimate is the concentration fed to the independent lag
// model, to within a part in 1e9: the compensator uses each reading's own interval.
TEST(SensingResponseCompensator, EveryEstimateOverUnevenIntervalsIsTheConcentrationBehindIt) {
  constexpr double kTau = 0.37;
  ResponseCompensator c;
  std::uint64_t t = 0;
  double reading = 0.0;
  double largest_lag = 0.0;  // how far the readings trail the concentration
  for (int i = 0; i < 200; ++i) {
    const double concentration = 1e9 * (1.0 + std::sin(0.3 * i));
    if (i == 0) {
      reading = concentration;  // settled: the first reading passes through, and is the truth
    } else {
      const std::uint64_t interval_us = kInterval_us + static_cast<std::uint64_t>(i % 3) * 1'000;
      t += interval_us;
      reading = lagged(reading, concentration, static_cast<double>(interval_us) * 1e-6, kTau);
    }
    largest_lag = std::max(largest_lag, std::abs(reading - concentration));
    EXPECT_NEAR(c.update(reading, t, kTau, kMaxGap_us), concentration, 1.0) << "reading " << i;
  }
  // The lag is large, so passing the readings through (or a wrong gain) could not pass.
  EXPECT_GT(largest_lag, 1e8);
}

}  // namespace
