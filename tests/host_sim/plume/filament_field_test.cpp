// Filaments without randomness, the concentration formula, the spatial index, the releases.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "host_sim/plume/plume_model.hpp"
#include "host_sim/random/rng.hpp"
#include "plume_test_support.hpp"

namespace cpt::sim {
namespace {

using test::run_for;

TEST(Filaments, WithoutNoiseTheyMoveExactlyWithTheMeanFlowAndGrowExactly) {
  PlumeParams p = test::quiet_params();
  p.mean_flow_dir_rad = 0.2;
  PlumeModel m(p, 1);
  run_for(m, 60.0);
  const FilamentField& f = m.filaments();
  ASSERT_EQ(f.size(), 300u);  // 5 per second, none has left yet (60 m at most)
  const double t = m.time_s();
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double age = t - f.release_time_s()[i];
    // float positions: rounding of about 2e-6 m per step, i.e. at most 1e-2 m in 6000 steps.
    ASSERT_NEAR(f.x()[i], 10.0 + std::cos(0.2) * age, 1e-2) << i;
    ASSERT_NEAR(f.y()[i], std::sin(0.2) * age, 1e-2) << i;
    ASSERT_EQ(f.z()[i], 0.0f);
    // R^2 = R0^2 + gamma * age, in double.
    ASSERT_NEAR(f.r_sq_m2(i), 0.001 + 0.001 * age, 1e-12) << i;
  }
  // Regular releases at k / 5 s: the oldest is 60 s old, the youngest 0.2 s or less.
  EXPECT_NEAR(t - f.release_time_s()[0], 60.0, 1e-6);
  EXPECT_NEAR(f.release_time_s()[1] - f.release_time_s()[0], 0.2, 1e-12);
}

TEST(Filaments, TheyAreRemovedWhenTheyLeaveTheArea) {
  PlumeModel m(test::quiet_params(), 1);
  run_for(m, 200.0);
  const FilamentField& f = m.filaments();
  // From x = 10 to x = 100 takes 90 s: about 450 alive, the rest removed.
  EXPECT_NEAR(static_cast<double>(f.size()), 450.0, 1.0);
  EXPECT_EQ(f.released(), f.size() + f.removed());
  for (std::size_t i = 0; i < f.size(); ++i) ASSERT_LE(f.x()[i], 100.0f);
}

TEST(Filaments, AFullArrayDropsReleasesInsteadOfGrowing) {
  PlumeParams p = test::quiet_params();
  p.max_filaments = 10;
  PlumeModel m(p, 1);
  run_for(m, 5.0);
  EXPECT_EQ(m.filaments().size(), 10u);
  EXPECT_EQ(m.filaments().dropped_releases(), m.filaments().released() - 10);
}

TEST(Filaments, PoissonReleasesHaveTheRateAndDoNotDependOnDt) {
  PlumeParams p = test::quiet_params();
  p.release_mode = ReleaseMode::kPoisson;
  p.filament_margin_m = 0.0;
  PlumeModel a(p, 3);
  PlumeModel b(p, 3);
  const double t = 80.0;
  run_for(a, t, 0.01);
  run_for(b, t, 0.005);
  // 400 expected, std 20: 4 sigma allowed.
  EXPECT_NEAR(static_cast<double>(a.filaments().released()), 5.0 * t, 80.0);
  // The arrival times come from exponential gaps, not from steps: the same for both dt.
  ASSERT_EQ(a.filaments().released(), b.filaments().released());
  for (std::size_t i = 0; i < a.filaments().size(); ++i) {
    ASSERT_EQ(a.filaments().release_time_s()[i], b.filaments().release_time_s()[i]);
  }
}

TEST(Concentration, IsTheGaussianOfOneFilament) {
  PlumeParams p = test::quiet_params();
  p.release_rate_hz = 0.01;  // one filament (at t = 0) in the first 100 s
  PlumeModel m(p, 1);
  run_for(m, 30.0);
  ASSERT_EQ(m.filaments().size(), 1u);
  const double cx = m.filaments().x()[0];
  const double r2 = 0.001 + 0.001 * 30.0;
  const double peak = 8.3e8 / (std::pow(2.0 * std::numbers::pi, 1.5) * r2 * std::sqrt(r2));
  const ChemicalField& c = m.chemistry();
  EXPECT_NEAR(c.concentration_at(cx, 0.0, 0.0) / peak, 1.0, 1e-6);
  EXPECT_NEAR(c.concentration_at(cx + 0.1, 0.0, 0.0) / peak, std::exp(-0.01 / (2 * r2)), 1e-5);
  EXPECT_NEAR(c.concentration_at(cx, 0.1, 0.05) / peak, std::exp(-0.0125 / (2 * r2)), 1e-5);
  // Beyond 5 R: nothing.
  EXPECT_EQ(c.concentration_at(cx + 5.01 * std::sqrt(r2), 0.0, 0.0), 0.0);
}

TEST(Concentration, PlaneIntegralThroughOneFilamentAndVolumeIntegralGiveQ) {
  // Over a horizontal plane through the centre the 3-D Gaussian integrates to
  // Q / (sqrt(2 pi) R); integrating those planes over depth gives Q. (Midpoint rule on a grid
  // of R / 8 over +-6 R: error far below the 1e-4 allowed.)
  PlumeParams p = test::quiet_params();
  p.release_rate_hz = 0.01;
  p.source_depth_m = 5.0;
  p.cutoff_sigmas = 7.0;
  PlumeModel m(p, 1);
  run_for(m, 20.0);
  ASSERT_EQ(m.filaments().size(), 1u);
  const double cx = m.filaments().x()[0];
  const double cy = m.filaments().y()[0];
  const double r = std::sqrt(m.filaments().r_sq_m2(0));
  const double h = r / 8.0;
  const int n = 48;
  auto plane = [&](double z) {
    double s = 0.0;
    for (int i = -n; i < n; ++i) {
      for (int j = -n; j < n; ++j) {
        s += m.chemistry().concentration_at(cx + (i + 0.5) * h, cy + (j + 0.5) * h, z);
      }
    }
    return s * h * h;
  };
  const double through = plane(5.0);
  EXPECT_NEAR(through / (8.3e8 / (std::sqrt(2.0 * std::numbers::pi) * r)), 1.0, 1e-4);
  double volume = 0.0;
  for (int k = -n; k < n; k += 2) volume += plane(5.0 + (k + 1.0) * h) * 2.0 * h;
  EXPECT_NEAR(volume / 8.3e8, 1.0, 1e-3);
}

TEST(Concentration, TheIndexGivesTheBruteForceSumAndVisitsFew) {
  PlumeModel m(paper_scenario(Meander::kLarge), 4);
  run_for(m, 150.0 * test::kTimeScale + 50.0);
  const FilamentField& f = m.filaments();
  ASSERT_GT(f.size(), 100u);
  Xoshiro256pp rng(5);
  std::size_t hits = 0;
  for (int k = 0; k < 2000; ++k) {
    // Half near a random filament (inside its cut-off), half anywhere in the area.
    double x, y;
    if (k % 2 == 0) {
      const auto i = static_cast<std::size_t>(rng.uniform() * static_cast<double>(f.size()));
      x = f.x()[i] + 0.5 * (rng.uniform() - 0.5);
      y = f.y()[i] + 0.5 * (rng.uniform() - 0.5);
    } else {
      x = 100.0 * rng.uniform();
      y = -50.0 + 100.0 * rng.uniform();
    }
    const double fast = f.concentration_at(x, y, 0.0);
    // The index must find every filament within its cut-off: the same sum as visiting all.
    const double exact = f.concentration_brute_force(x, y, 0.0, true);
    ASSERT_NEAR(fast, exact, 1e-12 * exact) << x << ", " << y;
    // And the cut-off changes little where the plume is (it drops less than exp(-12.5) =
    // 3.7e-6 of each far filament's peak; relative to the total that is small where the
    // total is large).
    const double full = f.concentration_brute_force(x, y, 0.0, false);
    if (full > 1e9) {
      ASSERT_NEAR(fast / full, 1.0, 1e-3) << x << ", " << y;
    }
    if (exact > 1e6) ++hits;
    ASSERT_LT(f.last_query_candidates(), f.size() / 2) << "the index must prune";
  }
  EXPECT_GT(hits, 500u);
  // Far from every filament the query visits nothing.
  EXPECT_EQ(f.concentration_at(-500.0, 0.0, 0.0), 0.0);
  EXPECT_EQ(f.last_query_candidates(), 0u);
}

TEST(Concentration, TheSensorsDepthMatters) {
  PlumeParams p = test::quiet_params();
  p.source_depth_m = 10.0;
  PlumeModel m(p, 1);
  run_for(m, 20.0);
  const double x = m.filaments().x()[m.filaments().size() / 2];
  const double at_depth = m.chemistry().concentration_at(x, 0.0, 10.0);
  EXPECT_GT(at_depth, 0.0);
  EXPECT_LT(m.chemistry().concentration_at(x, 0.0, 10.2), 0.5 * at_depth);
  EXPECT_EQ(m.chemistry().concentration_at(x, 0.0, 0.0), 0.0);  // 10 m above: nothing
}

TEST(Filaments, VerticalDispersionSpreadsInDepthAndStaysInTheWater) {
  PlumeParams p = test::quiet_params();
  p.source_depth_m = 2.0;
  p.vertical_dispersion_mps = 2.0;  // 0.02 m^2/s: std sqrt(0.04 t)
  PlumeModel m(p, 2);
  run_for(m, 80.0);
  const FilamentField& f = m.filaments();
  double s2 = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    ASSERT_GE(f.z()[i], 0.0f);
    const double age = m.time_s() - f.release_time_s()[i];
    if (age > 20.0 && age < 40.0) {  // 2 m std or less: the surface rarely matters
      s2 += std::pow(f.z()[i] - 2.0, 2) / (0.04 * age);
      ++n;
    }
  }
  EXPECT_NEAR(s2 / static_cast<double>(n), 1.0, 0.35);  // 100 filaments, correlated: loose
}

