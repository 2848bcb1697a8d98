// hal::seconds_to_us: a duration in seconds as clock microseconds, defined for every double.
#include "hal/clock.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

namespace {

using cpt::hal::seconds_to_us;

TEST(SecondsToUs, ConvertsOrdinaryDurationsExactlyToTheMicrosecond) {
  EXPECT_EQ(seconds_to_us(1.0), 1'000'000u);
  EXPECT_EQ(seconds_to_us(0.25), 250'000u);
  EXPECT_EQ(seconds_to_us(1000.0), 1'000'000'000u);
  static_assert(seconds_to_us(2.0) == 2'000'000u);  // usable in constant expressions
}

TEST(SecondsToUs, NanAndNegativeDurationsAreZeroNotUndefinedBehaviour) {
  EXPECT_EQ(seconds_to_us(0.0), 0u);
  EXPECT_EQ(seconds_to_us(-3.0), 0u);
  EXPECT_EQ(seconds_to_us(std::nan("")), 0u);
  EXPECT_EQ(seconds_to_us(-std::numeric_limits<double>::infinity()), 0u);
}

TEST(SecondsToUs, DurationsPastTheClocksRangeSaturate) {
  const std::uint64_t top = seconds_to_us(std::numeric_limits<double>::infinity());
  EXPECT_GT(top, std::numeric_limits<std::uint64_t>::max() - 4096u);
  EXPECT_EQ(seconds_to_us(1e300), top);
  EXPECT_LT(seconds_to_us(1.8e13), top);  // 1.8e19 us still fits
}

}  // namespace
