// Guidance: the cloverleaf's geometry, the lawn-mower search, the waypoint follower and the
// geofence.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "firmware/guidance/angles.hpp"
#include "firmware/guidance/cloverleaf_planner.hpp"
#include "firmware/guidance/find_plume_planner.hpp"
#include "firmware/guidance/geofence.hpp"
#include "firmware/guidance/waypoint_follower.hpp"

namespace {

using cpt::hal::Status;
using cpt::hal::Vec2;
using namespace cpt::guidance;

constexpr double kPi = std::numbers::pi;

TEST(Angles, WrapIntoMinusPiPi) {
  EXPECT_NEAR(wrap_pi(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_pi(-3 * kPi), kPi, 1e-12);  // -pi is represented as +pi
  EXPECT_NEAR(wrap_pi(0.5), 0.5, 1e-15);
  EXPECT_NEAR(wrap_pi(2 * kPi + 0.25), 0.25, 1e-12);
  EXPECT_NEAR(wrap_pi(-kPi / 2 - 4 * kPi), -kPi / 2, 1e-12);
}

TEST(Cloverleaf, FirstLeafPointsDownFlowAndEveryLeafIsLongerThanTheTurningRadius) {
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
  EXPECT_GT(norm(out), params.turning_radius_m);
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
    p.advance();
    ASSERT_EQ(p.current(back), Status::kOk);
    EXPECT_EQ(back, (Vec2{0, 0}));
    p.advance();
    axes.push_back(std::atan2(far.y, far.x));
  }
  ASSERT_EQ(axes.size(), 4u * 3u);
  for (std::size_t i = 0; i < axes.size(); ++i) {
    EXPECT_NEAR(wrap_pi(axes[i] - (kPi / 2 + (i % 4) * kPi / 2)), 0.0, 1e-9) << i;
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
  EXPECT_NEAR(wrap_pi(axes[0] - 2 * kPi / 3), 0.0, 1e-9);  // up-flow diagonal, left
  EXPECT_NEAR(wrap_pi(axes[1] + 2 * kPi / 3), 0.0, 1e-9);  // up-flow diagonal, right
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

TEST(FindPlume, RejectsBadParametersAndTooSmallAreas) {
  FindPlumePlanner p;
  FindPlumeParams params;
  params.lane_spacing_m = 0;
  EXPECT_EQ(p.configure(params, {{0, 0}, {100, 100}}), Status::kInvalidArgument);
  EXPECT_EQ(p.configure(FindPlumeParams{}, {{0, 0}, {8, 100}}), Status::kInvalidArgument);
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