TEST(PlumeModel, IsAnEnvironmentAndChecksItsStep) {
  PlumeModel m(PlumeParams{}, 1);
  Environment& env = m;
  env.advance(0.01);
  EXPECT_NEAR(env.time_s(), 0.01, 1e-15);
  EXPECT_TRUE(hal::is_finite(env.flow().velocity_at(110.0, 40.0)));  // home
  EXPECT_TRUE(hal::is_finite(env.flow().velocity_at(1000.0, 1000.0)));
  EXPECT_THROW(env.advance(0.0), std::invalid_argument);
  EXPECT_THROW(env.advance(-1.0), std::invalid_argument);
  EXPECT_THROW(env.advance(NAN), std::invalid_argument);
  PlumeParams bad;
  bad.release_rate_hz = -1.0;
  EXPECT_THROW(PlumeModel(bad, 1), std::invalid_argument);
}

TEST(PlumeModel, TheSameSeedGivesTheSameRunAndAnotherSeedAnother) {
  const PlumeParams p = paper_scenario(Meander::kLarge);
  PlumeModel a(p, 99), b(p, 99), c(p, 100);
  run_for(a, 30.0);
  run_for(b, 30.0);
  run_for(c, 30.0);
  ASSERT_EQ(a.filaments().size(), b.filaments().size());
  for (std::size_t i = 0; i < a.filaments().size(); ++i) {
    ASSERT_EQ(a.filaments().x()[i], b.filaments().x()[i]);
    ASSERT_EQ(a.filaments().y()[i], b.filaments().y()[i]);
  }
  EXPECT_EQ(a.flow().velocity_at(50, 0).x, b.flow().velocity_at(50, 0).x);
  EXPECT_NE(a.filaments().y()[0], c.filaments().y()[0]);
  EXPECT_NE(a.flow().velocity_at(50, 0).x, c.flow().velocity_at(50, 0).x);
}

}  // namespace
}  // namespace cpt::sim
