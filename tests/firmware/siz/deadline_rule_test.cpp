// The deadline rule: just before T_max, a mission that has declared nothing reports SIZ_F's
// point from however few LCDPs it holds, else its strongest detection moved up-flow, else
// nothing.
#include "firmware/siz/deadline_rule.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <numbers>

namespace {

using cpt::hal::Status;
using cpt::hal::Vec2;
using cpt::siz::DeadlineBasis;
using cpt::siz::DeadlineEstimate;
using cpt::siz::DeadlineParams;
using cpt::siz::DetectionPeak;
using cpt::siz::DetectionPeaks;
using cpt::siz::LcdpQueue;
using cpt::siz::SizF;
using cpt::siz::SizOutcome;
using cpt::siz::SizParams;

constexpr double kUpflowWest = std::numbers::pi;  // the flow runs toward +x
constexpr double kFlowEast = 0.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// SIZ_F as the paper scenario runs it: 5 of 6 LCDPs within 25 m, holding while the front
// advances; no endpoint shift or cross-flow mean, so the declared point is an LCDP.
SizParams mission_siz() {
  SizParams p;
  p.eps_f_m = 25.0;
  p.n_ini = 6;
  p.n_min = 5;
  p.hold_while_front_advances = true;
  return p;
}

struct DeadlineRuleTest : ::testing::Test {
  DeadlineParams deadline{10.0, 0.0};
  SizF<16> siz;
  LcdpQueue<16> lcdps;
  DetectionPeaks<8> peaks;

  void SetUp() override { ASSERT_EQ(siz.configure(mission_siz()), Status::kOk); }

