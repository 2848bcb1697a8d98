// Specification of LcdpQueue: recording order, sequence numbers, the full-queue policy
// (overwrite the oldest, counted) and the rejection of non-finite input.
#include "firmware/siz/lcdp_queue.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using cpt::hal::Vec2;
using cpt::siz::LcdpQueue;
using cpt::siz::PushResult;

TEST(LcdpQueue, KeepsRecordingOrderAndAssignsSequences) {
  LcdpQueue<4> q;
  EXPECT_TRUE(q.empty());
  EXPECT_EQ(q.push({1, 2}, 10, 0.5), PushResult::kStored);
  EXPECT_EQ(q.push({3, 4}, 20, 0.6), PushResult::kStored);
  ASSERT_EQ(q.size(), 2u);
  EXPECT_EQ(q.at(0).position_m, (Vec2{1, 2}));
  EXPECT_EQ(q.at(0).time_us, 10u);
  EXPECT_EQ(q.at(0).sequence, 0u);
  EXPECT_DOUBLE_EQ(q.at(1).upflow_rad, 0.6);
  EXPECT_EQ(q.at(1).sequence, 1u);
}

TEST(LcdpQueue, AFullQueueOverwritesTheOldestAndCountsIt) {
  LcdpQueue<3> q;
  for (int i = 0; i < 3; ++i) EXPECT_EQ(q.push({double(i), 0}, 0, 0), PushResult::kStored);
  EXPECT_TRUE(q.full());
  EXPECT_EQ(q.push({3, 0}, 0, 0), PushResult::kStoredOverwroteOldest);
  EXPECT_EQ(q.push({4, 0}, 0, 0), PushResult::kStoredOverwroteOldest);
  EXPECT_EQ(q.size(), 3u);
  EXPECT_EQ(q.overwritten(), 2u);
  EXPECT_EQ(q.recorded(), 5u);
  EXPECT_EQ(q.at(0).position_m.x, 2.0);  // 0 and 1 are gone
  EXPECT_EQ(q.at(2).position_m.x, 4.0);
  EXPECT_EQ(q.at(2).sequence, 4u);
}

TEST(LcdpQueue, RejectsNonFiniteInputAndCountsIt) {
  LcdpQueue<3> q;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(q.push({nan, 0}, 0, 0), PushResult::kRejectedNonFinite);
  EXPECT_EQ(q.push({0, inf}, 0, 0), PushResult::kRejectedNonFinite);
  EXPECT_EQ(q.push({0, 0}, 0, nan), PushResult::kRejectedNonFinite);
  EXPECT_EQ(q.size(), 0u);
  EXPECT_EQ(q.rejected_non_finite(), 3u);
  EXPECT_EQ(q.recorded(), 0u);  // rejected input consumes no sequence number
}

TEST(LcdpQueue, OutOfRangeIndexIsClampedInsideTheRing) {
  LcdpQueue<3> q;
  (void)q.push({7, 0}, 0, 0);
  EXPECT_EQ(q.at(99).position_m.x, 7.0);
}

TEST(LcdpQueue, MeanUpFlowIsTheCircularMeanOfTheRecordedDirections) {
  constexpr double kPi = 3.14159265358979323846;
  LcdpQueue<4> q;
  double mean = 42.0;
  EXPECT_EQ(q.mean_upflow_rad(mean), cpt::hal::Status::kNoData);  // nothing recorded
  EXPECT_DOUBLE_EQ(mean, 42.0);
  // Either side of the -pi/pi seam: the mean is pi, not the arithmetic 0.
  (void)q.push({0, 0}, 1, kPi - 0.2);
  (void)q.push({0, 0}, 2, -kPi + 0.2);
  ASSERT_EQ(q.mean_upflow_rad(mean), cpt::hal::Status::kOk);
  EXPECT_NEAR(std::abs(mean), kPi, 1e-12);
  // Only the held LCDPs count: once these two are overwritten the mean is 0.5.
  for (int i = 0; i < 4; ++i) (void)q.push({0, 0}, 3 + i, 0.5);
  ASSERT_EQ(q.mean_upflow_rad(mean), cpt::hal::Status::kOk);
  EXPECT_NEAR(mean, 0.5, 1e-12);
}

TEST(LcdpQueue, AMeanUpFlowDueWestIsPlusPiNeverMinusPi) {
  // atan2 returns -pi for a vector due west with a hair of negative y (here sin(-pi)); the
  // same direction must have one representation, +pi, like every other angle in the core.
  LcdpQueue<2> q;
  (void)q.push({0, 0}, 1, -3.14159265358979323846);
  double mean = 0.0;
  ASSERT_EQ(q.mean_upflow_rad(mean), cpt::hal::Status::kOk);
  EXPECT_DOUBLE_EQ(mean, 3.14159265358979323846);
}

TEST(LcdpQueue, OpposedDirectionsHaveNoMeanUpFlow) {
  LcdpQueue<4> q;
  (void)q.push({0, 0}, 1, 0.0);
  (void)q.push({0, 0}, 2, 3.14159265358979323846);
  double mean = 42.0;
  EXPECT_EQ(q.mean_upflow_rad(mean), cpt::hal::Status::kNoData);
  EXPECT_DOUBLE_EQ(mean, 42.0);
}

TEST(LcdpQueue, ClearStartsANewMission) {
  LcdpQueue<2> q;
  (void)q.push({1, 1}, 0, 0);
  (void)q.push({2, 2}, 0, 0);
  (void)q.push({3, 3}, 0, 0);
  q.clear();
  EXPECT_TRUE(q.empty());
  EXPECT_EQ(q.overwritten(), 0u);
  EXPECT_EQ(q.push({5, 5}, 0, 0), PushResult::kStored);
  EXPECT_EQ(q.at(0).sequence, 0u);
}

}  // namespace
