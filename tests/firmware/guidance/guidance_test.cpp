// Guidance: the cloverleaf's geometry, the lawn-mower search, the waypoint follower and the
// geofence.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#include "firmware/guidance/angles.hpp"
#include "firmware/guidance/cloverleaf_planner.hpp"
#include "firmware/guidance/find_plume_planner.hpp"
#include "firmware/guidance/geofence.hpp"
#include "firmware/guidance/waypoint_follower.hpp"
#include "firmware/sensing/angle.hpp"

namespace {

using cpt::hal::Status;
using cpt::hal::Vec2;
using namespace cpt::guidance;
using cpt::sensing::normalize_angle_rad;

constexpr double kPi = std::numbers::pi;

// A waypoint where expected (lane geometry goes through sines and cosines).
void expect_at(Vec2 got, Vec2 want) {
  EXPECT_NEAR(got.x, want.x, 1e-9);
  EXPECT_NEAR(got.y, want.y, 1e-9);
}

// (The next test checks the length of every leaf.)
TEST(Cloverleaf, FirstLeafPointsDownFlowAtTheLeafLengthAndReturnsToTheCentre) {
  CloverleafPlanner p;
  CloverleafParams params;
  ASSERT_EQ(p.configure(params), Status::kOk);
  const Vec2 centre{30, -5};
  p.start(centre, 0.0);  // flow toward +x
  ASSERT_EQ(p.total(), 2 * params.leaves * params.repetitions);
  Vec2 far, back;
  ASSERT_EQ(p.current(far), Status::kOk);
  const Vec2 out = far - centre;
  EXPECT_NEAR(std::atan2(out.y, out.x), 0.0, 1e-12);  // down-flow
  EXPECT_NEAR(norm(out), params.leaf_length_m, 1e-9);
  p.advance();
  ASSERT_EQ(p.current(back), Status::kOk);
  EXPECT_EQ(back, centre);  // each leaf returns to the centre
}

TEST(Cloverleaf, LeavesAreEvenlySpacedAndThePatternRepeatsNRe) {
  CloverleafPlanner p;
  CloverleafParams params;
  params.repetitions = 3;
  ASSERT_EQ(p.configure(params), Status::kOk);
  p.start({0, 0}, kPi / 2);
  std::vector<double> axes;
  while (!p.done()) {
    Vec2 far, back;
    ASSERT_EQ(p.current(far), Status::kOk);
    // Every leaf is leaf_length_m long, not only the first.
    EXPECT_NEAR(norm(far), params.leaf_length_m, 1e-9) << axes.size();
    p.advance();
    ASSERT_EQ(p.current(back), Status::kOk);
    EXPECT_EQ(back, (Vec2{0, 0}));
    p.advance();
    axes.push_back(std::atan2(far.y, far.x));
  }
  ASSERT_EQ(axes.size(), 4u * 3u);
  for (std::size_t i = 0; i < axes.size(); ++i) {
    EXPECT_NEAR(normalize_angle_rad(axes[i] - (kPi / 2 + (i % 4) * kPi / 2)), 0.0, 1e-9) << i;
  }
  Vec2 none;
  EXPECT_EQ(p.current(none), Status::kNoData);
}

TEST(Cloverleaf, FirstLeafChoosesWhereTheCastStartsAndTheDownFlowLeafComesLast) {
  CloverleafPlanner p;
  CloverleafParams params;
  params.leaves = 3;
  params.repetitions = 1;
  params.first_leaf = 1;
  ASSERT_EQ(p.configure(params), Status::kOk);
  p.start({0, 0}, 0.0);  // down-flow is +x
  std::vector<double> axes;
  while (!p.done()) {
    Vec2 far;
    ASSERT_EQ(p.current(far), Status::kOk);
    axes.push_back(std::atan2(far.y, far.x));
    p.advance();
    p.advance();  // back to the centre
  }
  ASSERT_EQ(axes.size(), 3u);
  EXPECT_NEAR(normalize_angle_rad(axes[0] - 2 * kPi / 3), 0.0, 1e-9);  // up-flow diagonal, left
  EXPECT_NEAR(normalize_angle_rad(axes[1] + 2 * kPi / 3), 0.0, 1e-9);  // up-flow diagonal, right
  EXPECT_NEAR(axes[2], 0.0, 1e-9);                         // down-flow, last
}

TEST(Cloverleaf, ParametersThatTheVehicleCannotFlyAreRejected) {
  CloverleafParams p;
  p.leaf_length_m = p.turning_radius_m;  // not longer than the turning radius
  EXPECT_EQ(p.validate(), Status::kInvalidArgument);
  p = {};
  p.repetitions = 0;
  EXPECT_EQ(p.validate(), Status::kInvalidArgument);
  p = {};
  p.leaves = 1;
  EXPECT_EQ(p.validate(), Status::kInvalidArgument);
  p = {};
  p.leaf_length_m = std::nan("");
  EXPECT_EQ(p.validate(), Status::kInvalidArgument);
  p = {};
  p.first_leaf = p.leaves;  // there is no such leaf
  EXPECT_EQ(p.validate(), Status::kInvalidArgument);
  CloverleafPlanner planner;
  Vec2 w;
  EXPECT_EQ(planner.current(w), Status::kNoData);  // not started
}

// Each bound of CloverleafParams, just past it (refused) and at it (accepted).
TEST(Cloverleaf, EachParameterIsRefusedJustPastItsRangeAndAcceptedAtItsEdge) {
  const auto with = [](auto change) {
    CloverleafParams p;
    change(p);
    return p.validate();
  };
  // At most 8 leaves, at most 10 repetitions.
  EXPECT_EQ(with([](CloverleafParams& p) { p.leaves = 8; }), Status::kOk);
  EXPECT_EQ(with([](CloverleafParams& p) { p.leaves = 9; }), Status::kInvalidArgument);
  EXPECT_EQ(with([](CloverleafParams& p) { p.repetitions = 10; }), Status::kOk);
  EXPECT_EQ(with([](CloverleafParams& p) { p.repetitions = 11; }), Status::kInvalidArgument);
  EXPECT_EQ(with([](CloverleafParams& p) { p.repetitions = 1; }), Status::kOk);
  // The turning radius is positive and finite; any positive one shorter than the leaf will do.
  EXPECT_EQ(with([](CloverleafParams& p) { p.turning_radius_m = 1e-9; }), Status::kOk);
  for (const double bad : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    EXPECT_EQ(with([bad](CloverleafParams& p) { p.turning_radius_m = bad; }),
              Status::kInvalidArgument)
        << bad;
  }
  // A leaf is at most 1000 m long, and finite.
  EXPECT_EQ(with([](CloverleafParams& p) { p.leaf_length_m = 1000.0; }), Status::kOk);
  EXPECT_EQ(with([](CloverleafParams& p) { p.leaf_length_m = std::nextafter(1000.0, 2000.0); }),
            Status::kInvalidArgument);
  EXPECT_EQ(with([](CloverleafParams& p) {
              p.leaf_length_m = std::numeric_limits<double>::infinity();
            }),
            Status::kInvalidArgument);
  // ... and longer than the turning radius, however little.
  EXPECT_EQ(with([](CloverleafParams& p) {
              p.leaf_length_m = std::nextafter(p.turning_radius_m, 1000.0);
            }),
            Status::kOk);
  // The last leaf can be the first one flown.
  EXPECT_EQ(with([](CloverleafParams& p) {
              p.first_leaf = static_cast<std::uint8_t>(p.leaves - 1);
            }),
            Status::kOk);
}

TEST(Cloverleaf, ARefusedConfigurationKeepsThePatternBeingFlown) {
  CloverleafPlanner p;
  CloverleafParams params;
  params.leaf_length_m = 30.0;
  params.leaves = 3;
  params.repetitions = 1;
  ASSERT_EQ(p.configure(params), Status::kOk);
  p.start({0, 0}, 0.0);
  p.advance();
  p.advance();  // on the second leaf
  CloverleafParams bad;
  bad.leaves = 9;
  EXPECT_EQ(p.configure(bad), Status::kInvalidArgument);
  EXPECT_EQ(p.params().leaf_length_m, 30.0);
  EXPECT_EQ(p.params().leaves, 3u);
  EXPECT_EQ(p.params().repetitions, 1u);
  EXPECT_EQ(p.total(), 6u);
  EXPECT_EQ(p.index(), 2u);
  Vec2 far;
  ASSERT_EQ(p.current(far), Status::kOk);  // still under way, on the old second leaf
  expect_at(far, 30.0 * unit(2 * kPi / 3));
}

TEST(Cloverleaf, AdvancingPastTheEndStaysAtTheEnd) {
  CloverleafPlanner p;
  CloverleafParams params;
  params.repetitions = 1;
  ASSERT_EQ(p.configure(params), Status::kOk);
  p.start({0, 0}, 0.0);
  for (unsigned i = 0; i < p.total(); ++i) {
    EXPECT_EQ(p.index(), i);
    p.advance();
  }
  ASSERT_TRUE(p.done());
  for (int extra = 0; extra < 3; ++extra) p.advance();  // a waypoint "reached" again
  EXPECT_EQ(p.index(), p.total());
  EXPECT_TRUE(p.done());
  Vec2 w;
  EXPECT_EQ(p.current(w), Status::kNoData);
}

TEST(Cloverleaf, StartingAgainMidPatternBeginsAtTheDownFlowLeafOfTheNewCentre) {
  CloverleafPlanner p;
  CloverleafParams params;
  ASSERT_EQ(p.configure(params), Status::kOk);
  p.start({0, 0}, 0.0);
  for (int i = 0; i < 3; ++i) p.advance();  // out on the second leaf
  ASSERT_EQ(p.index(), 3u);
  p.start({40, 10}, kPi / 2);  // a new LCDP, the flow now toward +y
  EXPECT_EQ(p.index(), 0u);
  EXPECT_FALSE(p.done());
  Vec2 far;
  ASSERT_EQ(p.current(far), Status::kOk);
  expect_at(far, {40, 10 + params.leaf_length_m});  // down-flow of the new centre
}

TEST(Cloverleaf, ANewConfigurationEndsTheCastUntilTheNextStart) {
  CloverleafPlanner p;
  ASSERT_EQ(p.configure(CloverleafParams{}), Status::kOk);
  p.start({0, 0}, 0.0);
  p.advance();
  CloverleafParams longer;
  longer.leaf_length_m = 25.0;
  ASSERT_EQ(p.configure(longer), Status::kOk);
  EXPECT_EQ(p.index(), 0u);
  Vec2 w;
  EXPECT_EQ(p.current(w), Status::kNoData);  // no cast until one is started
  p.start({0, 0}, 0.0);
  ASSERT_EQ(p.current(w), Status::kOk);
  expect_at(w, {25.0, 0});
}

TEST(FindPlume, LanesCrossTheFlowAndWorkUpFlowInsideTheArea) {
  FindPlumePlanner p;
  const Rect area{{0, -50}, {100, 50}};
  ASSERT_EQ(p.configure(FindPlumeParams{}, area), Status::kOk);
  p.start({95, 35}, kPi);  // flow toward +x: up-flow is -x
  double last_x = 1e9;
  int lanes_crossing_centre = 0;
  Vec2 prev = {95, 35};
  for (int i = 0; i < 40; ++i) {
    const Vec2 w = p.current();
    EXPECT_GE(w.x, 5.0 - 1e-9);
    EXPECT_LE(w.x, 95.0 + 1e-9);
    EXPECT_GE(w.y, -45.0 - 1e-9);
    EXPECT_LE(w.y, 45.0 + 1e-9);
    if (i < 12) {
      EXPECT_LE(w.x, last_x + 1e-9);  // never back down-flow on the way up
      last_x = w.x;
    }
    if ((prev.y - 0.0) * (w.y - 0.0) < 0) ++lanes_crossing_centre;
    prev = w;
    p.advance();
  }
  EXPECT_GE(lanes_crossing_centre, 10);  // every lane crosses the plume's axis y = 0
}

TEST(FindPlume, TurnsBackDownFlowAtTheUpFlowEdge) {
  FindPlumePlanner p;
  ASSERT_EQ(p.configure(FindPlumeParams{}, {{0, -50}, {100, 50}}), Status::kOk);
  p.start({10, 0}, kPi);
  double min_x = 1e9, x_after = 0;
  for (int i = 0; i < 8; ++i) {
    min_x = std::min(min_x, p.current().x);
    p.advance();
  }
  for (int i = 0; i < 8; ++i) p.advance();
  x_after = p.current().x;
  EXPECT_NEAR(min_x, 5.0, 1e-9);
  EXPECT_GT(x_after, 20.0);
}

TEST(FindPlume, SquareToAreaRunsTheLanesAlongTheAreasOwnAxes) {
  FindPlumeParams params;
  params.square_to_area = true;
  FindPlumePlanner p;
  ASSERT_EQ(p.configure(params, {{0, -50}, {100, 50}}), Status::kOk);
  p.start({95, 35}, kPi - 0.6);  // up-flow 34 deg off -x: the nearest axis is -x
  // Lanes across the flow are then lines of constant x, stepping toward -x.
  const Vec2 lane_end = p.current();
  p.advance();
  const Vec2 next_lane = p.current();
  EXPECT_NEAR(lane_end.x, 95.0, 1e-9);
  EXPECT_NEAR(lane_end.y, -45.0, 1e-9);
  EXPECT_NEAR(next_lane.x, 95.0 - params.lane_spacing_m, 1e-9);
  EXPECT_NEAR(next_lane.y, -45.0, 1e-9);

  // Without it the lanes lie across the up-flow direction itself: x changes along a lane.
  FindPlumePlanner skewed;
  ASSERT_EQ(skewed.configure(FindPlumeParams{}, {{0, -50}, {100, 50}}), Status::kOk);
  skewed.start({95, 35}, kPi - 0.6);
  const Vec2 a = skewed.current();
  skewed.advance();
  skewed.advance();
  const Vec2 b = skewed.current();
  EXPECT_GT(std::abs(a.x - b.x), 10.0);
}

// Flow toward +x, the search started at (95, 35): the first lane runs toward y = -45.
struct FocusedSearch : ::testing::Test {
  FindPlumeParams params;
  FindPlumePlanner planner;
  void SetUp() override {
    params.focus_half_width_m = 20.0;
    params.focus_widen_m = 10.0;
    ASSERT_EQ(planner.configure(params, {{0, -50}, {100, 50}}), Status::kOk);
    planner.start({95, 35}, kPi);
  }
};

TEST_F(FocusedSearch, ATraceNarrowsTheLanesAroundItAndClimbsUpFlowFromIt) {
  planner.focus({70, 10});
  EXPECT_TRUE(planner.focused());
  EXPECT_EQ(planner.traces(), 1u);
  // The lane under way now ends 20 m past the trace instead of at the area's edge ...
  EXPECT_NEAR(planner.current().x, 70.0, 1e-9);
  EXPECT_NEAR(planner.current().y, 10.0 - 20.0, 1e-9);
  // ... the next lane is one step up-flow of the trace ...
  planner.advance();
  EXPECT_NEAR(planner.current().x, 70.0 - params.lane_spacing_m, 1e-9);
  // ... and, flown without a new trace, reaches 10 m farther to the other side.
  planner.advance();
  EXPECT_NEAR(planner.current().x, 70.0 - params.lane_spacing_m, 1e-9);
  EXPECT_NEAR(planner.current().y, 10.0 + 30.0, 1e-9);
}

TEST_F(FocusedSearch, LanesWithoutTracesWidenTheBandBackToTheWholeArea) {
  planner.focus({70, 10});
  // The band is centred on y = 10: it spans the area's lanes (|y| <= 45) at 55 m half-width,
  // after four more lanes.
  for (int lane = 0; lane < 3; ++lane) {
    planner.advance();
    planner.advance();
    EXPECT_TRUE(planner.focused()) << lane;
  }
  planner.advance();
  planner.advance();
  EXPECT_FALSE(planner.focused());
  const double y = planner.current().y;
  EXPECT_NEAR(std::abs(y), 45.0, 1e-9);  // an edge of the area again
}

TEST_F(FocusedSearch, ATraceWhileSteppingBetweenLanesStartsTheNextLaneFromIt) {
  planner.advance();  // at the lane's end (95, -45): stepping up-flow along the edge
  planner.focus({88, -44});
  // The lane from the trace runs back across, to 20 m on the other side of it.
  EXPECT_NEAR(planner.current().x, 88.0, 1e-9);
  EXPECT_NEAR(planner.current().y, -44.0 + 20.0, 1e-9);
}

TEST_F(FocusedSearch, ANonFiniteTraceIsIgnoredAndANewSearchForgetsTheFocus) {
  planner.focus({std::nan(""), 0});
  EXPECT_FALSE(planner.focused());
  EXPECT_EQ(planner.traces(), 0u);
  EXPECT_EQ(planner.traces_rejected_non_finite(), 1u);
  planner.focus({70, 10});
  planner.start({95, 35}, kPi);
  EXPECT_FALSE(planner.focused());
  EXPECT_NEAR(planner.current().y, -45.0, 1e-9);
}

// Flow toward +x (up-flow -x), a suspected source at (20, 5), two passes through it.
struct SuspectedSourceSearch : ::testing::Test {
  FindPlumeParams params;
  FindPlumePlanner planner;
  void SetUp() override {
    params.go_to_suspected_source = true;
    params.suspected_source_m = {20, 5};
    params.suspected_source_passes = 2;
    params.suspected_source_every_search = true;
    ASSERT_EQ(planner.configure(params, {{0, -50}, {100, 50}}), Status::kOk);
    planner.start({95, 35}, kPi);
  }
};

TEST_F(SuspectedSourceSearch, FliesLegsAcrossTheFlowThroughItThenLaysTheLanesFromIt) {
  EXPECT_TRUE(planner.approaching_suspected_source());
  EXPECT_EQ(planner.suspected_source_passes_left(), 2u);
  expect_at(planner.current(), {20, 5});
  planner.advance();  // the first pass
  EXPECT_EQ(planner.suspected_source_passes_left(), 1u);
  // Out across the flow (flow along x: along y), suspected_source_cast_m to the roomier side
  // (y = 5 is nearer the area's +y edge) ...
  expect_at(planner.current(), {20, 5 - params.suspected_source_cast_m});
  planner.advance();
  EXPECT_EQ(planner.suspected_source_passes_left(), 1u);  // leaving it is no pass
  // ... and the leg back across through it to as far on the other side: the second pass.
  expect_at(planner.current(), {20, 5 + params.suspected_source_cast_m});
  planner.advance();
  EXPECT_FALSE(planner.approaching_suspected_source());
  EXPECT_EQ(planner.suspected_source_passes_left(), 0u);
  // The first lane crosses the flow through the suspected source (x = 20), toward the side
  // of the area farther from it (y = -45), then steps up-flow as any search.
  expect_at(planner.current(), {20, -45});
  planner.advance();
  expect_at(planner.current(), {20 - params.lane_spacing_m, -45});
  EXPECT_EQ(planner.legs(), 4u);
}

TEST_F(SuspectedSourceSearch, EachLegEndsOnTheOtherSide) {
  params.suspected_source_passes = 4;
  ASSERT_EQ(planner.configure(params, {{0, -50}, {100, 50}}), Status::kOk);
  planner.start({95, 35}, kPi);
  planner.advance();
  for (const double side : {-1.0, 1.0, -1.0, 1.0}) {
    ASSERT_TRUE(planner.approaching_suspected_source());
    expect_at(planner.current(), {20, 5 + side * params.suspected_source_cast_m});
    planner.advance();
  }
  EXPECT_FALSE(planner.approaching_suspected_source());
}

TEST(FindPlume, SuspectedSourceLegsLieAcrossTheFlowWhateverItsDirection) {
  FindPlumeParams params;
  params.go_to_suspected_source = true;
  params.suspected_source_m = {50, 0};
  params.suspected_source_passes = 3;
  FindPlumePlanner p;
  ASSERT_EQ(p.configure(params, {{0, -50}, {100, 50}}), Status::kOk);
  const double upflow = kPi - 0.6;
  p.start({95, 35}, upflow);
  p.advance();
  for (int leg = 0; leg < 2; ++leg) {
    const Vec2 d = p.current() - Vec2{50, 0};
    EXPECT_NEAR(cpt::hal::norm(d), params.suspected_source_cast_m, 1e-9) << leg;
    EXPECT_NEAR(cpt::hal::dot(d, unit(upflow)), 0.0, 1e-9) << leg;  // across the flow
    p.advance();
  }
}

// A source's plume begins at it: the legs can cross it some metres down-flow instead, along
// the flow estimate the search starts with, and still lie across that flow.
TEST(FindPlume, SuspectedSourceLegsCanCrossThePlumeDownFlowOfThePoint) {
  FindPlumeParams params;
  params.go_to_suspected_source = true;
  params.suspected_source_m = {50, 0};
  params.suspected_source_passes = 3;
  params.suspected_source_downflow_m = 2.5;
  FindPlumePlanner p;
  ASSERT_EQ(p.configure(params, {{0, -50}, {100, 50}}), Status::kOk);
  const double upflow = kPi - 0.6;
  p.start({95, 35}, upflow);
  const Vec2 crossed = Vec2{50, 0} - 2.5 * unit(upflow);
  expect_at(p.current(), crossed);
  p.advance();
  for (int leg = 0; leg < 2; ++leg) {
    const Vec2 d = p.current() - crossed;
    EXPECT_NEAR(cpt::hal::norm(d), params.suspected_source_cast_m, 1e-9) << leg;
    EXPECT_NEAR(cpt::hal::dot(d, unit(upflow)), 0.0, 1e-9) << leg;
    p.advance();
  }
  // Still kept inside the lanes' area: a point at its up-flow edge, moved down-flow, stays
  // where it is when the flow runs the other way (it would leave the area).
  params.edge_margin_m = 12.5;
  params.suspected_source_m = {12.5, 0};
  ASSERT_EQ(p.configure(params, {{0, -50}, {100, 50}}), Status::kOk);
  p.start({95, 35}, 0.0);  // flow toward -x: down-flow is -x, outside the lanes' area
  expect_at(p.current(), {12.5, 0});
  for (const double bad : {-0.1, 1000.5, std::nan("")}) {
    params.suspected_source_downflow_m = bad;
    EXPECT_EQ(params.validate(), Status::kInvalidArgument) << bad;
  }
}

TEST_F(SuspectedSourceSearch, TracesOnTheWayAreCountedButDoNotDivertIt) {
  planner.focus({70, 10});
  EXPECT_EQ(planner.traces(), 1u);
  EXPECT_FALSE(planner.focused());
  expect_at(planner.current(), {20, 5});
}

TEST_F(SuspectedSourceSearch, EverySearchStartsWithTheApproachAgain) {
  for (int i = 0; i < 3; ++i) planner.advance();
  ASSERT_FALSE(planner.approaching_suspected_source());
  planner.start({40, 0}, kPi);  // a search after a failed cast
  EXPECT_TRUE(planner.approaching_suspected_source());
  expect_at(planner.current(), {20, 5});
}

TEST_F(SuspectedSourceSearch, WithoutEverySearchOnlyTheMissionsFirstSearchGoesThere) {
  params.suspected_source_every_search = false;
  ASSERT_EQ(planner.configure(params, {{0, -50}, {100, 50}}), Status::kOk);
  planner.start({95, 35}, kPi);
  EXPECT_TRUE(planner.approaching_suspected_source());
  // Interrupted by a detection; the search after the failed cast flies lanes from the cast.
  planner.start({40, 0}, kPi);
  EXPECT_FALSE(planner.approaching_suspected_source());
  EXPECT_NEAR(planner.current().x, 40.0, 1e-9);
  // A new configuration (a new mission) goes there first again.
  ASSERT_EQ(planner.configure(params, {{0, -50}, {100, 50}}), Status::kOk);
  planner.start({95, 35}, kPi);
  EXPECT_TRUE(planner.approaching_suspected_source());
}

TEST_F(SuspectedSourceSearch, ANewConfigurationEndsTheApproach) {
  params.go_to_suspected_source = false;
  ASSERT_EQ(planner.configure(params, {{0, -50}, {100, 50}}), Status::kOk);
  EXPECT_FALSE(planner.approaching_suspected_source());
  EXPECT_EQ(planner.suspected_source_passes_left(), 0u);
}

TEST(FindPlume, ASuspectedSourceMustBeFiniteInTheAreaAndPassedAtLeastOnce) {
  FindPlumeParams params;
  params.go_to_suspected_source = true;
  for (const int passes : {0, FindPlumeParams::kMaxSuspectedSourcePasses + 1}) {
    params.suspected_source_passes = static_cast<std::uint8_t>(passes);
    EXPECT_EQ(params.validate(), Status::kInvalidArgument) << passes;
  }
  params.suspected_source_passes = FindPlumeParams::kMaxSuspectedSourcePasses;
  EXPECT_EQ(params.validate(), Status::kOk);
  for (const double bad : {0.0, -1.0, 1001.0, std::nan("")}) {
    params.suspected_source_cast_m = bad;
    EXPECT_EQ(params.validate(), Status::kInvalidArgument) << bad;
  }
  params.suspected_source_cast_m = 20.0;
  params.suspected_source_m = {std::nan(""), 0};
  EXPECT_EQ(params.validate(), Status::kInvalidArgument);
  // Outside the area: refused when the search would go there, ignored when it would not.
  FindPlumePlanner p;
  params.suspected_source_m = {101, 0};
  EXPECT_EQ(p.configure(params, {{0, -50}, {100, 50}}), Status::kInvalidArgument);
  params.go_to_suspected_source = false;
  EXPECT_EQ(p.configure(params, {{0, -50}, {100, 50}}), Status::kOk);
}

TEST(FindPlume, ALegEndNearAnEdgeIsBroughtInAlongItsLegNotClampedOffIt) {
  FindPlumeParams params;
  params.go_to_suspected_source = true;
  params.suspected_source_m = {50, -40};  // 5 m from the lanes' edge y = -45
  params.suspected_source_passes = 3;
  FindPlumePlanner p;
  ASSERT_EQ(p.configure(params, {{0, -50}, {100, 50}}), Status::kOk);
  const double upflow = kPi - 0.6;  // legs run 34 deg off the y axis
  p.start({95, 35}, upflow);
  p.advance();
  double shortest = 1e9;
  for (int leg = 0; leg < 2; ++leg) {
    const Vec2 end = p.current();
    EXPECT_GE(end.y, -45.0 - 1e-9) << leg;
    // On the line across the flow through the point, however short the leg on that side.
    EXPECT_NEAR(cpt::hal::dot(end - Vec2{50, -40}, unit(upflow)), 0.0, 1e-9) << leg;
    shortest = std::min(shortest, cpt::hal::norm(end - Vec2{50, -40}));
    p.advance();
  }
  EXPECT_NEAR(shortest, 5.0 / std::cos(0.6), 1e-9);  // to the edge along the leg
}

TEST(FindPlume, ASuspectedSourceInTheEdgeBandIsFlownWhereTheLanesMayGo) {
  FindPlumeParams params;
  params.go_to_suspected_source = true;
  params.suspected_source_m = {100, -50};  // the area's corner: in it
  params.suspected_source_passes = 4;
  FindPlumePlanner p;
  ASSERT_EQ(p.configure(params, {{0, -50}, {100, 50}}), Status::kOk);
  p.start({95, 35}, kPi);
  // Clamped edge_margin_m (5 m) inside, as the lanes are ...
  expect_at(p.current(), {95, -45});
  // ... and every leg still suspected_source_cast_m long: the side with no room ends on the
  // point itself, so no waypoint repeats the one before (which would count a pass unflown).
  Vec2 previous = p.current();
  p.advance();
  for (int leg = 0; leg < 4; ++leg) {
    const Vec2 w = p.current();
    EXPECT_GE(w.x, 5.0 - 1e-9) << leg;
    EXPECT_LE(w.x, 95.0 + 1e-9) << leg;
    EXPECT_GE(w.y, -45.0 - 1e-9) << leg;
    EXPECT_LE(w.y, 45.0 + 1e-9) << leg;
    EXPECT_NEAR(cpt::hal::norm(w - previous), params.suspected_source_cast_m, 1e-9) << leg;
    previous = w;
    p.advance();
  }
  EXPECT_FALSE(p.approaching_suspected_source());
}

TEST(FindPlume, RejectsBadParametersAndTooSmallAreas) {
  FindPlumePlanner p;
  FindPlumeParams params;
  params.lane_spacing_m = 0;
  EXPECT_EQ(p.configure(params, {{0, 0}, {100, 100}}), Status::kInvalidArgument);
  EXPECT_EQ(p.configure(FindPlumeParams{}, {{0, 0}, {8, 100}}), Status::kInvalidArgument);
  for (const double bad : {-1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    params = {};
    params.trace_threshold = bad;
    EXPECT_EQ(params.validate(), Status::kInvalidArgument) << bad;
    params = {};
    params.focus_widen_m = bad;
    EXPECT_EQ(params.validate(), Status::kInvalidArgument) << bad;
  }
  params = {};
  params.focus_half_width_m = 0.0;
  EXPECT_EQ(params.validate(), Status::kInvalidArgument);
}

// A mission's points lie within kMaxCoordinate_m (1000 km) of the origin: beyond that an
// area's width or a lane's projection can overflow (an area of +-1.5e308 m sent the lanes to
// -1.5e308), and finiteness alone does not catch it.
TEST(FindPlume, AnAreaOrASuspectedSourceBeyondReachIsRefused) {
  EXPECT_EQ(kMaxCoordinate_m, 1e6);
  EXPECT_TRUE(within_reach({kMaxCoordinate_m, -kMaxCoordinate_m}));
  EXPECT_FALSE(within_reach({std::nextafter(kMaxCoordinate_m, 2e6), 0.0}));
  EXPECT_FALSE(within_reach({0.0, -1.5e308}));
  EXPECT_FALSE(within_reach({std::nan(""), 0.0}));
  FindPlumePlanner p;
  const FindPlumeParams params;
  for (const double far : {1.0000001e6, 1.5e308}) {
    EXPECT_EQ(p.configure(params, {{-far, -far}, {far, far}}), Status::kInvalidArgument) << far;
    EXPECT_EQ(p.configure(params, {{0, -50}, {far, 50}}), Status::kInvalidArgument) << far;
    EXPECT_EQ(p.configure(params, {{-far, -50}, {100, 50}}), Status::kInvalidArgument) << far;
    FindPlumeParams suspect;
    suspect.suspected_source_m = {0, -far};
    EXPECT_EQ(suspect.validate(), Status::kInvalidArgument) << far;
  }
  FindPlumeParams at_edge;
  at_edge.suspected_source_m = {kMaxCoordinate_m, -kMaxCoordinate_m};
  EXPECT_EQ(at_edge.validate(), Status::kOk);
  // The largest area there is: every waypoint of a search across it is finite and inside it.
  const Rect largest{{-kMaxCoordinate_m, -kMaxCoordinate_m}, {kMaxCoordinate_m, kMaxCoordinate_m}};
  ASSERT_EQ(p.configure(params, largest), Status::kOk);
  p.start({kMaxCoordinate_m, 0.0}, 0.7);
  for (int i = 0; i < 20; ++i) {
    const Vec2 w = p.current();
    EXPECT_TRUE(within_reach(w)) << i << ": " << w.x << ", " << w.y;
    p.advance();
  }
}

TEST(Geofence, ContainsTheAreaAndHomeAndClampsEverythingElse) {
  Geofence g;
  ASSERT_EQ(g.configure({{0, -50}, {100, 50}}, {110, 40}, 5), Status::kOk);
  EXPECT_TRUE(g.contains({110, 40}));
  EXPECT_TRUE(g.contains({0, -50}));
  EXPECT_FALSE(g.contains({120, 0}));
  EXPECT_EQ(g.clamp({50, 0}), (Vec2{50, 0}));
  EXPECT_EQ(g.clamps(), 0u);
  EXPECT_EQ(g.clamp({500, -500}), (Vec2{115, -55}));
  EXPECT_EQ(g.clamps(), 1u);
  EXPECT_EQ(g.configure({{0, 0}, {0, 10}}, {0, 0}, 1), Status::kInvalidArgument);
  EXPECT_EQ(g.configure({{0, 0}, {10, 10}}, {0, 0}, -1), Status::kInvalidArgument);
}

TEST(WaypointFollower, SteersAtTheGoalAndAcceptsItInsideTheRadius) {
  WaypointFollower f;
  ASSERT_EQ(f.configure(WaypointParams{}), Status::kOk);
  f.set_goal({10, 10});
  bool reached = true;
  EXPECT_NEAR(f.heading({0, 0}, reached), kPi / 4, 1e-12);
  EXPECT_FALSE(reached);
  (void)f.heading({8, 8}, reached);
  EXPECT_TRUE(reached);
}

// The passing radius may equal the acceptance radius but not be smaller; both are finite and
// the acceptance radius positive.
TEST(WaypointParams, ValidationRefusesEachBadRadiusAndAcceptsTheBoundaries) {
  const auto radii = [](double acceptance, double passing) {
    WaypointParams p;
    p.acceptance_radius_m = acceptance;
    p.passing_radius_m = passing;
    return p.validate();
  };
  EXPECT_EQ(WaypointParams{}.validate(), Status::kOk);
  EXPECT_EQ(radii(4.0, 4.0), Status::kOk);
  EXPECT_EQ(radii(4.0, std::nextafter(4.0, 0.0)), Status::kInvalidArgument);
  EXPECT_EQ(radii(1e-9, 12.0), Status::kOk);
  EXPECT_EQ(radii(0.0, 12.0), Status::kInvalidArgument);
  EXPECT_EQ(radii(-1.0, 12.0), Status::kInvalidArgument);
  const double nan = std::nan("");
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(radii(nan, 12.0), Status::kInvalidArgument);
  EXPECT_EQ(radii(inf, inf), Status::kInvalidArgument);
  EXPECT_EQ(radii(4.0, nan), Status::kInvalidArgument);
  EXPECT_EQ(radii(4.0, inf), Status::kInvalidArgument);
}

TEST(WaypointFollower, ARefusedConfigurationKeepsTheRadiiInUse) {
  WaypointFollower f;
  WaypointParams tight;
  tight.acceptance_radius_m = 2.0;
  tight.passing_radius_m = 2.0;
  ASSERT_EQ(f.configure(tight), Status::kOk);
  WaypointParams bad;
  bad.acceptance_radius_m = 10.0;  // would accept the goal below from 3 m
  bad.passing_radius_m = 5.0;      // but passes it closer than it accepts it
  EXPECT_EQ(f.configure(bad), Status::kInvalidArgument);
  f.set_goal({0, 0});
  bool reached = true;
  (void)f.heading({3, 0}, reached);
  EXPECT_FALSE(reached);  // still the 2 m radius
  (void)f.heading({1.5, 0}, reached);
  EXPECT_TRUE(reached);
}

// The application sets the goal on every control step: setting the same goal again must not
// forget how close the vehicle came, or a goal passed within the passing radius would never
// be accepted.
TEST(WaypointFollower, TheSameGoalAgainKeepsTheClosestApproachAndANewOneForgetsIt) {
  WaypointFollower f;
  ASSERT_EQ(f.configure(WaypointParams{}), Status::kOk);
  f.set_goal({0, 0});
  bool reached = true;
  (void)f.heading({8, 0}, reached);  // 8 m: inside the 12 m passing radius, outside 4 m
  EXPECT_FALSE(reached);
  f.set_goal({0, 0});
  EXPECT_EQ(f.goal(), (Vec2{0, 0}));
  (void)f.heading({9, 0}, reached);  // receding from 8 m: passed
  EXPECT_TRUE(reached);
  // The same approach, but the goal moved in between: the 8 m belonged to the old goal.
  WaypointFollower g;
  ASSERT_EQ(g.configure(WaypointParams{}), Status::kOk);
  g.set_goal({0, 0});
  (void)g.heading({8, 0}, reached);
  g.set_goal({0, 0.25});
  EXPECT_TRUE(g.has_goal());
  (void)g.heading({9, 0}, reached);
  EXPECT_FALSE(reached);
}

TEST(WaypointFollower, AcceptsAGoalItPassesCloseByInsteadOfCirclingIt) {
  WaypointFollower f;
  ASSERT_EQ(f.configure(WaypointParams{}), Status::kOk);
  f.set_goal({0, 0});
  bool reached = false;
  // Passes 8 m abeam of the goal, outside the 4 m acceptance radius.
  for (double x = -30; x <= 30 && !reached; x += 0.5) (void)f.heading({x, 8}, reached);
  EXPECT_TRUE(reached);
  // One that passes far away is not accepted.
  f.set_goal({0, 100});
  reached = false;
  for (double x = -30; x <= 30; x += 0.5) {
    (void)f.heading({x, 60}, reached);
    EXPECT_FALSE(reached);
  }
}

}  // namespace
