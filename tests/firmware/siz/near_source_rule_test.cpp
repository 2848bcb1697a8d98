// The near-source rule: one sample above its threshold declares the source, a fixed distance
// up-flow of where the sample was taken.
#include "firmware/siz/near_source_rule.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace {

using cpt::hal::Status;
using cpt::hal::Vec2;
using cpt::siz::NearSourceParams;
using cpt::siz::NearSourceRule;

constexpr double kUpflowWest = std::numbers::pi;  // the flow runs toward +x

NearSourceRule configured(double concentration, double shift_m) {
  NearSourceRule rule;
  NearSourceParams p;
  p.concentration = concentration;
  p.upflow_shift_m = shift_m;
  EXPECT_EQ(rule.configure(p), Status::kOk);
  return rule;
}

TEST(NearSourceRule, IsOffByDefaultAndThenDeclaresNothing) {
  NearSourceRule rule;
  EXPECT_FALSE(rule.params().enabled());
  Vec2 source{-1, -1};
  EXPECT_FALSE(rule.evaluate(1e300, {10, 0}, kUpflowWest, source));
  EXPECT_EQ(source, (Vec2{-1, -1}));  // untouched
}

TEST(NearSourceRule, DeclaresOnlyAboveItsThreshold) {
  NearSourceRule rule = configured(4e10, 0.0);
  Vec2 source{};
  EXPECT_FALSE(rule.evaluate(3.9e10, {12, 1}, kUpflowWest, source));
  EXPECT_FALSE(rule.evaluate(4e10, {12, 1}, kUpflowWest, source));  // equal is not above
  EXPECT_FALSE(rule.evaluate(std::nan(""), {12, 1}, kUpflowWest, source));
  EXPECT_TRUE(rule.evaluate(4.1e10, {12, 1}, kUpflowWest, source));
  EXPECT_EQ(source, (Vec2{12, 1}));
}

TEST(NearSourceRule, DeclaresTheShiftUpFlowOfTheSample) {
  NearSourceRule rule = configured(1.0, 2.5);
  Vec2 source{};
  ASSERT_TRUE(rule.evaluate(2.0, {12, 1}, kUpflowWest, source));
  EXPECT_NEAR(source.x, 9.5, 1e-12);
  EXPECT_NEAR(source.y, 1.0, 1e-12);
  // The flow toward -y: up-flow is +y.
  ASSERT_TRUE(rule.evaluate(2.0, {12, 1}, std::numbers::pi / 2, source));
  EXPECT_NEAR(source.x, 12.0, 1e-12);
  EXPECT_NEAR(source.y, 3.5, 1e-12);
}

TEST(NearSourceRule, ANonFinitePositionOrDirectionIsCountedAndDeclaresNothing) {
  NearSourceRule rule = configured(1.0, 2.5);
  const double inf = std::numeric_limits<double>::infinity();
  Vec2 source{-1, -1};
  EXPECT_FALSE(rule.evaluate(2.0, {std::nan(""), 0}, kUpflowWest, source));
  EXPECT_FALSE(rule.evaluate(2.0, {0, inf}, kUpflowWest, source));
  EXPECT_FALSE(rule.evaluate(2.0, {12, 1}, std::nan(""), source));
  EXPECT_EQ(rule.rejected_non_finite(), 3u);
  EXPECT_EQ(source, (Vec2{-1, -1}));
  // A sample below the threshold is not a rejection, whatever its position.
  EXPECT_FALSE(rule.evaluate(0.5, {std::nan(""), 0}, kUpflowWest, source));
  EXPECT_EQ(rule.rejected_non_finite(), 3u);
}

TEST(NearSourceRule, RefusesInvalidParametersAndKeepsItsOwn) {
  NearSourceRule rule = configured(5.0, 1.0);
  const double nan = std::nan("");
  const double inf = std::numeric_limits<double>::infinity();
  const NearSourceParams bad[] = {
      {-1.0, 1.0}, {nan, 1.0}, {inf, 1.0}, {5.0, -0.1}, {5.0, nan},
      {5.0, NearSourceParams::kMaxShift_m + 1.0},
  };
  for (const NearSourceParams& p : bad) {
    EXPECT_EQ(p.validate(), Status::kInvalidArgument) << p.concentration << " " << p.upflow_shift_m;
    EXPECT_EQ(rule.configure(p), Status::kInvalidArgument);
  }
  EXPECT_EQ(rule.params().concentration, 5.0);
  EXPECT_EQ(rule.params().upflow_shift_m, 1.0);
  EXPECT_EQ((NearSourceParams{0.0, 0.0}).validate(), Status::kOk);  // off
  EXPECT_EQ((NearSourceParams{1e12, NearSourceParams::kMaxShift_m}).validate(), Status::kOk);
}

}  // namespace
