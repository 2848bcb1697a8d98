// The wind field: interpolation, the solver on known fields, stability, time handling.
#include "host_sim/plume/wind_field.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "host_sim/plume/filament_field.hpp"
#include "host_sim/random/rng.hpp"
#include "plume_test_support.hpp"

namespace cpt::sim {
namespace {

hal::Vec2 linear_field(double x, double y) {
  return {0.7 + 0.013 * x - 0.021 * y, -0.2 + 0.004 * x + 0.017 * y};
}

TEST(WindField, GridCoversTheAreaAndHome) {
  const WindField w(PlumeParams{}, 1);
  EXPECT_EQ(w.nx(), 25);  // 0 .. 120 m every 5 m
  EXPECT_EQ(w.ny(), 21);  // -50 .. 50 m
  EXPECT_EQ(w.node_x(0), 0.0);
  EXPECT_EQ(w.node_x(w.nx() - 1), 120.0);
  EXPECT_EQ(w.node_y(0), -50.0);
  EXPECT_EQ(w.node_y(w.ny() - 1), 50.0);
}

TEST(WindField, BilinearInterpolationIsExactOnLinearFields) {
  WindField w(PlumeParams{}, 1);
  w.set_field_for_test(linear_field);
  Xoshiro256pp rng(3);
  for (int k = 0; k < 1000; ++k) {
    const double x = 120.0 * rng.uniform();
    const double y = -50.0 + 100.0 * rng.uniform();
    const hal::Vec2 got = w.velocity_at(x, y);
    const hal::Vec2 want = linear_field(x, y);
    ASSERT_NEAR(got.x, want.x, 1e-12) << x << ", " << y;
    ASSERT_NEAR(got.y, want.y, 1e-12) << x << ", " << y;
  }
  // Also the bilinear term x*y, and exactly at the nodes.
  w.set_field_for_test([](double x, double y) { return hal::Vec2{1e-3 * x * y, 0.5}; });
  EXPECT_NEAR(w.velocity_at(12.5, 7.5).x, 1e-3 * 12.5 * 7.5, 1e-12);
  EXPECT_NEAR(w.velocity_at(15.0, -20.0).x, 1e-3 * 15.0 * -20.0, 1e-12);
}

TEST(WindField, OutsideTheGridTheNearestEdgePointsValue) {
  WindField w(PlumeParams{}, 1);
  w.set_field_for_test(linear_field);
  const hal::Vec2 east = w.velocity_at(500.0, 10.0);
  EXPECT_NEAR(east.x, linear_field(120.0, 10.0).x, 1e-12);
  EXPECT_NEAR(east.y, linear_field(120.0, 10.0).y, 1e-12);
  const hal::Vec2 corner = w.velocity_at(-30.0, -80.0);
  EXPECT_NEAR(corner.x, linear_field(0.0, -50.0).x, 1e-12);
  EXPECT_TRUE(hal::is_finite(w.velocity_at(1e300, -1e300)));
}

// A position that is not a number has no nearest edge point: it is refused, not clamped
// through an undefined cast into an index.
TEST(WindField, APositionThatIsNotFiniteIsRefused) {
  const WindField w(PlumeParams{}, 1);
  EXPECT_THROW((void)w.velocity_at(std::nan(""), 0.0), std::invalid_argument);
  EXPECT_THROW((void)w.velocity_at(0.0, INFINITY), std::invalid_argument);
}

TEST(WindField, TheFilamentsSingleFloatInterpolationAgrees) {
  // One filament per probe point, no dispersion: one step moves it by exactly u(x) dt, with
  // u from the single-precision view (float rounding: 1e-5 m/s allowed).
  PlumeParams p = test::quiet_params();
  WindField w(p, 1);
  w.set_field_for_test(linear_field);
  p.source_m = {37.3, -12.9};
  FilamentField f(p, 1);
  f.step(w.view(), 1e-6);  // releases the first filament at the source
  ASSERT_EQ(f.size(), 1u);
  const double x0 = f.x()[0];
  const double y0 = f.y()[0];
  const double dt = 0.5;
  f.step(w.view(), dt);
  const hal::Vec2 u = linear_field(x0, y0);
  EXPECT_NEAR((f.x()[0] - x0) / dt, u.x, 1e-5);
  EXPECT_NEAR((f.y()[0] - y0) / dt, u.y, 1e-5);
}

TEST(WindField, WithoutNoiseAUniformFieldStaysUniform) {
  PlumeParams p;
  p.meander.gain = 0.0;
  p.mean_flow_dir_rad = 0.3;
  WindField w(p, 1);
  w.advance_to(100.0 * test::kTimeScale);
  for (int j = 0; j < w.ny(); ++j) {
    for (int i = 0; i < w.nx(); ++i) {
      ASSERT_NEAR(w.node(i, j).x, std::cos(0.3), 1e-12);
      ASSERT_NEAR(w.node(i, j).y, std::sin(0.3), 1e-12);
    }
  }
}

TEST(WindField, TheSolverKeepsAFieldWhoseTermsAllVanish) {
  // u = 0 and v = 0.01 x: no advection (u = 0, dv/dy = 0) and no diffusion (linear), so the
  // interior must not move; a wrong stencil index or sign would change it.
  PlumeParams p;
  WindField w(p, 1);
  w.set_field_for_test([](double x, double) { return hal::Vec2{0.0, 0.01 * x}; });
  w.advance_to(20.0);
  for (int j = 0; j < w.ny(); ++j) {
    for (int i = 0; i < w.nx(); ++i) {
      ASSERT_NEAR(w.node(i, j).y, 0.01 * w.node_x(i), 1e-12);
      ASSERT_NEAR(w.node(i, j).x, 0.0, 1e-12);
    }
  }
}

TEST(WindField, StaysFiniteAndBoundedOver1000sOfLargeMeander) {
  WindField w(paper_scenario(Meander::kLarge), 17);
  double worst = 0.0;
  const double end = 1000.0 * test::kTimeScale;
  for (double t = 1.0; t <= end; t += 1.0) {
    w.advance_to(t);
    for (int j = 0; j < w.ny(); ++j) {
      for (int i = 0; i < w.nx(); ++i) {
        const hal::Vec2 v = w.node(i, j);
        ASSERT_TRUE(hal::is_finite(v)) << "t = " << t;
        worst = std::max(worst, hal::norm(v));
      }
    }
  }
  // Boundary noise std 1.41 m/s per component: 10 m/s would be about 5 sigma per component.
  EXPECT_LT(worst, 10.0);
  EXPECT_EQ(w.solver_steps(), static_cast<std::uint64_t>(std::llround(end / 0.05)));
}

TEST(WindField, StaysFiniteInTheRunWhoseGustOnceOutranTheGrid) {
  // Run 153 of campaign seed 4: with centred differences everywhere a 3.5 m/s gust steepened
  // into a front thinner than the 5 m grid and the field overflowed at t = 20.8 s.
  WindField w(paper_scenario(Meander::kLarge), 16935223386449805057ull);
  double worst = 0.0;
  for (double t = 1.0; t <= 60.0; t += 1.0) {
    ASSERT_NO_THROW(w.advance_to(t)) << "t = " << t;
    for (int j = 0; j < w.ny(); ++j) {
      for (int i = 0; i < w.nx(); ++i) worst = std::max(worst, hal::norm(w.node(i, j)));
    }
  }
  EXPECT_LT(worst, 10.0);
}

TEST(WindField, AFastFieldGainsNoNewExtremes) {
  // 4.5 m/s water running into 1.5 m/s water: a front (a shock of the Burgers-like system)
  // at cell Peclet numbers |u| dx / (Kx/2) of 3 to 9, where centred differences overshoot.
  // The hybrid scheme turns to upwind there, which is monotone: the field stays between its
  // initial extremes while the front moves down-flow.
  PlumeParams p;
  WindField w(p, 1);
  w.set_field_for_test([](double x, double) { return hal::Vec2{x < 40.0 ? 4.5 : 1.5, 0.0}; });
  for (double t = 0.5; t <= 20.0; t += 0.5) {
    w.advance_to(t);
    for (int j = 0; j < w.ny(); ++j) {
      for (int i = 0; i < w.nx(); ++i) {
        ASSERT_GE(w.node(i, j).x, 1.5 - 1e-9) << "t = " << t << " node " << i << "," << j;
        ASSERT_LE(w.node(i, j).x, 4.5 + 1e-9) << "t = " << t << " node " << i << "," << j;
        ASSERT_NEAR(w.node(i, j).y, 0.0, 1e-12);
      }
    }
  }
}

TEST(WindField, SubStepsWhenTheStabilityLimitAsksForIt) {
  PlumeParams p;
  p.diffusivity_x_m2_s = 200.0;  // diffusion number limit: 0.5 / (2 * 100 / 25) = 0.0625 s
  p.diffusivity_y_m2_s = 200.0;
  p.wind_step_s = 0.5;
  WindField w(p, 1);
  EXPECT_LT(w.max_stable_step_s(), 0.0625);
  w.advance_to(50.0 * test::kTimeScale);
  EXPECT_GE(w.solver_substeps(), 9 * w.solver_steps());  // ceil(0.5 / (0.9 * 0.0625)) = 9
  for (int j = 0; j < w.ny(); ++j) {
    for (int i = 0; i < w.nx(); ++i) ASSERT_TRUE(hal::is_finite(w.node(i, j)));
  }
}

TEST(WindField, TheWindDoesNotDependOnHowTimeIsSampled) {
  // The solver runs on its own clock: reaching t in steps of 0.01 s or 0.07 s or at once gives
  // the same field, bit for bit.
  const PlumeParams p = paper_scenario(Meander::kLarge);
  WindField a(p, 5);
  WindField b(p, 5);
  WindField c(p, 5);
  const double end = 30.0;
  for (int k = 1; k <= 3000; ++k) a.advance_to(0.01 * k);
  for (int k = 1; 0.07 * k < end; ++k) b.advance_to(0.07 * k);
  b.advance_to(end);
  c.advance_to(end);
  for (int j = 0; j < p.area_y_max_m; j += 7) {
    EXPECT_EQ(a.velocity_at(40.0, j).x, c.velocity_at(40.0, j).x);
    EXPECT_EQ(b.velocity_at(40.0, j).y, c.velocity_at(40.0, j).y);
  }
}

TEST(WindField, VelocityIsInterpolatedLinearlyInTimeBetweenSolverStates) {
  const PlumeParams p = paper_scenario(Meander::kLarge);
  WindField a(p, 8);
  WindField b(p, 8);
  WindField c(p, 8);
  a.advance_to(10.0);
  b.advance_to(10.05);
  c.advance_to(10.02);
  const hal::Vec2 va = a.velocity_at(30, 5), vb = b.velocity_at(30, 5), vc = c.velocity_at(30, 5);
  EXPECT_NEAR(vc.x, 0.6 * va.x + 0.4 * vb.x, 1e-12);
  EXPECT_NEAR(vc.y, 0.6 * va.y + 0.4 * vb.y, 1e-12);
}

TEST(WindField, TheTideTurnsTheMeanFlowAndTheBoundary) {
  PlumeParams p;
  p.meander.gain = 0.0;
  p.tide_rotation_rad_s = 2.0 * std::numbers::pi / 600.0;  // a turn in 10 minutes
  WindField w(p, 1);
  w.advance_to(150.0);
  const hal::Vec2 m = w.mean_flow();
  EXPECT_NEAR(m.x, 0.0, 1e-9);  // a quarter turn: toward +y
  EXPECT_NEAR(m.y, 1.0, 1e-9);
  // Boundary nodes follow at once (within one solver step of 0.05 s); the interior follows.
  EXPECT_NEAR(w.node(0, 0).y, 1.0, 1e-3);
  EXPECT_GT(w.velocity_at(50.0, 0.0).y, 0.5);
}

TEST(WindField, TheSeedDecidesTheMeander) {
  const PlumeParams p = paper_scenario(Meander::kLarge);
  WindField a(p, 21), b(p, 21), c(p, 22);
  a.advance_to(20.0);
  b.advance_to(20.0);
  c.advance_to(20.0);
  EXPECT_EQ(a.velocity_at(50, 0).x, b.velocity_at(50, 0).x);
  EXPECT_NE(a.velocity_at(50, 0).x, c.velocity_at(50, 0).x);
}

TEST(WindField, RefusesToGoBackInTime) {
  WindField w(PlumeParams{}, 1);
  w.advance_to(1.0);
  EXPECT_THROW(w.advance_to(0.5), std::invalid_argument);
}

}  // namespace
}  // namespace cpt::sim
