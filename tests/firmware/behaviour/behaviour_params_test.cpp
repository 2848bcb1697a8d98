// BehaviourParams::validate(): each bound of each field, refused just past it and accepted at
// it (or just inside, for a strict bound), and a non-finite value in every field.
#include "firmware/behaviour/behaviour_params.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

namespace {

using cpt::behaviour::BehaviourParams;
using cpt::hal::Status;

constexpr double kPi = std::numbers::pi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// The defaults with one change.
template <typename Change>
Status validate_with(Change change) {
  BehaviourParams p;
  change(p);
  return p.validate();
}

double above(double x) { return std::nextafter(x, kInf); }
double below(double x) { return std::nextafter(x, -kInf); }

TEST(BehaviourParams, TheDefaultsAreValid) {
  EXPECT_EQ(BehaviourParams{}.validate(), Status::kOk);
}

TEST(BehaviourParams, TrackInMustLastSomeTime) {
  EXPECT_EQ(validate_with([](BehaviourParams& p) { p.track_in_s = 1e-9; }), Status::kOk);
  EXPECT_EQ(validate_with([](BehaviourParams& p) { p.track_in_s = 0.0; }),
            Status::kInvalidArgument);
  EXPECT_EQ(validate_with([](BehaviourParams& p) { p.track_in_s = -1.0; }),
            Status::kInvalidArgument);
}

// lambda > track_in_s (an LCDP is only recorded after Track-In has run out), at most 600 s.
TEST(BehaviourParams, LambdaExceedsTrackInAndIsAtMostTenMinutes) {
  EXPECT_EQ(validate_with([](BehaviourParams& p) { p.lambda_s = above(p.track_in_s); }),
            Status::kOk);
  EXPECT_EQ(validate_with([](BehaviourParams& p) { p.lambda_s = p.track_in_s; }),
            Status::kInvalidArgument);
  EXPECT_EQ(validate_with([](BehaviourParams& p) { p.lambda_s = 600.0; }), Status::kOk);
  EXPECT_EQ(validate_with([](BehaviourParams& p) { p.lambda_s = above(600.0); }),
            Status::kInvalidArgument);
}

// 0 <= beta < pi/2: Track-In heads up-flow offset by beta, never across the flow or behind it.
TEST(BehaviourParams, BetaLiesInAQuarterTurnFromUpFlow) {
  EXPECT_EQ(validate_with([](BehaviourParams& p) { p.beta_rad = 0.0; }), Status::kOk);
  EXPECT_EQ(validate_with([](BehaviourParams& p) { p.beta_rad = below(0.0); }),
            Status::kInvalidArgument);
  // Just under a quarter turn, with the cast at a quarter turn, still wider.
  EXPECT_EQ(validate_with([](BehaviourParams& p) {
              p.beta_rad = below(kPi / 2);
              p.cast_rad = kPi / 2;
            }),
            Status::kOk);
  // A quarter turn is refused. (No cast could then be wider than beta and at most a quarter
  // turn, so the cast's own bounds refuse it too.)
  EXPECT_EQ(validate_with([](BehaviourParams& p) {
              p.beta_rad = kPi / 2;
              p.cast_rad = kPi / 2;
            }),
            Status::kInvalidArgument);
}

// beta < cast <= pi/2: Track-Out counter-turns wider than Track-In, at most across the flow.
TEST(BehaviourParams, TheCastIsWiderThanBetaAndAtMostAQuarterTurn) {
  EXPECT_EQ(validate_with([](BehaviourParams& p) { p.cast_rad = kPi / 2; }), Status::kOk);
  EXPECT_EQ(validate_with([](BehaviourParams& p) { p.cast_rad = above(kPi / 2); }),
            Status::kInvalidArgument);
  EXPECT_EQ(validate_with([](BehaviourParams& p) { p.cast_rad = above(p.beta_rad); }),
            Status::kOk);
  EXPECT_EQ(validate_with([](BehaviourParams& p) { p.cast_rad = p.beta_rad; }),
            Status::kInvalidArgument);
}

TEST(BehaviourParams, TMaxIsPositiveAndAtMostAMillionSeconds) {
  EXPECT_EQ(validate_with([](BehaviourParams& p) { p.t_max_s = 1e-9; }), Status::kOk);
  EXPECT_EQ(validate_with([](BehaviourParams& p) { p.t_max_s = 0.0; }),
            Status::kInvalidArgument);
  EXPECT_EQ(validate_with([](BehaviourParams& p) { p.t_max_s = 1e6; }), Status::kOk);
  EXPECT_EQ(validate_with([](BehaviourParams& p) { p.t_max_s = above(1e6); }),
            Status::kInvalidArgument);
}

TEST(BehaviourParams, TheNavigationTimeoutIsPositive) {
  EXPECT_EQ(validate_with([](BehaviourParams& p) { p.navigation_timeout_s = 1e-9; }),
            Status::kOk);
  EXPECT_EQ(validate_with([](BehaviourParams& p) { p.navigation_timeout_s = 0.0; }),
            Status::kInvalidArgument);
  EXPECT_EQ(validate_with([](BehaviourParams& p) { p.navigation_timeout_s = -5.0; }),
            Status::kInvalidArgument);
}

// NaN fails every comparison, so each range check alone would let it through: only the
// finiteness check refuses it, field by field. An infinity is refused as well.
TEST(BehaviourParams, ANonFiniteValueInAnyFieldIsRefused) {
  constexpr std::pair<const char*, double BehaviourParams::*> kFields[] = {
      {"track_in_s", &BehaviourParams::track_in_s},
      {"lambda_s", &BehaviourParams::lambda_s},
      {"beta_rad", &BehaviourParams::beta_rad},
      {"cast_rad", &BehaviourParams::cast_rad},
      {"t_max_s", &BehaviourParams::t_max_s},
      {"navigation_timeout_s", &BehaviourParams::navigation_timeout_s}};
  for (const double bad : {kNaN, kInf, -kInf}) {
    for (const auto& [name, field] : kFields) {
      EXPECT_EQ(validate_with([&](BehaviourParams& p) { p.*field = bad; }),
                Status::kInvalidArgument)
          << name << " " << bad;
    }
  }
}

}  // namespace
