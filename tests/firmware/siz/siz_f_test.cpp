// SIZ_F by hand-worked examples: every rule of Table I and every edge case, one test each.
#include "firmware/siz/siz_f.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <limits>
#include <numbers>

namespace {

using cpt::hal::Vec2;
using cpt::siz::LcdpQueue;
using cpt::siz::SizF;
using cpt::siz::SizOutcome;
using cpt::siz::SizParams;
using cpt::siz::SizResult;

constexpr double kFlowEast = 0.0;  // water moves toward +x, so up-flow is -x
constexpr double kFlowWest = std::numbers::pi;
constexpr double kFlowNorth = std::numbers::pi / 2;

SizParams params(double eps_f, int n_ini, int n_min) {
  SizParams p;
  p.eps_f_m = eps_f;
  p.n_ini = static_cast<std::uint16_t>(n_ini);
  p.n_min = static_cast<std::uint16_t>(n_min);
  return p;
}

SizResult evaluate(std::initializer_list<Vec2> points, double flow_dir, const SizParams& p) {
  LcdpQueue<16> queue;
  for (const Vec2& v : points) EXPECT_EQ(queue.push(v, 0, flow_dir + std::numbers::pi),
                                         cpt::siz::PushResult::kStored);
  SizF<16> siz;
  EXPECT_EQ(siz.configure(p), cpt::hal::Status::kOk);
  return siz.evaluate(queue, flow_dir);
}

TEST(SizF, DeclaresTheMostUpflowPointOfATightCluster) {
  // Mean (11.5, 0); the farthest points are 1.5 m away, inside eps_F = 5.
  const auto r = evaluate({{11, 1}, {10, 0}, {12, -1}, {13, 0}}, kFlowEast, params(5, 4, 3));
  EXPECT_EQ(r.outcome, SizOutcome::kDeclared);
  EXPECT_TRUE(r.declared);
  EXPECT_EQ(r.source_m, (Vec2{10, 0}));  // smallest x is most up-flow for an eastward flow
  EXPECT_EQ(r.source_sequence, 1u);
  EXPECT_EQ(r.kept, 4);
  EXPECT_EQ(r.n_all, 4);
}

TEST(SizF, DropsTheFarthestPointWhileItIsBeyondEpsF) {
  // Round 1: mean (23.25, 0), (60, 0) is 36.75 m away: dropped. Round 2: mean (11, 0),
  // farthest 1 m: declare.
  const auto r = evaluate({{10, 0}, {11, 0}, {12, 0}, {60, 0}}, kFlowEast, params(5, 4, 3));
  EXPECT_TRUE(r.declared);
  EXPECT_EQ(r.source_m, (Vec2{10, 0}));
  EXPECT_EQ(r.kept, 3);
}

TEST(SizF, ADistanceEqualToEpsFIsKept) {
  // Mean (5, 0); both points exactly 5 m away: "> eps_F" drops, "= eps_F" does not.
  const auto r = evaluate({{0, 0}, {10, 0}}, kFlowEast, params(5, 2, 2));
  EXPECT_TRUE(r.declared);
  EXPECT_EQ(r.kept, 2);
}

TEST(SizF, OnEqualDistancesTheMoreDownflowPointIsDropped) {
  // Round 1: mean (10, 0); (0, 0) and (20, 0) tie at 10 m > 5.5: the down-flow one goes.
  // Round 2: mean (5, 0), both 5 m <= 5.5: declare (0, 0). Dropping (0, 0) instead would
  // have declared (10, 0).
  const auto east = evaluate({{0, 0}, {10, 0}, {20, 0}}, kFlowEast, params(5.5, 3, 2));
  EXPECT_TRUE(east.declared);
  EXPECT_EQ(east.source_m, (Vec2{0, 0}));
  // With the flow reversed, (0, 0) is the down-flow one and (20, 0) the most up-flow.
  const auto west = evaluate({{0, 0}, {10, 0}, {20, 0}}, kFlowWest, params(5.5, 3, 2));
  EXPECT_TRUE(west.declared);
  EXPECT_EQ(west.source_m, (Vec2{20, 0}));
}

TEST(SizF, OnEqualUpflowCoordinatesTheOlderPointRanksFirst) {
  // Both lie 5 m along the up-flow axis; the older one is the declared source.
  const auto a = evaluate({{5, 1}, {5, -1}}, kFlowEast, params(5, 2, 2));
  EXPECT_EQ(a.source_m, (Vec2{5, 1}));
  EXPECT_EQ(a.source_sequence, 0u);
  const auto b = evaluate({{5, -1}, {5, 1}}, kFlowEast, params(5, 2, 2));
  EXPECT_EQ(b.source_m, (Vec2{5, -1}));
}

TEST(SizF, RanksAlongTheCurrentFlowDirection) {
  // The same points with a northward flow: up-flow is -y.
  const auto r = evaluate({{0, 0}, {1, -2}, {2, 1}}, kFlowNorth, params(5, 3, 3));
  EXPECT_TRUE(r.declared);
  EXPECT_EQ(r.source_m, (Vec2{1, -2}));
}

TEST(SizF, AnLcdpSoFarAwayThatItsSquaredDistanceOverflowsIsDropped) {
  // 1e155 m down-flow: every squared distance from the mean (2.5e154, 0) overflows to inf.
  // The tie tolerance inf - 1e-9 * inf used to be NaN, which no distance matched: the first
  // LCDP, the most up-flow, was dropped instead, round after round, and nothing was declared.
  // The far one goes, and the three left declare.
  const auto r = evaluate({{0, 0}, {0, 1}, {0, 2}, {1e155, 0}}, kFlowEast, params(5, 4, 3));
  EXPECT_EQ(r.outcome, SizOutcome::kDeclared);
  EXPECT_EQ(r.kept, 3);
  EXPECT_EQ(r.source_m, (Vec2{0, 0}));
  EXPECT_EQ(r.source_sequence, 0u);
  // The same LCDP 1e155 m up-flow instead: the far one goes all the same (comparing the
  // distances scaled, not dropping whichever ranks last).
  const auto upflow = evaluate({{0, 0}, {0, 1}, {0, 2}, {-1e155, 0}}, kFlowEast, params(5, 4, 3));
  EXPECT_EQ(upflow.outcome, SizOutcome::kDeclared);
  EXPECT_EQ(upflow.kept, 3);
  EXPECT_EQ(upflow.source_m, (Vec2{0, 0}));
  // 1e150 m: no overflow, the same result.
  const auto finite = evaluate({{0, 0}, {0, 1}, {0, 2}, {1e150, 0}}, kFlowEast, params(5, 4, 3));
  EXPECT_EQ(finite.outcome, SizOutcome::kDeclared);
  EXPECT_EQ(finite.kept, 3);
  EXPECT_EQ(finite.source_m, (Vec2{0, 0}));
}

TEST(SizF, NothingIsDeclaredBelowNIni) {
  const auto r = evaluate({{10, 0}, {10, 1}, {10, 2}}, kFlowEast, params(5, 4, 3));
  EXPECT_EQ(r.outcome, SizOutcome::kTooFewLcdps);
  EXPECT_FALSE(r.declared);
  EXPECT_EQ(r.kept, 0);
  EXPECT_EQ(r.n_all, 3);
}

TEST(SizF, AnEmptyQueueDeclaresNothing) {
  const auto r = evaluate({}, kFlowEast, params(5, 1, 1));
  EXPECT_EQ(r.outcome, SizOutcome::kTooFewLcdps);
  EXPECT_EQ(r.n_all, 0);
}

TEST(SizF, ExactlyNMinKeptAfterSeveralDropsDeclaresAndOneMoreNeededDoesNot) {
  // Three outliers go one per round: (60, 0) at 48 m from the mean of all six, then (-30, 0)
  // at 34 m, then (10, 40) at 30 m; the three left lie within 1 m of their mean (11, 0).
  const std::initializer_list<Vec2> points{{10, 0}, {60, 0}, {11, 0}, {-30, 0}, {12, 0}, {10, 40}};
  const auto r = evaluate(points, kFlowEast, params(5, 6, 3));
  EXPECT_EQ(r.outcome, SizOutcome::kDeclared);
  EXPECT_EQ(r.kept, 3);
  EXPECT_EQ(r.source_m, (Vec2{10, 0}));
  // With N_min = 4 the round with four left still drops (10, 40), and three are too few.
  const auto one_more = evaluate(points, kFlowEast, params(5, 6, 4));
  EXPECT_EQ(one_more.outcome, SizOutcome::kNoCluster);
  EXPECT_FALSE(one_more.declared);
  EXPECT_EQ(one_more.kept, 3);
}

TEST(SizF, FewerThanNMinLeftDeclaresNothing) {
  // The same points with N_min = 4: after (100, 0) goes, 3 < 4 remain.
  const auto r = evaluate({{0, 0}, {1, 0}, {2, 0}, {100, 0}}, kFlowEast, params(5, 4, 4));
  EXPECT_EQ(r.outcome, SizOutcome::kNoCluster);
  EXPECT_FALSE(r.declared);
  EXPECT_EQ(r.kept, 3);
}

TEST(SizF, ScatteredPointsAreDroppedOneByOneUntilTooFewRemain) {
  // Spread 40 m apart with eps_F = 5: every round drops one, the last round leaves 1 < 2.
  const auto r = evaluate({{0, 0}, {40, 0}, {80, 0}, {120, 0}}, kFlowEast, params(5, 4, 2));
  EXPECT_EQ(r.outcome, SizOutcome::kNoCluster);
  EXPECT_EQ(r.kept, 1);
}

TEST(SizF, NMinOfOneDeclaresALonePoint) {
  const auto r = evaluate({{3, 4}}, kFlowEast, params(5, 1, 1));
  EXPECT_TRUE(r.declared);
  EXPECT_EQ(r.source_m, (Vec2{3, 4}));
  EXPECT_EQ(r.kept, 1);
}

TEST(SizF, ANonFiniteFlowDirectionIsRejectedAndCounted) {
  LcdpQueue<4> queue;
  for (int i = 0; i < 4; ++i) (void)queue.push({double(i), 0}, 0, 0);
  SizF<4> siz;
  ASSERT_EQ(siz.configure(params(5, 2, 2)), cpt::hal::Status::kOk);
  const auto r = siz.evaluate(queue, std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(r.outcome, SizOutcome::kInvalidFlowDirection);
  EXPECT_FALSE(r.declared);
  EXPECT_EQ(siz.rejected_inputs(), 1u);
  EXPECT_EQ(siz.evaluate(queue, std::numeric_limits<double>::infinity()).outcome,
            SizOutcome::kInvalidFlowDirection);
  EXPECT_EQ(siz.rejected_inputs(), 2u);
  EXPECT_EQ(siz.evaluations(), 2u);
}

// ---- the endpoint extrapolation (an extension; off in the paper's rule) --------------------

SizParams extrapolating(double fraction, double max_shift) {
  SizParams p = params(5, 4, 3);
  p.endpoint_gap_fraction = fraction;
  p.endpoint_max_shift_m = max_shift;
  return p;
}

TEST(SizF, ThePapersRuleDeclaresTheLcdpItself) {
  ASSERT_EQ(SizParams{}.endpoint_gap_fraction, 0.0);  // the firmware's default is the paper's
  const auto r = evaluate({{10, 0}, {12, 1}, {14, 0}, {16, -1}}, kFlowEast, params(5, 4, 3));
  EXPECT_EQ(r.source_m, (Vec2{10, 0}));
  EXPECT_EQ(r.upflow_shift_m, 0.0);
}

TEST(SizF, TheDeclaredPointMovesUpFlowByAFractionOfTheMeanSpacing) {
  // Kept along -x: 10, 12, 14, 16 -> spread 6 m over 3 spacings = 2 m; half of it is 1 m.
  const auto r = evaluate({{10, 0}, {12, 1}, {14, 0}, {16, -1}}, kFlowEast, extrapolating(0.5, 5));
  ASSERT_TRUE(r.declared);
  EXPECT_DOUBLE_EQ(r.upflow_shift_m, 1.0);
  EXPECT_DOUBLE_EQ(r.source_m.x, 9.0);  // up-flow of the most up-flow LCDP (10, 0)
  EXPECT_DOUBLE_EQ(r.source_m.y, 0.0);  // not sideways
  EXPECT_EQ(r.source_sequence, 0u);     // still names the LCDP it started from (pushed first)
}

TEST(SizF, TheShiftFollowsTheRankingFrame) {
  // Flow toward +y: up-flow is -y. Kept along -y: 0, 3, 6 -> spacing 3 m, fraction 1: 3 m.
  SizParams p = extrapolating(1.0, 10);
  p.n_ini = 3;
  const auto r = evaluate({{0, 6}, {0, 0}, {1, 3}}, kFlowNorth, p);
  ASSERT_TRUE(r.declared);
  EXPECT_NEAR(r.source_m.x, 0.0, 1e-12);
  EXPECT_NEAR(r.source_m.y, -3.0, 1e-12);
}

TEST(SizF, TheShiftIsBoundedByEndpointMaxShift) {
  // Spacing 2 m, fraction 2: 4 m, bounded to 1.5 m.
  const auto r = evaluate({{10, 0}, {12, 1}, {14, 0}, {16, -1}}, kFlowEast, extrapolating(2, 1.5));
  EXPECT_DOUBLE_EQ(r.upflow_shift_m, 1.5);
  EXPECT_DOUBLE_EQ(r.source_m.x, 8.5);
}

TEST(SizF, OnlyTheKeptLcdpsSetTheSpacing) {
  // (60, 0) is dropped first; the kept 10, 11, 12 are 1 m apart, so the shift is 1 m, not the
  // 50/3 m the whole set would give.
  const auto r = evaluate({{10, 0}, {11, 0}, {12, 0}, {60, 0}}, kFlowEast, extrapolating(1, 10));
  ASSERT_TRUE(r.declared);
  EXPECT_EQ(r.kept, 3);
  EXPECT_DOUBLE_EQ(r.upflow_shift_m, 1.0);
  EXPECT_DOUBLE_EQ(r.source_m.x, 9.0);
}

TEST(SizF, ALoneKeptLcdpHasNoSpacingAndIsNotMoved) {
  SizParams p = extrapolating(1, 10);
  p.n_ini = 1;
  p.n_min = 1;
  const auto r = evaluate({{10, 3}}, kFlowEast, p);
  ASSERT_TRUE(r.declared);
  EXPECT_EQ(r.upflow_shift_m, 0.0);
  EXPECT_EQ(r.source_m, (Vec2{10, 3}));
}

TEST(SizF, NothingDeclaredMeansNoShift) {
  const auto r = evaluate({{0, 0}, {40, 0}, {80, 0}, {120, 0}}, kFlowEast, extrapolating(1, 10));
  EXPECT_FALSE(r.declared);
  EXPECT_EQ(r.upflow_shift_m, 0.0);
}

// ---- holding while the front advances (an extension; off in the paper's rule) --------------

SizParams holding() {
  SizParams p = params(5, 4, 3);
  p.hold_while_front_advances = true;
  return p;
}

TEST(SizF, ThePapersRuleDeclaresEvenWhenTheNewestLcdpIsTheFront) {
  ASSERT_FALSE(SizParams{}.hold_while_front_advances);  // the firmware's default is the paper's
  const auto r = evaluate({{13, 0}, {12, 1}, {11, 0}, {10, -1}}, kFlowEast, params(5, 4, 3));
  EXPECT_TRUE(r.declared);
  EXPECT_EQ(r.source_m, (Vec2{10, -1}));
}

TEST(SizF, NoDeclarationWhileTheNewestLcdpIsTheFront) {
  // Each LCDP up-flow of the last: the tracer is still closing in.
  const auto r = evaluate({{13, 0}, {12, 1}, {11, 0}, {10, -1}}, kFlowEast, holding());
  EXPECT_EQ(r.outcome, SizOutcome::kFrontAdvancing);
  EXPECT_FALSE(r.declared);
  EXPECT_EQ(r.kept, 4);  // the cluster was found
}

TEST(SizF, ALaterLcdpBehindTheFrontConfirmsIt) {
  // The front (10, -1) was recorded third; the fourth fell behind it.
  const auto r = evaluate({{13, 0}, {12, 1}, {10, -1}, {11, 0}}, kFlowEast, holding());
  ASSERT_EQ(r.outcome, SizOutcome::kDeclared);
  EXPECT_EQ(r.source_m, (Vec2{10, -1}));
  EXPECT_EQ(r.source_sequence, 2u);
}

TEST(SizF, TheNewestLcdpCountsEvenWhenItWasDroppedFromTheCluster) {
  // The newest LCDP (60, 0) is dropped as an outlier; it was still recorded after the front
  // (10, 0), which is therefore confirmed.
  const auto r = evaluate({{12, 0}, {11, 0}, {10, 0}, {60, 0}}, kFlowEast, holding());
  ASSERT_EQ(r.outcome, SizOutcome::kDeclared);
  EXPECT_EQ(r.kept, 3);
  EXPECT_EQ(r.source_m, (Vec2{10, 0}));
}

TEST(SizF, ALoneLcdpIsTheNewestAndIsHeld) {
  SizParams p = holding();
  p.n_ini = 1;
  p.n_min = 1;
  EXPECT_EQ(evaluate({{10, 3}}, kFlowEast, p).outcome, SizOutcome::kFrontAdvancing);
  EXPECT_TRUE(evaluate({{10, 3}, {11, 3}}, kFlowEast, p).declared);
}

// ---- the cross-flow mean of the front LCDPs (an extension; 1 is the paper's rule) ----------

SizParams averaging_across(int count) {
  SizParams p = params(5, 4, 3);
  p.cross_flow_front_count = static_cast<std::uint16_t>(count);
  return p;
}

TEST(SizF, ThePapersRuleTakesTheFrontLcdpsCrossFlowPosition) {
  ASSERT_EQ(SizParams{}.cross_flow_front_count, 1);  // the firmware's default is the paper's
  const auto r = evaluate({{10, 1}, {11, -2}, {12, 4}, {13, 0}}, kFlowEast, averaging_across(1));
  EXPECT_EQ(r.source_m, (Vec2{10, 1}));
  EXPECT_EQ(r.cross_shift_m, 0.0);
}

TEST(SizF, TheCrossFlowPositionIsTheMeanOfTheFirstFewKeptLcdps) {
  // Ranked along -x: (10, 1), (11, -2), (12, 5), (13, 0), all kept. The first 3 have a mean y
  // of 4/3, a third of a metre to the right of the front for an observer looking up-flow
  // (west, so left is -y); the along-flow position stays the front's.
  const auto r3 = evaluate({{13, 0}, {12, 5}, {11, -2}, {10, 1}}, kFlowEast, averaging_across(3));
  ASSERT_TRUE(r3.declared);
  EXPECT_EQ(r3.kept, 4);
  EXPECT_DOUBLE_EQ(r3.source_m.x, 10.0);
  EXPECT_NEAR(r3.source_m.y, 4.0 / 3.0, 1e-12);
  EXPECT_NEAR(r3.cross_shift_m, -1.0 / 3.0, 1e-12);
  // The first 2: a mean y of -0.5, 1.5 m to the left of the front for an observer looking
  // up-flow (west, so left is -y): cross_shift_m is +1.5.
  const auto r2 = evaluate({{13, 0}, {12, 5}, {11, -2}, {10, 1}}, kFlowEast, averaging_across(2));
  ASSERT_TRUE(r2.declared);
  EXPECT_DOUBLE_EQ(r2.source_m.x, 10.0);
  EXPECT_DOUBLE_EQ(r2.source_m.y, -0.5);
  EXPECT_DOUBLE_EQ(r2.cross_shift_m, 1.5);
}

TEST(SizF, ACountBeyondTheClusterAveragesEveryKeptLcdpAndNoDroppedOne) {
  // (60, 30) is dropped; the kept (10, 0), (11, 3), (12, 3) have a mean y of 2.
  SizParams p = averaging_across(50);
  p.eps_f_m = 10;
  const auto r = evaluate({{10, 0}, {11, 3}, {12, 3}, {60, 30}}, kFlowEast, p);
  ASSERT_TRUE(r.declared);
  EXPECT_EQ(r.kept, 3);
  EXPECT_DOUBLE_EQ(r.source_m.x, 10.0);
  EXPECT_DOUBLE_EQ(r.source_m.y, 2.0);
}

TEST(SizF, TheCrossFlowMeanFollowsTheRankingFrameAndAddsToTheEndpointShift) {
  // Flow toward +y: up-flow is -y, and left of it (facing south) is +x. Ranked: (1, 0),
  // (-1, 2), (3, 4): spacing 2 m. The first 2 have a mean x of 0, 1 m to the right of the
  // front (cross_shift_m -1); fraction 0.5 moves the point 1 m further up-flow.
  SizParams p = averaging_across(2);
  p.n_ini = 3;
  p.endpoint_gap_fraction = 0.5;
  p.endpoint_max_shift_m = 5;
  const auto r = evaluate({{3, 4}, {-1, 2}, {1, 0}}, kFlowNorth, p);
  ASSERT_TRUE(r.declared);
  EXPECT_NEAR(r.source_m.x, 0.0, 1e-12);
  EXPECT_NEAR(r.source_m.y, -1.0, 1e-12);
  EXPECT_NEAR(r.upflow_shift_m, 1.0, 1e-12);
  EXPECT_NEAR(r.cross_shift_m, -1.0, 1e-12);
}

TEST(SizParams, ValidationRejectsACrossFlowCountOfZero) {
  EXPECT_EQ(averaging_across(1).validate(), cpt::hal::Status::kOk);
  EXPECT_EQ(averaging_across(200).validate(), cpt::hal::Status::kOk);  // capped at the cluster
  EXPECT_EQ(averaging_across(0).validate(), cpt::hal::Status::kInvalidArgument);
}

TEST(SizParams, ValidationRejectsEveryBadEndpointValue) {
  EXPECT_EQ(extrapolating(0, 0).validate(), cpt::hal::Status::kOk);
  EXPECT_EQ(extrapolating(SizParams::kMaxGapFraction, SizParams::kMaxShift_m).validate(),
            cpt::hal::Status::kOk);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (double f : {-0.1, nan, inf, SizParams::kMaxGapFraction + 0.1}) {
    EXPECT_EQ(extrapolating(f, 2).validate(), cpt::hal::Status::kInvalidArgument) << f;
  }
  for (double m : {-0.1, nan, inf, SizParams::kMaxShift_m + 1}) {
    EXPECT_EQ(extrapolating(0.5, m).validate(), cpt::hal::Status::kInvalidArgument) << m;
  }
}

TEST(SizParams, ValidationRejectsEveryBadValue) {
  EXPECT_EQ(params(5, 5, 3).validate(), cpt::hal::Status::kOk);
  EXPECT_EQ(params(5, 3, 3).validate(), cpt::hal::Status::kOk);  // N_min == N_ini
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (double eps : {0.0, -1.0, nan, inf, SizParams::kMaxEpsF_m * 2}) {
    EXPECT_EQ(params(eps, 5, 3).validate(), cpt::hal::Status::kInvalidArgument) << eps;
  }
  EXPECT_EQ(params(5, 5, 0).validate(), cpt::hal::Status::kInvalidArgument);
  EXPECT_EQ(params(5, 3, 4).validate(), cpt::hal::Status::kInvalidArgument);
}

TEST(SizF, ConfigureKeepsThePreviousParametersOnError) {
  SizF<8> siz;
  ASSERT_EQ(siz.configure(params(7, 4, 2)), cpt::hal::Status::kOk);
  EXPECT_EQ(siz.configure(params(-1, 4, 2)), cpt::hal::Status::kInvalidArgument);
  EXPECT_EQ(siz.configure(params(7, 9, 2)), cpt::hal::Status::kInvalidArgument);  // > capacity
  EXPECT_EQ(siz.params().eps_f_m, 7.0);
  EXPECT_EQ(siz.params().n_ini, 4);
}

TEST(SizF, AFullQueueAfterOverwritesStillEvaluates) {
  LcdpQueue<4> queue;
  // Four far down-flow points, then four clustered near the source: the first four are
  // overwritten, the cluster is what SIZ_F sees.
  for (int i = 0; i < 4; ++i) (void)queue.push({80.0 + 10 * i, 0}, 0, 0);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(queue.push({10.0 + i, 0.5 * i}, 0, 0),
              cpt::siz::PushResult::kStoredOverwroteOldest);
  }
  SizF<4> siz;
  ASSERT_EQ(siz.configure(params(5, 4, 3)), cpt::hal::Status::kOk);
  const auto r = siz.evaluate(queue, kFlowEast);
  EXPECT_TRUE(r.declared);
  EXPECT_EQ(r.source_m, (Vec2{10, 0}));
  EXPECT_EQ(r.source_sequence, 4u);
  EXPECT_EQ(queue.overwritten(), 4u);
}

}  // namespace
