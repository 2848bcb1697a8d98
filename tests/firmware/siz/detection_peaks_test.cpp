// The detection peaks and SIZ_F's peak anchor: each run of detections leaves its strongest
// sample; the anchor moves SIZ_F's point to the strongest one near it, then up-flow.
#include "firmware/siz/detection_peaks.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "firmware/siz/siz_params.hpp"

namespace {

using cpt::hal::Vec2;
using cpt::siz::anchor_to_peak;
using cpt::siz::DetectionPeak;
using cpt::siz::DetectionPeaks;

constexpr double kUpflowWest = std::numbers::pi;  // the flow runs toward +x
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

DetectionPeak sample(Vec2 p, double concentration, bool upflow_known = true,
                     double upflow = kUpflowWest) {
  return DetectionPeak{p, concentration, upflow_known, upflow};
}

TEST(DetectionPeaks, EachRunOfDetectionsKeepsOnlyItsStrongestSample) {
  DetectionPeaks<8> peaks;
  peaks.note(true, sample({1, 0}, 2.0));
  peaks.note(true, sample({2, 0}, 5.0));
  peaks.note(true, sample({3, 0}, 3.0));
  peaks.note(false, sample({4, 0}, 0.5));  // the run ends
  peaks.note(true, sample({5, 0}, 4.0));
  EXPECT_EQ(peaks.size(), 2u);
  DetectionPeak p{};
  EXPECT_FALSE(peaks.strongest_within({1, 0}, 0.1, p));  // the run's weaker samples were
  EXPECT_FALSE(peaks.strongest_within({3, 0}, 0.1, p));  // not kept
  ASSERT_TRUE(peaks.strongest_within({2, 0}, 0.1, p));
  EXPECT_EQ(p.concentration, 5.0);
  ASSERT_TRUE(peaks.strongest_within({5, 0}, 0.1, p));
  EXPECT_EQ(p.concentration, 4.0);
}

TEST(DetectionPeaks, LooksOnlyWithinTheRadiusAndPrefersTheOlderOfEqualPeaks) {
  DetectionPeaks<8> peaks;
  peaks.note(true, sample({0, 0}, 3.0));
  peaks.note(false, sample({0, 0}, 0.0));
  peaks.note(true, sample({0, 2}, 3.0));
  peaks.note(false, sample({0, 0}, 0.0));
  peaks.note(true, sample({10, 0}, 9.0));
  DetectionPeak p{};
  ASSERT_TRUE(peaks.strongest_within({0, 1}, 1.0, p));  // both at exactly 1 m: inside
  EXPECT_EQ(p.position_m, (Vec2{0, 0}));                 // the older
  EXPECT_FALSE(peaks.strongest_within({5, 0}, 4.9, p));
}

TEST(DetectionPeaks, TheStrongestOfAllIsTheOlderOfEqualPeaksAndNoneWhenEmpty) {
  DetectionPeaks<8> peaks;
  DetectionPeak p{};
  EXPECT_FALSE(peaks.strongest(p));
  peaks.note(true, sample({0, 0}, 3.0));
  peaks.note(false, sample({0, 0}, 0.0));
  peaks.note(true, sample({5, 0}, 7.0));
  peaks.note(false, sample({0, 0}, 0.0));
  peaks.note(true, sample({9, 0}, 7.0));
  ASSERT_TRUE(peaks.strongest(p));
  EXPECT_EQ(p.position_m, (Vec2{5, 0}));
  EXPECT_EQ(p.concentration, 7.0);
}

TEST(DetectionPeaks, WhenFullTheOldestIsOverwrittenAndCounted) {
  DetectionPeaks<2> peaks;
  for (int i = 0; i < 3; ++i) {
    peaks.note(true, sample({static_cast<double>(10 * i), 0}, 1.0 + i));
    peaks.note(false, sample({0, 0}, 0.0));
  }
  EXPECT_EQ(peaks.size(), 2u);
  EXPECT_EQ(peaks.overwritten(), 1u);
  DetectionPeak p{};
  EXPECT_FALSE(peaks.strongest_within({0, 0}, 1.0, p));  // the first is gone
  EXPECT_TRUE(peaks.strongest_within({20, 0}, 1.0, p));
}

TEST(DetectionPeaks, AfterTheRingWrapsARunStillUpdatesItsOwnSlot) {
  DetectionPeaks<2> peaks;
  for (int i = 0; i < 3; ++i) {
    peaks.note(false, sample({0, 0}, 0.0));
    peaks.note(true, sample({static_cast<double>(10 * i), 0}, 1.0));
  }
  peaks.note(true, sample({25, 0}, 8.0));  // the third run goes on, stronger
  DetectionPeak p{};
  ASSERT_TRUE(peaks.strongest_within({25, 0}, 0.1, p));
  EXPECT_EQ(p.concentration, 8.0);
  ASSERT_TRUE(peaks.strongest_within({10, 0}, 0.1, p));  // the second run's is untouched
  EXPECT_EQ(p.concentration, 1.0);
  EXPECT_FALSE(peaks.strongest_within({20, 0}, 0.1, p));  // replaced by the stronger sample
}

TEST(DetectionPeaks, AnEndedRunIsNotContinued) {
  DetectionPeaks<8> peaks;
  peaks.note(true, sample({0, 0}, 1.0));
  peaks.end_run();  // e.g. a sample without navigation in between
  peaks.note(true, sample({5, 0}, 0.5));
  EXPECT_EQ(peaks.size(), 2u);
}

TEST(PeakAnchor, ANonFinitePointOrRadiusFindsNothing) {
  DetectionPeaks<8> peaks;
  peaks.note(true, sample({0, 0}, 1.0));
  DetectionPeak p{};
  EXPECT_FALSE(peaks.strongest_within({kNaN, 0}, 6.0, p));
  EXPECT_FALSE(peaks.strongest_within({0, 0}, kNaN, p));
}

TEST(DetectionPeaks, NonFiniteSamplesAreCountedNotStoredAndEndTheRun) {
  DetectionPeaks<8> peaks;
  peaks.note(true, sample({0, 0}, 1.0));
  peaks.note(true, sample({1, 0}, kNaN));
  peaks.note(true, sample({kNaN, 0}, 2.0));
  peaks.note(true, sample({1, 0}, 2.0, true, kNaN));
  EXPECT_EQ(peaks.rejected_non_finite(), 3u);
  EXPECT_EQ(peaks.size(), 1u);
  peaks.note(true, sample({5, 0}, 0.5));  // a new run, though weaker: the old one ended
  EXPECT_EQ(peaks.size(), 2u);
  // A sample without a direction needs none.
  peaks.note(false, sample({0, 0}, 0.0));
  peaks.note(true, sample({9, 0}, 1.0, false, kNaN));
  EXPECT_EQ(peaks.rejected_non_finite(), 3u);
  EXPECT_EQ(peaks.size(), 3u);
}

TEST(PeakAnchor, MovesThePointToTheStrongestPeakNearItThenUpFlow) {
  DetectionPeaks<8> peaks;
  peaks.note(true, sample({12, 1}, 4.0));
  peaks.note(false, sample({0, 0}, 0.0));
  peaks.note(true, sample({14, -1}, 7.0));
  peaks.note(false, sample({0, 0}, 0.0));
  peaks.note(true, sample({30, 0}, 99.0));  // stronger, but far from the point
  Vec2 point{13, 0};
  ASSERT_TRUE(anchor_to_peak(peaks, 6.0, 5.0, point));
  EXPECT_NEAR(point.x, 9.0, 1e-12);  // 14 - 5: up-flow is -x
  EXPECT_NEAR(point.y, -1.0, 1e-12);
}

TEST(PeakAnchor, ShiftsAlongTheDirectionRecordedWithThePeak) {
  DetectionPeaks<8> peaks;
  peaks.note(true, sample({0, 0}, 1.0, true, std::numbers::pi / 2));  // up-flow was +y
  Vec2 point{1, 0};
  ASSERT_TRUE(anchor_to_peak(peaks, 2.0, 3.0, point));
  EXPECT_NEAR(point.x, 0.0, 1e-12);
  EXPECT_NEAR(point.y, 3.0, 1e-12);
}

TEST(PeakAnchor, APeakWithoutAFlowDirectionIsTakenAsItIs) {
  DetectionPeaks<8> peaks;
  peaks.note(true, sample({2, 2}, 1.0, false, 0.0));
  Vec2 point{1, 1};
  ASSERT_TRUE(anchor_to_peak(peaks, 2.0, 3.0, point));
  EXPECT_EQ(point, (Vec2{2, 2}));
}

TEST(PeakAnchor, WithNoPeakNearItThePointStays) {
  DetectionPeaks<8> peaks;
  Vec2 point{1, 1};
  EXPECT_FALSE(anchor_to_peak(peaks, 6.0, 5.0, point));  // empty
  peaks.note(true, sample({20, 0}, 1.0));
  EXPECT_FALSE(anchor_to_peak(peaks, 6.0, 5.0, point));
  EXPECT_EQ(point, (Vec2{1, 1}));
}

TEST(PeakAnchor, IsOffByDefaultAndItsParametersAreChecked) {
  cpt::siz::SizParams p;
  EXPECT_EQ(p.anchor_radius_m, 0.0);  // the paper's rule
  EXPECT_EQ(p.validate(), cpt::hal::Status::kOk);
  for (const double bad : {-1.0, kNaN, 1001.0}) {
    cpt::siz::SizParams q;
    q.anchor_radius_m = bad;
    EXPECT_EQ(q.validate(), cpt::hal::Status::kInvalidArgument) << bad;
  }
  for (const double bad : {-1.0, kNaN, 101.0}) {
    cpt::siz::SizParams q;
    q.anchor_shift_m = bad;
    EXPECT_EQ(q.validate(), cpt::hal::Status::kInvalidArgument) << bad;
  }
}

}  // namespace
