// SensorHealth: the gate every sensor sample passes. Each rule of its order, one test each.
#include "firmware/sensing/sensor_health.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

#include "firmware/sensing/counter.hpp"

namespace {

using cpt::sensing::ContentCheck;
using cpt::sensing::SampleVerdict;
using cpt::sensing::SensorCounters;
using cpt::sensing::SensorHealth;

constexpr std::uint64_t kMaxAge = 1'000'000;  // 1 s

SampleVerdict vet_ok(SensorHealth& h, std::uint64_t t, std::uint64_t now) {
  return h.vet(t, now, kMaxAge, ContentCheck::kOk);
}

TEST(SensingSensorHealth, AFreshPlausibleSampleIsAcceptedAndItsTimeRecorded) {
  SensorHealth h;
  EXPECT_FALSE(h.has_accepted());
  EXPECT_EQ(vet_ok(h, 5'000, 6'000), SampleVerdict::kAccepted);
  EXPECT_TRUE(h.has_accepted());
  EXPECT_EQ(h.last_accepted_us(), 5'000u);
  EXPECT_EQ(h.counters().accepted, 1u);
  EXPECT_EQ(h.counters().rejected(), 0u);
}

TEST(SensingSensorHealth, TimeZeroIsAnOrdinaryTimeNotASentinel) {
  SensorHealth h;
  EXPECT_EQ(vet_ok(h, 0, 0), SampleVerdict::kAccepted);
  EXPECT_EQ(vet_ok(h, 0, 10), SampleVerdict::kDuplicate);
}

TEST(SensingSensorHealth, TheSameSampleReadAgainIsADuplicateNotAnError) {
  SensorHealth h;
  ASSERT_EQ(vet_ok(h, 1'000, 1'000), SampleVerdict::kAccepted);
  EXPECT_EQ(vet_ok(h, 1'000, 2'000), SampleVerdict::kDuplicate);
  EXPECT_EQ(vet_ok(h, 1'000, 3'000), SampleVerdict::kDuplicate);
  EXPECT_EQ(h.counters().accepted, 1u);
  EXPECT_EQ(h.counters().duplicates, 2u);
  EXPECT_EQ(h.counters().rejected(), 0u);
}

TEST(SensingSensorHealth, ARejectedSampleReadAgainIsADuplicateNotASecondRejection) {
  // The HAL returns the same sample until a newer one arrives: one bad sample, one count.
  SensorHealth h;
  EXPECT_EQ(h.vet(1'000, 1'000, kMaxAge, ContentCheck::kInvalid), SampleVerdict::kRejectedInvalid);
  EXPECT_EQ(h.vet(1'000, 2'000, kMaxAge, ContentCheck::kInvalid), SampleVerdict::kDuplicate);
  EXPECT_EQ(h.counters().rejected_invalid, 1u);
  EXPECT_EQ(h.counters().duplicates, 1u);
  EXPECT_FALSE(h.has_accepted());
}

TEST(SensingSensorHealth, ASampleOlderThanOneAlreadyExaminedIsRejectedOutOfOrder) {
  SensorHealth h;
  ASSERT_EQ(vet_ok(h, 2'000, 2'000), SampleVerdict::kAccepted);
  EXPECT_EQ(vet_ok(h, 1'999, 3'000), SampleVerdict::kRejectedOutOfOrder);
  EXPECT_EQ(h.counters().rejected_out_of_order, 1u);
  EXPECT_EQ(h.last_accepted_us(), 2'000u);  // not used
  EXPECT_EQ(vet_ok(h, 2'001, 3'000), SampleVerdict::kAccepted);
}

TEST(SensingSensorHealth, OutOfOrderIsJudgedAgainstRejectedSamplesToo) {
  SensorHealth h;
  ASSERT_EQ(h.vet(5'000, 5'000, kMaxAge, ContentCheck::kNonFinite),
            SampleVerdict::kRejectedNonFinite);
  EXPECT_EQ(vet_ok(h, 4'000, 5'000), SampleVerdict::kRejectedOutOfOrder);
}

TEST(SensingSensorHealth, AnAgeEqualToTheLimitIsFreshOneMicrosecondMoreIsStale) {
  SensorHealth h;
  EXPECT_EQ(vet_ok(h, 1'000, 1'000 + kMaxAge), SampleVerdict::kAccepted);
  EXPECT_EQ(vet_ok(h, 2'000, 2'001 + kMaxAge), SampleVerdict::kRejectedStale);
  EXPECT_EQ(h.counters().rejected_stale, 1u);
  EXPECT_EQ(h.last_accepted_us(), 1'000u);
}

TEST(SensingSensorHealth, AStaleSampleReadAgainIsADuplicate) {
  SensorHealth h;
  ASSERT_EQ(vet_ok(h, 0, 5'000'000), SampleVerdict::kRejectedStale);
  EXPECT_EQ(vet_ok(h, 0, 5'100'000), SampleVerdict::kDuplicate);
  EXPECT_EQ(h.counters().rejected_stale, 1u);
}

TEST(SensingSensorHealth, AFutureStampIsRejectedAndDoesNotPoisonTheOrder) {
  SensorHealth h;
  ASSERT_EQ(vet_ok(h, 1'000, 1'000), SampleVerdict::kAccepted);
  // A bogus stamp far ahead: rejected...
  EXPECT_EQ(vet_ok(h, 900'000'000, 2'000), SampleVerdict::kRejectedFuture);
  EXPECT_EQ(h.counters().rejected_future, 1u);
  // ... and the next genuine sample is not judged against it.
  EXPECT_EQ(vet_ok(h, 2'000, 2'000), SampleVerdict::kAccepted);
}

TEST(SensingSensorHealth, TimeRulesComeBeforeContentRules) {
  SensorHealth h;
  // Stale and invalid: counted once, as stale.
  EXPECT_EQ(h.vet(0, 2 * kMaxAge, kMaxAge, ContentCheck::kInvalid), SampleVerdict::kRejectedStale);
  // A duplicate of it with other content is still a duplicate.
  EXPECT_EQ(h.vet(0, 2 * kMaxAge, kMaxAge, ContentCheck::kOk), SampleVerdict::kDuplicate);
  EXPECT_EQ(h.counters().rejected_stale, 1u);
  EXPECT_EQ(h.counters().rejected_invalid, 0u);
}

TEST(SensingSensorHealth, EachContentRejectionIsCountedUnderItsOwnKind) {
  SensorHealth h;
  EXPECT_EQ(h.vet(1, 10, kMaxAge, ContentCheck::kInvalid), SampleVerdict::kRejectedInvalid);
  EXPECT_EQ(h.vet(2, 10, kMaxAge, ContentCheck::kNonFinite), SampleVerdict::kRejectedNonFinite);
  EXPECT_EQ(h.vet(3, 10, kMaxAge, ContentCheck::kOutOfRange), SampleVerdict::kRejectedOutOfRange);
  const SensorCounters& c = h.counters();
  EXPECT_EQ(c.rejected_invalid, 1u);
  EXPECT_EQ(c.rejected_non_finite, 1u);
  EXPECT_EQ(c.rejected_out_of_range, 1u);
  EXPECT_EQ(c.rejected(), 3u);
  EXPECT_EQ(c.accepted, 0u);
  EXPECT_FALSE(h.has_accepted());
}

TEST(SensingSensorHealth, EverySampleIsCountedExactlyOnce) {
  SensorHealth h;
  const ContentCheck contents[] = {ContentCheck::kOk, ContentCheck::kInvalid,
                                   ContentCheck::kNonFinite, ContentCheck::kOutOfRange};
  std::uint32_t examined = 0;
  std::uint64_t now = 10 * kMaxAge;
  std::uint64_t newest = 0;  // the newest stamp handed in so far (not counting future ones)
  for (std::uint32_t i = 0; i < 480; ++i) {
    now += 100'000;
    std::uint64_t t = now;                       // 0, 5: a new sample
    switch (i % 6) {
      case 1: t = newest; break;                 // the same again
      case 2: t = newest - 1; break;             // older
      case 3: t = now + 1; break;                // from the future
      case 4: now += 3 * kMaxAge; t = newest + 1; break;  // new, but 3 s old
      default: break;
    }
    if (t <= now && t > newest) newest = t;
    (void)h.vet(t, now, kMaxAge, contents[(i / 6) % 4]);
    ++examined;
  }
  const SensorCounters& c = h.counters();
  EXPECT_EQ(c.accepted + c.duplicates + c.rejected(), examined);
  // The mix did exercise every kind.
  EXPECT_GT(c.accepted, 0u);
  EXPECT_GT(c.duplicates, 0u);
  EXPECT_GT(c.rejected_invalid, 0u);
  EXPECT_GT(c.rejected_non_finite, 0u);
  EXPECT_GT(c.rejected_out_of_range, 0u);
  EXPECT_GT(c.rejected_stale, 0u);
  EXPECT_GT(c.rejected_out_of_order, 0u);
  EXPECT_GT(c.rejected_future, 0u);
}

TEST(SensingSensorHealth, IsFreshOnlyWithinTheTimeoutAfterTheLastAcceptedSample) {
  SensorHealth h;
  EXPECT_FALSE(h.is_fresh(0, kMaxAge));  // nothing accepted yet
  ASSERT_EQ(vet_ok(h, 10'000, 10'000), SampleVerdict::kAccepted);
  EXPECT_TRUE(h.is_fresh(10'000, 0));
  EXPECT_TRUE(h.is_fresh(10'000 + 500'000, 500'000));   // equal to the timeout: fresh
  EXPECT_FALSE(h.is_fresh(10'000 + 500'001, 500'000));
  EXPECT_FALSE(h.is_fresh(9'999, kMaxAge));  // a clock behind the data is not fresh
  // Rejections do not refresh it.
  ASSERT_EQ(h.vet(20'000, 20'000, kMaxAge, ContentCheck::kInvalid),
            SampleVerdict::kRejectedInvalid);
  EXPECT_EQ(h.last_accepted_us(), 10'000u);
}

TEST(SensingSensorHealth, ResetForgetsTheHistoryAndTheCounters) {
  SensorHealth h;
  ASSERT_EQ(vet_ok(h, 10'000, 10'000), SampleVerdict::kAccepted);
  h.reset();
  EXPECT_FALSE(h.has_accepted());
  EXPECT_EQ(h.counters(), SensorCounters{});
  EXPECT_EQ(vet_ok(h, 5'000, 5'000), SampleVerdict::kAccepted);  // not "out of order"
}

TEST(SensingSensorHealth, CountersSaturateInsteadOfWrapping) {
  std::uint32_t c = std::numeric_limits<std::uint32_t>::max() - 1;
  cpt::sensing::saturating_increment(c);
  cpt::sensing::saturating_increment(c);
  EXPECT_EQ(c, std::numeric_limits<std::uint32_t>::max());
  SensorCounters all;
  all.rejected_invalid = std::numeric_limits<std::uint32_t>::max();
  all.rejected_stale = 5;
  EXPECT_EQ(all.rejected(), std::numeric_limits<std::uint32_t>::max());
}

TEST(SensingSensorHealth, VerdictsHaveStableNames) {
  EXPECT_STREQ(to_string(SampleVerdict::kAccepted), "accepted");
  EXPECT_STREQ(to_string(SampleVerdict::kDuplicate), "duplicate");
  EXPECT_STREQ(to_string(SampleVerdict::kRejectedInvalid), "rejected_invalid");
  EXPECT_STREQ(to_string(SampleVerdict::kRejectedNonFinite), "rejected_non_finite");
  EXPECT_STREQ(to_string(SampleVerdict::kRejectedOutOfRange), "rejected_out_of_range");
  EXPECT_STREQ(to_string(SampleVerdict::kRejectedStale), "rejected_stale");
  EXPECT_STREQ(to_string(SampleVerdict::kRejectedOutOfOrder), "rejected_out_of_order");
  EXPECT_STREQ(to_string(SampleVerdict::kRejectedFuture), "rejected_future");
}

}  // namespace
