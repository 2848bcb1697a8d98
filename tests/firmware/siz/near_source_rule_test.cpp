// The near-source rule: one sample above its threshold declares the source, a fixed distance
// up-flow of where the sample was taken.
#include "firmware/siz/near_source_rule.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

namespace {

using cpt::hal::Status;
using cpt::hal::Vec2;
using cpt::siz::NearSourceParams;
using cpt::siz::NearSourceRule;

constexpr double kUpflowWest = std::numbers::pi;  // the flow runs toward +x

NearSourceRule configured(double concentration, double shift_m, std::uint8_t confirm = 1) {
  NearSourceRule rule;
  NearSourceParams p;
  p.concentration = concentration;
  p.upflow_shift_m = shift_m;
  p.confirm_samples = confirm;
  EXPECT_EQ(rule.configure(p), Status::kOk);
  return rule;
}

TEST(NearSourceRule, IsOffByDefaultAndThenDeclaresNothing) {
  NearSourceRule rule;
  EXPECT_FALSE(rule.params().enabled());
  Vec2 source{-1, -1};
  EXPECT_FALSE(rule.evaluate(1e300, {10, 0}, true, kUpflowWest, source));
  EXPECT_EQ(source, (Vec2{-1, -1}));  // untouched
}

TEST(NearSourceRule, DeclaresOnlyAboveItsThreshold) {
  NearSourceRule rule = configured(4e10, 0.0);
  Vec2 source{};
  EXPECT_FALSE(rule.evaluate(3.9e10, {12, 1}, true, kUpflowWest, source));
  EXPECT_FALSE(rule.evaluate(4e10, {12, 1}, true, kUpflowWest, source));  // equal is not above
  EXPECT_TRUE(rule.evaluate(4.1e10, {12, 1}, true, kUpflowWest, source));
  EXPECT_EQ(source, (Vec2{12, 1}));
}

TEST(NearSourceRule, DeclaresTheShiftUpFlowOfTheSample) {
  NearSourceRule rule = configured(1.0, 2.5);
  Vec2 source{};
  ASSERT_TRUE(rule.evaluate(2.0, {12, 1}, true, kUpflowWest, source));
  EXPECT_NEAR(source.x, 9.5, 1e-12);
  EXPECT_NEAR(source.y, 1.0, 1e-12);
  // The flow toward -y: up-flow is +y.
  ASSERT_TRUE(rule.evaluate(2.0, {12, 1}, true, std::numbers::pi / 2, source));
  EXPECT_NEAR(source.x, 12.0, 1e-12);
  EXPECT_NEAR(source.y, 3.5, 1e-12);
}

TEST(NearSourceRule, WithoutAKnownDirectionTheSampleItselfIsDeclared) {
  NearSourceRule rule = configured(1.0, 2.5);
  Vec2 source{};
  ASSERT_TRUE(rule.evaluate(2.0, {12, 1}, false, std::nan(""), source));
  EXPECT_EQ(source, (Vec2{12, 1}));
}

TEST(NearSourceRule, ConfirmationNeedsThatManySamplesAboveInARow) {
  NearSourceRule rule = configured(1.0, 0.0, 3);
  Vec2 source{-1, -1};
  EXPECT_FALSE(rule.evaluate(2.0, {1, 0}, true, kUpflowWest, source));
  EXPECT_FALSE(rule.evaluate(2.0, {2, 0}, true, kUpflowWest, source));
  EXPECT_FALSE(rule.evaluate(0.5, {3, 0}, true, kUpflowWest, source));  // the run breaks
  EXPECT_FALSE(rule.evaluate(2.0, {4, 0}, true, kUpflowWest, source));
  EXPECT_FALSE(rule.evaluate(2.0, {5, 0}, true, kUpflowWest, source));
  EXPECT_EQ(source, (Vec2{-1, -1}));
  ASSERT_TRUE(rule.evaluate(2.0, {6, 0}, true, kUpflowWest, source));
  EXPECT_EQ(source, (Vec2{6, 0}));  // the sample that completes the run
  // A non-finite sample breaks a run too.
  NearSourceRule other = configured(1.0, 0.0, 2);
  EXPECT_FALSE(other.evaluate(2.0, {1, 0}, true, kUpflowWest, source));
  EXPECT_FALSE(other.evaluate(std::nan(""), {2, 0}, true, kUpflowWest, source));
  EXPECT_FALSE(other.evaluate(2.0, {3, 0}, true, kUpflowWest, source));
  EXPECT_TRUE(other.evaluate(2.0, {4, 0}, true, kUpflowWest, source));
}

TEST(NearSourceRule, ABrokenRunStartsAgainAtTheNextSample) {
  // break_run() stands for a sample the rule was not given (refused by the detector, taken
  // without a position, or outside a search): the samples on either side of it are not
  // consecutive.
  NearSourceRule rule = configured(1.0, 0.0, 2);
  Vec2 source{-1, -1};
  EXPECT_FALSE(rule.evaluate(2.0, {1, 0}, true, kUpflowWest, source));
  rule.break_run();
  EXPECT_FALSE(rule.evaluate(2.0, {2, 0}, true, kUpflowWest, source));
  EXPECT_EQ(source, (Vec2{-1, -1}));
  ASSERT_TRUE(rule.evaluate(2.0, {3, 0}, true, kUpflowWest, source));
  EXPECT_EQ(source, (Vec2{3, 0}));
  // Breaking before the first sample changes nothing.
  NearSourceRule other = configured(1.0, 0.0, 2);
  other.break_run();
  EXPECT_FALSE(other.evaluate(2.0, {1, 0}, true, kUpflowWest, source));
  EXPECT_TRUE(other.evaluate(2.0, {2, 0}, true, kUpflowWest, source));
  EXPECT_EQ(rule.rejected_non_finite(), 0u);
}

TEST(NearSourceRule, ANonFiniteSampleIsCountedAndDeclaresNothing) {
  NearSourceRule rule = configured(1.0, 2.5);
  const double inf = std::numeric_limits<double>::infinity();
  Vec2 source{-1, -1};
  EXPECT_FALSE(rule.evaluate(std::nan(""), {12, 1}, true, kUpflowWest, source));
  EXPECT_FALSE(rule.evaluate(inf, {12, 1}, true, kUpflowWest, source));
  EXPECT_FALSE(rule.evaluate(2.0, {std::nan(""), 0}, true, kUpflowWest, source));
  EXPECT_FALSE(rule.evaluate(2.0, {0, inf}, true, kUpflowWest, source));
  EXPECT_FALSE(rule.evaluate(2.0, {12, 1}, true, std::nan(""), source));
  EXPECT_EQ(rule.rejected_non_finite(), 5u);
  EXPECT_EQ(source, (Vec2{-1, -1}));
}

TEST(NearSourceRule, RefusesInvalidParametersAndKeepsItsOwn) {
  NearSourceRule rule = configured(5.0, 1.0);
  const double nan = std::nan("");
  const double inf = std::numeric_limits<double>::infinity();
  const NearSourceParams bad[] = {
      {-1.0, 1.0, 1}, {nan, 1.0, 1}, {inf, 1.0, 1}, {5.0, -0.1, 1}, {5.0, nan, 1},
      {5.0, NearSourceParams::kMaxShift_m + 1.0, 1}, {5.0, 1.0, 0},
      {5.0, 1.0, NearSourceParams::kMaxConfirmSamples + 1},
  };
  for (const NearSourceParams& p : bad) {
    EXPECT_EQ(p.validate(), Status::kInvalidArgument) << p.concentration << " " << p.upflow_shift_m;
    EXPECT_EQ(rule.configure(p), Status::kInvalidArgument);
  }
  EXPECT_EQ(rule.params().concentration, 5.0);
  EXPECT_EQ(rule.params().upflow_shift_m, 1.0);
  EXPECT_EQ((NearSourceParams{0.0, 0.0, 1}).validate(), Status::kOk);  // off
  EXPECT_EQ((NearSourceParams{1e12, NearSourceParams::kMaxShift_m,
                              NearSourceParams::kMaxConfirmSamples})
                .validate(),
            Status::kOk);
}

}  // namespace