  void lcdp(Vec2 p) {
    ASSERT_EQ(lcdps.push(p, 0, kUpflowWest), cpt::siz::PushResult::kStored);
  }
  DeadlineEstimate estimate(double flow_dir_rad = kFlowEast) {
    return cpt::siz::deadline_estimate(deadline, siz, lcdps, peaks, flow_dir_rad);
  }
  void contact(Vec2 p, double concentration) {
    peaks.note(true, DetectionPeak{p, concentration, true, kUpflowWest});
    peaks.note(false, DetectionPeak{p, 0.0, true, kUpflowWest});  // the contact ends
  }
};

TEST(DeadlineParams, AreOffByDefaultAndRefuseANegativeHugeOrNaNLeadOrConcentration) {
  DeadlineParams p;
  EXPECT_FALSE(p.enabled());
  EXPECT_EQ(p.validate(), Status::kOk);
  for (const double lead : {1.0, 10.0, DeadlineParams::kMaxLead_s}) {
    p.lead_s = lead;
    EXPECT_TRUE(p.enabled());
    EXPECT_EQ(p.validate(), Status::kOk) << lead;
  }
  for (const double lead : {-1.0, DeadlineParams::kMaxLead_s + 1.0, kNaN}) {
    p.lead_s = lead;
    EXPECT_EQ(p.validate(), Status::kInvalidArgument) << lead;
  }
  p.lead_s = 10.0;
  for (const double c : {-1.0, kNaN, std::numeric_limits<double>::infinity()}) {
    p.min_concentration = c;
    EXPECT_EQ(p.validate(), Status::kInvalidArgument) << c;
  }
  p.min_concentration = DeadlineParams::kMaxConcentration;
  EXPECT_EQ(p.validate(), Status::kOk);
}

TEST_F(DeadlineRuleTest, OneLcdpIsItsOwnClusterWhereSizFWouldWaitForSix) {
  lcdp({14, 1});
  contact({14, 1}, 1.0);
  EXPECT_EQ(siz.evaluate(lcdps, kFlowEast).outcome, SizOutcome::kTooFewLcdps);
  const DeadlineEstimate e = estimate();
  EXPECT_EQ(e.basis, DeadlineBasis::kLcdps);
  EXPECT_EQ(e.source_m, (Vec2{14, 1}));
  EXPECT_FALSE(e.anchored);  // this SIZ_F has no anchor
}

TEST_F(DeadlineRuleTest, ClustersAsSizFDoesDroppingTheLcdpFarFromTheOthers) {
  lcdp({60, 20});  // an LCDP at a bend of the old plume, far down-flow
  lcdp({15, 0});
  lcdp({13, 1});   // the front, and the newest: SIZ_F would hold it
  contact({13, 1}, 1.0);
  const DeadlineEstimate e = estimate();
  EXPECT_EQ(e.basis, DeadlineBasis::kLcdps);
  EXPECT_EQ(e.source_m, (Vec2{13, 1}));
}

TEST_F(DeadlineRuleTest, RanksAlongTheGivenFlowDirection) {
  lcdp({13, 0});
  lcdp({17, 0});
  contact({15, 0}, 1.0);  // within eps_F of both
  EXPECT_EQ(estimate(kFlowEast).source_m, (Vec2{13, 0}));            // up-flow is -x
  EXPECT_EQ(estimate(kFlowEast + std::numbers::pi).source_m, (Vec2{17, 0}));  // +x
}

TEST_F(DeadlineRuleTest, KeepsSizFsPeakAnchor) {
  SizParams p = mission_siz();
  p.anchor_radius_m = 3.0;
  p.anchor_shift_m = 2.0;
  ASSERT_EQ(siz.configure(p), Status::kOk);
  lcdp({14, 1});
  contact({15, 0}, 9.0);   // within 3 m of the LCDP: the anchor
  contact({30, 0}, 99.0);  // stronger, but too far from it
  const DeadlineEstimate e = estimate();
  EXPECT_EQ(e.basis, DeadlineBasis::kLcdps);
  EXPECT_TRUE(e.anchored);
  EXPECT_NEAR(e.source_m.x, 13.0, 1e-12);  // 15 - 2: the flow runs toward +x
  EXPECT_NEAR(e.source_m.y, 0.0, 1e-12);
}

TEST_F(DeadlineRuleTest, WithoutLcdpsTheStrongestDetectionMovedUpFlow) {
  SizParams p = mission_siz();
  p.anchor_radius_m = 6.0;
  p.anchor_shift_m = 5.0;
  ASSERT_EQ(siz.configure(p), Status::kOk);
  contact({40, 5}, 3.0);
  contact({20, 2}, 8.0);
  contact({25, 0}, 8.0);  // as strong, but newer: the older wins
  const DeadlineEstimate e = estimate();
  EXPECT_EQ(e.basis, DeadlineBasis::kPeakOnly);
  EXPECT_FALSE(e.anchored);
  EXPECT_NEAR(e.source_m.x, 15.0, 1e-12);
  EXPECT_NEAR(e.source_m.y, 2.0, 1e-12);
}

TEST_F(DeadlineRuleTest, WithNeitherLcdpsNorDetectionsNothingIsDeclared) {
  EXPECT_EQ(estimate().basis, DeadlineBasis::kNone);
}

TEST_F(DeadlineRuleTest, DeclaresNothingUnlessSomeDetectionWasStrongerThanItsMinimum) {
  deadline.min_concentration = 5.0;
  lcdp({14, 1});
  contact({14, 1}, 4.0);
  contact({16, 1}, 5.0);  // at the minimum: not above it
  EXPECT_EQ(estimate().basis, DeadlineBasis::kNone);
  contact({15, 2}, 5.5);  // a stronger contact near SIZ_F's point: the estimate is SIZ_F's
  const DeadlineEstimate e = estimate();
  EXPECT_EQ(e.basis, DeadlineBasis::kLcdps);
  EXPECT_EQ(e.source_m, (Vec2{14, 1}));
}

TEST_F(DeadlineRuleTest, AnLcdpClusterNoStrongDetectionSupportsGivesWayToTheStrongestOne) {
  deadline.min_concentration = 5.0;
  lcdp({60, 20});          // the only LCDP, where a faint contact was lost
  contact({60, 20}, 1.0);
  contact({12, 1}, 9.0);   // the strong contact, 50 m away (beyond eps_F, 25 m)
  const DeadlineEstimate e = estimate();
  EXPECT_EQ(e.basis, DeadlineBasis::kPeakOnly);
  EXPECT_EQ(e.source_m, (Vec2{12, 1}));  // this SIZ_F has no anchor shift
}

TEST_F(DeadlineRuleTest, ANonFiniteFlowDirectionFallsBackToTheStrongestDetection) {
  lcdp({14, 1});
  contact({20, 2}, 8.0);
  const DeadlineEstimate e = estimate(kNaN);
  EXPECT_EQ(e.basis, DeadlineBasis::kPeakOnly);
  EXPECT_EQ(e.source_m, (Vec2{20, 2}));  // this SIZ_F has no anchor shift
  EXPECT_EQ(siz.rejected_inputs(), 1u);  // SIZ_F counted the direction it refused
}

TEST_F(DeadlineRuleTest, LeavesSizFsOwnParametersAsTheyWere) {
  lcdp({14, 1});
  contact({14, 1}, 1.0);
  ASSERT_EQ(estimate().basis, DeadlineBasis::kLcdps);
  EXPECT_EQ(siz.params().n_ini, 6);
  EXPECT_EQ(siz.params().n_min, 5);
  EXPECT_TRUE(siz.params().hold_while_front_advances);
  EXPECT_EQ(siz.evaluate(lcdps, kFlowEast).outcome, SizOutcome::kTooFewLcdps);
}

}  // namespace
