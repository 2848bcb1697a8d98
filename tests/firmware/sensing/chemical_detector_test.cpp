// The binary chemical detector: detection = concentration strictly above the threshold, on
// samples that are new, in order, fresh, flagged valid, finite, not negative and not above the
// instrument's full scale.
#include "firmware/sensing/chemical_detector.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

namespace {

using cpt::hal::ChemicalSample;
using cpt::hal::Status;
using cpt::hal::Vec2;
using cpt::sensing::ChemicalDetector;
using cpt::sensing::ChemicalDetectorParams;
using cpt::sensing::SampleVerdict;

constexpr double kThreshold = 100.0;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

ChemicalSample sample(std::uint64_t t_us, double c, bool valid = true) {
  return ChemicalSample{t_us, c, valid};
}

TEST(SensingChemicalDetector, DefaultsAreValidAndAsDocumented) {
  const ChemicalDetectorParams p;
  EXPECT_EQ(p.validate(), Status::kOk);
  EXPECT_EQ(p.threshold, 100.0);
  EXPECT_EQ(p.max_age_us, 1'000'000u);
  EXPECT_EQ(p.response_time_s, 0.0);  // readings used as they are
  EXPECT_EQ(p.full_scale, 1e30);      // nothing a params key could name is above it
  EXPECT_EQ(p.full_scale, ChemicalDetectorParams::kMaxFullScale);
  EXPECT_EQ(ChemicalDetector{}.params().threshold, 100.0);
  static_assert(std::is_aggregate_v<ChemicalDetectorParams>);
}

TEST(SensingChemicalDetector, ParamsRejectAThresholdThatIsNotFiniteAndPositive) {
  for (double bad : {0.0, -0.0, -1.0, kNaN, kInf, -kInf}) {
    ChemicalDetectorParams p;
    p.threshold = bad;
    EXPECT_EQ(p.validate(), Status::kInvalidArgument) << bad;
  }
  ChemicalDetectorParams tiny;
  tiny.threshold = std::numeric_limits<double>::denorm_min();
  EXPECT_EQ(tiny.validate(), Status::kOk);
}

TEST(SensingChemicalDetector, ParamsRejectAMaxAgeOutsideItsRange) {
  ChemicalDetectorParams p;
  p.max_age_us = ChemicalDetectorParams::kMinMaxAge_us - 1;
  EXPECT_EQ(p.validate(), Status::kInvalidArgument);
  p.max_age_us = ChemicalDetectorParams::kMaxMaxAge_us + 1;
  EXPECT_EQ(p.validate(), Status::kInvalidArgument);
  p.max_age_us = ChemicalDetectorParams::kMinMaxAge_us;
  EXPECT_EQ(p.validate(), Status::kOk);
  p.max_age_us = ChemicalDetectorParams::kMaxMaxAge_us;
  EXPECT_EQ(p.validate(), Status::kOk);
}

TEST(SensingChemicalDetector, ParamsRejectAResponseTimeOutsideItsRange) {
  for (double bad : {-1e-9, -1.0, ChemicalDetectorParams::kMaxResponseTime_s * 1.000001, kNaN,
                     kInf}) {
    ChemicalDetectorParams p;
    p.response_time_s = bad;
    EXPECT_EQ(p.validate(), Status::kInvalidArgument) << bad;
  }
  for (double good : {0.0, 0.5, ChemicalDetectorParams::kMaxResponseTime_s}) {
    ChemicalDetectorParams p;
    p.response_time_s = good;
    EXPECT_EQ(p.validate(), Status::kOk) << good;
  }
}

TEST(SensingChemicalDetector, ParamsRejectAFullScaleNotAboveTheThresholdOrBeyondItsRange) {
  for (double bad : {kThreshold, kThreshold - 1.0, 0.0, -1.0, 1.0000001e30, kNaN, kInf}) {
    ChemicalDetectorParams p;
    p.threshold = kThreshold;
    p.full_scale = bad;
    EXPECT_FALSE(p.full_scale_fits()) << bad;
    EXPECT_EQ(p.validate(), Status::kInvalidArgument) << bad;
  }
  for (double good : {std::nextafter(kThreshold, 1e30), 1e12, 1e30}) {
    ChemicalDetectorParams p;
    p.threshold = kThreshold;
    p.full_scale = good;
    EXPECT_EQ(p.validate(), Status::kOk) << good;
  }
  // A threshold at the top of its range leaves no full scale above it.
  ChemicalDetectorParams top;
  top.threshold = ChemicalDetectorParams::kMaxFullScale;
  EXPECT_EQ(top.validate(), Status::kInvalidArgument);
}

TEST(SensingChemicalDetector, ConfigureKeepsThePreviousParametersOnError) {
  ChemicalDetector d;
  ChemicalDetectorParams good;
  good.threshold = 42.0;
  ASSERT_EQ(d.configure(good), Status::kOk);
  ChemicalDetectorParams bad;
  bad.threshold = kNaN;
  EXPECT_EQ(d.configure(bad), Status::kInvalidArgument);
  EXPECT_EQ(d.params().threshold, 42.0);
}

TEST(SensingChemicalDetector, AboveTheThresholdIsADetection) {
  ChemicalDetector d;
  EXPECT_EQ(d.update(sample(1'000, 150.0), 1'000), SampleVerdict::kAccepted);
  EXPECT_TRUE(d.newest_is_detection());
  EXPECT_TRUE(d.detecting(1'000));
  EXPECT_EQ(d.newest_concentration(), 150.0);
  EXPECT_EQ(d.detections(), 1u);
}

TEST(SensingChemicalDetector, EqualToTheThresholdIsNotADetection) {
  // "Above the threshold" is strict: a concentration equal to it is not a detection; the next
  // representable value above it is.
  ChemicalDetector d;
  ASSERT_EQ(d.update(sample(1'000, kThreshold), 1'000), SampleVerdict::kAccepted);
  EXPECT_FALSE(d.newest_is_detection());
  EXPECT_FALSE(d.has_detection());
  ASSERT_EQ(d.update(sample(2'000, std::nextafter(kThreshold, kInf)), 2'000),
            SampleVerdict::kAccepted);
  EXPECT_TRUE(d.newest_is_detection());
}

TEST(SensingChemicalDetector, BelowTheThresholdAndZeroAreAcceptedAsNoDetection) {
  ChemicalDetector d;
  ASSERT_EQ(d.update(sample(1'000, std::nextafter(kThreshold, 0.0)), 1'000),
            SampleVerdict::kAccepted);
  EXPECT_FALSE(d.newest_is_detection());
  ASSERT_EQ(d.update(sample(2'000, 0.0), 2'000), SampleVerdict::kAccepted);
  EXPECT_FALSE(d.newest_is_detection());
  EXPECT_EQ(d.health().counters().accepted, 2u);
  EXPECT_EQ(d.detections(), 0u);
}

TEST(SensingChemicalDetector, ANoDetectionSampleEndsTheDetectionButKeepsTheLastOne) {
  ChemicalDetector d;
  ASSERT_EQ(d.update(sample(1'000, 500.0), 1'000), SampleVerdict::kAccepted);
  ASSERT_EQ(d.update(sample(2'000, 5.0), 2'000), SampleVerdict::kAccepted);
  EXPECT_FALSE(d.newest_is_detection());
  EXPECT_TRUE(d.has_detection());
  EXPECT_EQ(d.last_detection().time_us, 1'000u);
}

// Feeds a detection, then `bad`; the bad sample must be rejected as `expected` and leave the
// detector exactly as it was (the newest accepted sample is still the detection).
void expect_rejected_and_unused(const ChemicalSample& bad, std::uint64_t now,
                                SampleVerdict expected) {
  ChemicalDetector d;
  ASSERT_EQ(d.update(sample(1'000, 500.0), 1'000), SampleVerdict::kAccepted);
  const std::uint32_t rejected_before = d.health().counters().rejected();
  EXPECT_EQ(d.update(bad, now), expected);
  EXPECT_EQ(d.health().counters().rejected(), rejected_before + 1);
  EXPECT_EQ(d.health().counters().accepted, 1u);
  EXPECT_EQ(d.newest_concentration(), 500.0);
  EXPECT_TRUE(d.newest_is_detection());
  EXPECT_EQ(d.last_detection().time_us, 1'000u);
  EXPECT_EQ(d.detections(), 1u);
}

TEST(SensingChemicalDetector, ASampleFlaggedInvalidIsRejectedAndNotUsed) {
  expect_rejected_and_unused(sample(2'000, 0.0, false), 2'000, SampleVerdict::kRejectedInvalid);
  // Even one that would be a detection.
  ChemicalDetector d;
  EXPECT_EQ(d.update(sample(2'000, 900.0, false), 2'000), SampleVerdict::kRejectedInvalid);
  EXPECT_FALSE(d.has_detection());
  EXPECT_EQ(d.health().counters().rejected_invalid, 1u);
}

TEST(SensingChemicalDetector, NaNAndInfiniteConcentrationsAreRejectedAndNotUsed) {
  expect_rejected_and_unused(sample(2'000, kNaN), 2'000, SampleVerdict::kRejectedNonFinite);
  expect_rejected_and_unused(sample(2'000, kInf), 2'000, SampleVerdict::kRejectedNonFinite);
  expect_rejected_and_unused(sample(2'000, -kInf), 2'000, SampleVerdict::kRejectedNonFinite);
}

TEST(SensingChemicalDetector, ANegativeConcentrationIsRejectedOutOfRangeAndNotUsed) {
  expect_rejected_and_unused(sample(2'000, -1e-12), 2'000, SampleVerdict::kRejectedOutOfRange);
  ChemicalDetector d;
  EXPECT_EQ(d.update(sample(1'000, -0.0), 1'000), SampleVerdict::kAccepted);  // -0 is zero
}

// A reading above the instrument's range is a glitch, not the strongest plume yet: a single
// one used to be a detection, and with the near-source rule a declaration.
TEST(SensingChemicalDetector, AReadingAboveTheFullScaleIsRejectedOutOfRangeAndNotUsed) {
  ChemicalDetectorParams p;
  p.full_scale = 1e12;  // the simulated fluorometer's
  ChemicalDetector d;
  ASSERT_EQ(d.configure(p), Status::kOk);
  EXPECT_EQ(d.update(sample(1'000, 1e30), 1'000), SampleVerdict::kRejectedOutOfRange);
  EXPECT_EQ(d.update(sample(2'000, std::nextafter(1e12, 1e30)), 2'000),
            SampleVerdict::kRejectedOutOfRange);
  EXPECT_FALSE(d.has_detection());
  EXPECT_FALSE(d.newest_is_detection());
  EXPECT_EQ(d.newest_concentration(), 0.0);
  EXPECT_EQ(d.health().counters().rejected_out_of_range, 2u);
  // A saturated instrument reads its full scale: that is a measurement.
  EXPECT_EQ(d.update(sample(3'000, 1e12), 3'000), SampleVerdict::kAccepted);
  EXPECT_TRUE(d.newest_is_detection());
  // By default only what is above every concentration key's range is refused.
  expect_rejected_and_unused(sample(2'000, 1.0000001e30), 2'000,
                             SampleVerdict::kRejectedOutOfRange);
  ChemicalDetector defaults;
  EXPECT_EQ(defaults.update(sample(1'000, 1e30), 1'000), SampleVerdict::kAccepted);
}

// The audit's case: 0, then 1e307 with a 10 s response undone. It was accepted, its estimate
// +inf, and a detection; now the reading is beyond the full scale, and no estimate is
// infinite.
TEST(SensingChemicalDetector, NoReadingGivesAnInfiniteConcentration) {
  ChemicalDetectorParams p;
  p.response_time_s = ChemicalDetectorParams::kMaxResponseTime_s;
  ChemicalDetector d;
  ASSERT_EQ(d.configure(p), Status::kOk);
  ASSERT_EQ(d.update(sample(1'000'000, 0.0), 1'000'000), SampleVerdict::kAccepted);
  EXPECT_EQ(d.update(sample(1'100'000, 1e307), 1'100'000), SampleVerdict::kRejectedOutOfRange);
  EXPECT_FALSE(d.has_detection());
  // The largest reading accepted, a microsecond after a zero: the largest gain there is.
  ASSERT_EQ(d.update(sample(1'200'000, 0.0), 1'200'000), SampleVerdict::kAccepted);
  ASSERT_EQ(d.update(sample(1'200'001, p.full_scale), 1'200'001), SampleVerdict::kAccepted);
  EXPECT_TRUE(std::isfinite(d.newest_concentration()));
  EXPECT_GT(d.newest_concentration(), p.full_scale);  // the lag undone: more than was read
  EXPECT_TRUE(d.newest_is_detection());
}

TEST(SensingChemicalDetector, AStaleSampleIsRejectedAndNotUsed) {
  // Age exactly max_age_us (1 s) is accepted; one microsecond more is stale.
  expect_rejected_and_unused(sample(2'000, 0.0), 2'001 + 1'000'000,
                             SampleVerdict::kRejectedStale);
  ChemicalDetector d;
  EXPECT_EQ(d.update(sample(2'000, 500.0), 2'000 + 1'000'000), SampleVerdict::kAccepted);
}

TEST(SensingChemicalDetector, AnOlderSampleIsRejectedOutOfOrderAndNotUsed) {
  expect_rejected_and_unused(sample(999, 0.0), 2'000, SampleVerdict::kRejectedOutOfOrder);
}

TEST(SensingChemicalDetector, ASampleStampedAfterNowIsRejectedAndNotUsed) {
  expect_rejected_and_unused(sample(3'000, 0.0), 2'000, SampleVerdict::kRejectedFuture);
}

TEST(SensingChemicalDetector, ASampleIsUsedOnceItsRepeatsAreDuplicatesNotErrors) {
  ChemicalDetector d;
  ASSERT_EQ(d.update(sample(1'000, 500.0), 1'000), SampleVerdict::kAccepted);
  for (std::uint64_t now = 1'010; now < 1'100; now += 10) {
    EXPECT_EQ(d.update(sample(1'000, 500.0), now), SampleVerdict::kDuplicate);
  }
  EXPECT_EQ(d.detections(), 1u);  // one detection, however often it is read
  EXPECT_EQ(d.health().counters().duplicates, 9u);
  EXPECT_EQ(d.health().counters().rejected(), 0u);
}

TEST(SensingChemicalDetector, DetectingEndsWhenTheNewestSampleGetsOlderThanMaxAge) {
  // A sensor that falls silent inside the plume must not read as "in the plume" forever.
  ChemicalDetector d;
  ASSERT_EQ(d.update(sample(1'000, 500.0), 1'000), SampleVerdict::kAccepted);
  EXPECT_TRUE(d.detecting(1'000 + 1'000'000));
  EXPECT_FALSE(d.detecting(1'001 + 1'000'000));
  EXPECT_TRUE(d.newest_is_detection());  // what the newest sample said, regardless of age
}

TEST(SensingChemicalDetector, TheLastDetectionKeepsTheCallersPosition) {
  ChemicalDetector d;
  ASSERT_EQ(d.update(sample(1'000, 500.0), 1'000, Vec2{12.5, -3.0}), SampleVerdict::kAccepted);
  EXPECT_EQ(d.last_detection().time_us, 1'000u);
  EXPECT_TRUE(d.last_detection().has_position);
  EXPECT_EQ(d.last_detection().position_m, (Vec2{12.5, -3.0}));
  // A later non-detection does not move it.
  ASSERT_EQ(d.update(sample(2'000, 1.0), 2'000, Vec2{20.0, 0.0}), SampleVerdict::kAccepted);
  EXPECT_EQ(d.last_detection().position_m, (Vec2{12.5, -3.0}));
}

TEST(SensingChemicalDetector, ADetectionWithoutAPositionIsRecordedAsSuch) {
  ChemicalDetector d;
  ASSERT_EQ(d.update(sample(1'000, 500.0), 1'000, Vec2{1.0, 2.0}), SampleVerdict::kAccepted);
  ASSERT_EQ(d.update(sample(2'000, 500.0), 2'000), SampleVerdict::kAccepted);
  EXPECT_EQ(d.last_detection().time_us, 2'000u);
  EXPECT_FALSE(d.last_detection().has_position);
  // The newest detection that had a position is still at hand.
  EXPECT_EQ(d.last_located_detection().time_us, 1'000u);
  EXPECT_EQ(d.last_located_detection().position_m, (Vec2{1.0, 2.0}));
  EXPECT_EQ(d.positions_rejected_non_finite(), 0u);
}

TEST(SensingChemicalDetector, ANonFinitePositionIsCountedAndNeverStored) {
  ChemicalDetector d;
  ASSERT_EQ(d.update(sample(1'000, 500.0), 1'000, Vec2{1.0, 2.0}), SampleVerdict::kAccepted);
  // The chemistry is fine, so the sample is accepted and the detection counts...
  EXPECT_EQ(d.update(sample(2'000, 500.0), 2'000, Vec2{kNaN, 0.0}), SampleVerdict::kAccepted);
  EXPECT_EQ(d.detections(), 2u);
  EXPECT_EQ(d.last_detection().time_us, 2'000u);
  // ... but its position is not.
  EXPECT_FALSE(d.last_detection().has_position);
  EXPECT_EQ(d.last_located_detection().position_m, (Vec2{1.0, 2.0}));
  EXPECT_EQ(d.positions_rejected_non_finite(), 1u);
  EXPECT_EQ(d.update(sample(3'000, 500.0), 3'000, Vec2{0.0, kInf}), SampleVerdict::kAccepted);
  EXPECT_EQ(d.positions_rejected_non_finite(), 2u);
}

TEST(SensingChemicalDetector, TimeSinceTheLastDetection) {
  ChemicalDetector d;
  std::uint64_t since = 77;
  EXPECT_EQ(d.time_since_last_detection_us(5'000, since), Status::kNoData);
  EXPECT_EQ(since, 77u);
  ASSERT_EQ(d.update(sample(1'000, 500.0), 1'000), SampleVerdict::kAccepted);
  ASSERT_EQ(d.update(sample(2'000, 0.0), 2'000), SampleVerdict::kAccepted);
  EXPECT_EQ(d.time_since_last_detection_us(4'500'000, since), Status::kOk);
  EXPECT_EQ(since, 4'499'000u);
  EXPECT_EQ(d.time_since_last_detection_us(1'000, since), Status::kOk);
  EXPECT_EQ(since, 0u);
  // A clock behind the detection is an error, not a huge or negative time.
  since = 77;
  EXPECT_EQ(d.time_since_last_detection_us(999, since), Status::kInvalidArgument);
  EXPECT_EQ(since, 77u);
}

TEST(SensingChemicalDetector, ANewThresholdAppliesFromTheNextSample) {
  ChemicalDetector d;
  ASSERT_EQ(d.update(sample(1'000, 150.0), 1'000), SampleVerdict::kAccepted);
  ChemicalDetectorParams p;
  p.threshold = 200.0;
  ASSERT_EQ(d.configure(p), Status::kOk);
  EXPECT_TRUE(d.newest_is_detection());
  ASSERT_EQ(d.update(sample(2'000, 150.0), 2'000), SampleVerdict::kAccepted);
  EXPECT_FALSE(d.newest_is_detection());
}

TEST(SensingChemicalDetector, ResetForgetsEverythingButTheParameters) {
  ChemicalDetector d;
  ChemicalDetectorParams p;
  p.threshold = 7.0;
  ASSERT_EQ(d.configure(p), Status::kOk);
  ASSERT_EQ(d.update(sample(1'000, 500.0), 1'000, Vec2{1, 1}), SampleVerdict::kAccepted);
  d.reset();
  EXPECT_EQ(d.params().threshold, 7.0);
  EXPECT_FALSE(d.has_detection());
  EXPECT_FALSE(d.newest_is_detection());
  EXPECT_EQ(d.detections(), 0u);
  EXPECT_EQ(d.health().counters().accepted, 0u);
  EXPECT_EQ(d.update(sample(500, 8.0), 500), SampleVerdict::kAccepted);  // no "out of order"
  EXPECT_TRUE(d.newest_is_detection());
}

// A detector with the threshold of 100 that undoes a 0.5 s sensor lag.
ChemicalDetector compensating_detector() {
  ChemicalDetectorParams p;
  p.threshold = kThreshold;
  p.response_time_s = 0.5;
  ChemicalDetector d;
  EXPECT_EQ(d.configure(p), Status::kOk);
  return d;
}

TEST(SensingChemicalDetector, WithAResponseTimeTheThresholdSeesTheCompensatedConcentration) {
  // A 0.5 s lag read at 10 Hz: the compensated estimate is (y_k - a y_{k-1}) / (1 - a), with
  // a = exp(-0.2). A rise from 50 to 80 reads below the threshold of 100 but is a detection.
  ChemicalDetector d = compensating_detector();
  ASSERT_EQ(d.update(sample(1'000'000, 50.0), 1'000'000), SampleVerdict::kAccepted);
  EXPECT_EQ(d.newest_concentration(), 50.0);  // the first reading passes through
  ASSERT_EQ(d.update(sample(1'100'000, 80.0), 1'100'000), SampleVerdict::kAccepted);
  const double a = std::exp(-0.2);
  EXPECT_DOUBLE_EQ(d.newest_concentration(), (80.0 - a * 50.0) / (1.0 - a));
  EXPECT_EQ(d.newest_reading(), 80.0);
  EXPECT_TRUE(d.newest_is_detection());
  EXPECT_EQ(d.detections(), 1u);
}

TEST(SensingChemicalDetector, ARejectedSampleDoesNotEnterTheCompensation) {
  // A dropout between two readings: the estimate spans the 0.2 s from the last accepted one.
  ChemicalDetector d = compensating_detector();
  ASSERT_EQ(d.update(sample(1'000'000, 50.0), 1'000'000), SampleVerdict::kAccepted);
  ASSERT_EQ(d.update(sample(1'100'000, kNaN), 1'100'000), SampleVerdict::kRejectedNonFinite);
  ASSERT_EQ(d.update(sample(1'200'000, 60.0), 1'200'000), SampleVerdict::kAccepted);
  const double a = std::exp(-0.4);
  EXPECT_DOUBLE_EQ(d.newest_concentration(), (60.0 - a * 50.0) / (1.0 - a));
}

TEST(SensingChemicalDetector, ResetStartsTheCompensationAfresh) {
  ChemicalDetector d = compensating_detector();
  ASSERT_EQ(d.update(sample(1'000'000, 50.0), 1'000'000), SampleVerdict::kAccepted);
  d.reset();
  ASSERT_EQ(d.update(sample(1'100'000, 80.0), 1'100'000), SampleVerdict::kAccepted);
  EXPECT_EQ(d.newest_concentration(), 80.0);  // no reading before it in this mission
  ASSERT_EQ(d.update(sample(1'200'000, 80.0), 1'200'000), SampleVerdict::kAccepted);
  EXPECT_DOUBLE_EQ(d.newest_concentration(), 80.0);  // steady: the lag has nothing to undo
}

}  // namespace
