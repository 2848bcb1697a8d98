// Statistics that would catch a wrong model: drift, spread, intermittency, meander, and their
// independence from dt. Fixed seeds; each tolerance is stated next to its check and holds for
// the full and the quick (sanitizer) durations.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "host_sim/plume/plume_model.hpp"
#include "plume_test_support.hpp"

namespace cpt::sim {
namespace {

using test::kTimeScale;
using test::mean_std;
using test::run_for;

struct PlumeStats {
  double drift_speed = 0.0;            // mean of (x - x_source) / age, filaments older than 20 s
  std::vector<double> lateral_std;     // std of y of filaments in each x band
  std::vector<double> fraction_above;  // per probe
  double heading_std_deg = 0.0;        // flow direction at the area's centre
  double center_u_mean = 0.0;
  double mean_filaments = 0.0;
};

const std::vector<double> kBands = {20.0, 40.0, 70.0};  // x of bands (+-5 m) and probes
// Warm-up: the plume reaches x = 70 m after 60 s, x = 100 m after 90 s.
const double kWarmup = kTimeScale < 1.0 ? 60.0 : 100.0;

PlumeStats measure(const PlumeParams& p, std::uint64_t seed, double dt, double seconds,
                   double threshold = 1e8, double warmup_s = kWarmup) {
  PlumeModel m(p, seed);
  run_for(m, warmup_s, dt);
  PlumeStats s;
  std::vector<std::vector<double>> band_y(kBands.size());
  std::vector<double> above(kBands.size(), 0.0);
  std::vector<double> heading, u;
  double drift = 0.0;
  double drift_n = 0.0;
  double fil = 0.0;
  const auto steps = static_cast<long>(std::llround(seconds / dt));
  const auto snapshot_every = static_cast<long>(std::llround(1.0 / dt));
  for (long k = 0; k < steps; ++k) {
    m.advance(dt);
    for (std::size_t b = 0; b < kBands.size(); ++b) {
      if (m.chemistry().concentration_at(kBands[b], 0.0, 0.0) > threshold) above[b] += 1.0;
    }
    const hal::Vec2 w = m.flow().velocity_at(50.0, 0.0);
    heading.push_back(std::atan2(w.y, w.x) * 180.0 / std::numbers::pi);
    u.push_back(w.x);
    if (k % snapshot_every != 0) continue;
    const FilamentField& f = m.filaments();
    fil += static_cast<double>(f.size());
    for (std::size_t i = 0; i < f.size(); ++i) {
      const double age = m.time_s() - f.release_time_s()[i];
      if (age > 20.0) {
        drift += (f.x()[i] - p.source_m.x) / age;
        drift_n += 1.0;
      }
      for (std::size_t b = 0; b < kBands.size(); ++b) {
        if (std::abs(f.x()[i] - kBands[b]) < 5.0) band_y[b].push_back(f.y()[i]);
      }
    }
  }
  s.drift_speed = drift / drift_n;
  for (std::size_t b = 0; b < kBands.size(); ++b) {
    s.lateral_std.push_back(mean_std(band_y[b]).std);
    s.fraction_above.push_back(above[b] / static_cast<double>(steps));
  }
  s.heading_std_deg = mean_std(heading).std;
  s.center_u_mean = mean_std(u).mean;
  s.mean_filaments = fil / static_cast<double>(steps / snapshot_every);
  return s;
}

const double kSeconds = 400.0 * kTimeScale;

TEST(PlumeStatistics, FilamentsDriftAtTheMeanFlow) {
  // Warm-up of 90 s: the plume has reached x = 100 m, its count is steady.
  const PlumeStats s = measure(paper_scenario(Meander::kSmall), 1, 0.01, kSeconds, 1e8, 90.0);
  EXPECT_NEAR(s.drift_speed, 1.0, 0.08);  // small meander: the centre's mean u is 1.0 +- 0.05
  EXPECT_NEAR(s.drift_speed, s.center_u_mean, 0.06);
  EXPECT_NEAR(s.mean_filaments, 450.0, 20.0);  // 90 s from source to x = 100 at 5 per second
}

TEST(PlumeStatistics, LateralSpreadGrowsWithDistanceFromTheSource) {
  // Std of y of the filaments within 5 m of x = 20, 40, 70 m. Small meander: about 1.3, 2.6
  // and 4.5 m. Large meander: about 3.5 and 8 m at 20 and 40 m; by 70 m it saturates (about
  // 9 m either way) because the plume sweeps the whole width and leaves through the sides.
  const PlumeStats small = measure(paper_scenario(Meander::kSmall), 2, 0.01, kSeconds);
  EXPECT_GT(small.lateral_std[1], 1.2 * small.lateral_std[0]);
  EXPECT_GT(small.lateral_std[2], 1.2 * small.lateral_std[1]);
  const PlumeStats large = measure(paper_scenario(Meander::kLarge), 2, 0.01, kSeconds);
  EXPECT_GT(large.lateral_std[1], 1.5 * large.lateral_std[0]);
  EXPECT_GT(large.lateral_std[0], small.lateral_std[0]);
}

TEST(PlumeStatistics, IntermittencyFallsWithDistanceFromTheSource) {
  const PlumeStats small = measure(paper_scenario(Meander::kSmall), 3, 0.01, kSeconds, 1e10);
  // The fraction of time a centre-line probe at 20, 40 and 70 m sees more than the threshold.
  // Small meander, 1e10 molecules/m^3: about 0.24, 0.04 and 0.001 over 400 s (every seed
  // tried). Large meander, same threshold, averaged over four seeds (three in the quick mode;
  // one run is a handful of meander periods, so a single seed can put the plume on the far
  // probe more often): about 0.03, 0.008 and 0.
  EXPECT_GT(small.fraction_above[0], 0.1);
  EXPECT_GT(small.fraction_above[0], 2.0 * small.fraction_above[1]);
  EXPECT_GT(small.fraction_above[1], 2.0 * small.fraction_above[2]);
  std::vector<double> f(kBands.size(), 0.0);
  const std::uint64_t seeds = kTimeScale < 1.0 ? 3 : 4;  // 3 in the quick mode
  for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
    const PlumeStats s = measure(paper_scenario(Meander::kLarge), seed, 0.01, kSeconds, 1e10);
    for (std::size_t b = 0; b < kBands.size(); ++b) {
      f[b] += s.fraction_above[b] / static_cast<double>(seeds);
    }
  }
  EXPECT_GT(f[0], 2.0 * f[1]);
  EXPECT_GE(f[1], f[2]);
  EXPECT_GT(f[0], 0.0);
  // Large meander: far more intermittent than small near the source.
  EXPECT_LT(f[0], 0.5 * small.fraction_above[0]);
}

TEST(PlumeStatistics, LargeMeanderSpreadsTheFlowDirectionMoreThanSmall) {
  const PlumeStats small = measure(paper_scenario(Meander::kSmall), 4, 0.01, kSeconds);
  const PlumeStats large = measure(paper_scenario(Meander::kLarge), 4, 0.01, kSeconds);
  EXPECT_GT(large.heading_std_deg, 2.0 * small.heading_std_deg);
  EXPECT_GT(small.heading_std_deg, 0.5);  // small meander still meanders
}

TEST(PlumeStatistics, DispersionScalesWithSqrtDt) {
  // No meander: the variance of a filament's offset from where the mean flow alone would take
  // it is 2 D a per axis at age a, D = (2 m/s * sqrt(0.01 s))^2 / 2 = 0.02 m^2/s, whatever dt.
  // (The published sigma * n * dt rule gives 0.04 a * dt / 0.01: half at dt = 0.005, double
  // at 0.02.) A short area (filaments live 30 s) and 20 releases per second; snapshots 30 s
  // apart share no filament. About 500 filaments, 1000 chi-square(1) samples per snapshot, 3 (2
  // quick) snapshots: standard error 2.6 % (3.2 %); 12 % allowed.
  for (const double dt : {0.02, 0.01, 0.005}) {
    PlumeParams p = test::quiet_params();
    p.centre_rel_dispersion_mps = 2.0;
    p.area_x_max_m = 40.0;
    p.release_rate_hz = 20.0;
    PlumeModel m(p, 1);
    double sum = 0.0;
    double n = 0.0;
    const int snapshots = kTimeScale < 1.0 ? 2 : 3;
    for (int snap = 0; snap < snapshots; ++snap) {
      run_for(m, 30.0, dt);
      const FilamentField& f = m.filaments();
      for (std::size_t i = 0; i < f.size(); ++i) {
        const double age = m.time_s() - f.release_time_s()[i];
        if (age < 5.0) continue;
        const double ex = f.x()[i] - (10.0 + age);
        const double ey = f.y()[i];
        sum += (ex * ex + ey * ey) / (2.0 * 0.04 * age);
        n += 1.0;
      }
    }
    EXPECT_GT(n, 450.0 * snapshots);  // filaments (two axes each)
    EXPECT_NEAR(sum / n, 1.0, 0.12) << "dt = " << dt;
  }
}

TEST(PlumeStatistics, StatisticsAtDt001AndDt0005Agree) {
  // The wind runs on its own clock, so both runs see the same meander; the dispersion and the
  // sampling differ. Tolerances: flow direction 2 % (sampling only), lateral spread 10 %,
  // fraction above threshold 20 % + 0.005 (35 % + 0.01 for the quick 100 s, about two meander
  // periods), filament count 3 %.
  const PlumeParams p = paper_scenario(Meander::kLarge);
  const PlumeStats a = measure(p, 6, 0.01, kSeconds);
  const PlumeStats b = measure(p, 6, 0.005, kSeconds);
  EXPECT_NEAR(b.heading_std_deg / a.heading_std_deg, 1.0, 0.02);
  for (std::size_t k = 0; k < kBands.size(); ++k) {
    EXPECT_NEAR(b.lateral_std[k] / a.lateral_std[k], 1.0, 0.10) << "band " << kBands[k];
    const double rel = kTimeScale < 1.0 ? 0.35 : 0.2;
    const double abs = kTimeScale < 1.0 ? 0.01 : 0.005;
    EXPECT_NEAR(b.fraction_above[k], a.fraction_above[k], rel * a.fraction_above[k] + abs)
        << "probe " << kBands[k];
  }
  EXPECT_NEAR(b.mean_filaments / a.mean_filaments, 1.0, 0.03);
  EXPECT_NEAR(b.drift_speed, a.drift_speed, 0.02);
}

}  // namespace
}  // namespace cpt::sim
