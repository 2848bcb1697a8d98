// Sensor models against their definitions: the fluorometer's first-order lag and noise, the
// DVL's unbiased flow estimate and its noise, the navigation drift's growth, sampling rates,
// dropouts and validation. Statistical checks use fixed seeds and state their tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "host_sim/random/rng.hpp"
#include "host_sim/sensors/dvl.hpp"
#include "host_sim/sensors/fluorometer.hpp"
#include "host_sim/sensors/navigation.hpp"

namespace {

using cpt::hal::Vec2;
using namespace cpt::sim;

// A concentration that is `value` where x >= edge_x (and z within [z_lo, z_hi]), 0 elsewhere.
class StepField final : public ChemicalField {
 public:
  double value = 0.0;
  double edge_x = -1e9;
  double z_lo = -1e9, z_hi = 1e9;
  double concentration_at(double x, double, double z) const override {
    return (x >= edge_x && z >= z_lo && z <= z_hi) ? value : 0.0;
  }
};

class UniformCurrent final : public FlowField {
 public:
  explicit UniformCurrent(Vec2 c) : c_(c) {}
  Vec2 velocity_at(double, double) const override { return c_; }

 private:
  Vec2 c_;
};

struct Stats {
  double mean = 0.0, std = 0.0;
};
Stats stats(const std::vector<double>& x) {
  Stats s;
  for (double v : x) s.mean += v;
  s.mean /= static_cast<double>(x.size());
  for (double v : x) s.std += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(s.std / static_cast<double>(x.size() - 1));
  return s;
}

VehicleTruth vehicle_at(Vec2 p, double heading, double depth = 0.0) {
  VehicleTruth t;
  t.position_m = p;
  t.heading_rad = heading;
  t.depth_m = depth;
  return t;
}

constexpr std::uint64_t kDtUs = 10'000;  // the scenario's 0.01 s
constexpr double kDt = 0.01;

// ------------------------------------------------------------------ fluorometer --------------

TEST(Fluorometer, LagsAStepWithItsTimeConstant) {
  for (double tau : {0.2, 0.5, 2.0}) {
    FluorometerParams p;
    p.time_constant_s = tau;
    p.sample_rate_hz = 100.0;  // report every physics step
    Fluorometer f(p, 1, 2);
    StepField field;
    const VehicleTruth v = vehicle_at({0.0, 0.0}, 0.0);
    std::uint64_t now = 0;
    for (int i = 0; i < 100; ++i, now += kDtUs) f.update(now, kDt, v, field);
    EXPECT_EQ(f.latest()->concentration, 0.0);
    field.value = 100.0;  // the step, seen from the next update on
    const std::uint64_t t0 = now - kDtUs;
    double at_tau = -1.0;
    for (int i = 0; i < 2000; ++i, now += kDtUs) {
      f.update(now, kDt, v, field);
      const double t = static_cast<double>(now - t0) * 1e-6;
      const double expected = 100.0 * (1.0 - std::exp(-t / tau));
      ASSERT_NEAR(f.latest()->concentration, expected, 1e-9) << "tau " << tau << " t " << t;
      if (at_tau < 0.0 && t >= tau - 1e-9) at_tau = f.latest()->concentration;
    }
    EXPECT_NEAR(at_tau, 100.0 * (1.0 - std::exp(-1.0)), 1e-6);  // 63.2 % after one tau
  }
}

// A concentration that is not finite would stay in the lag for the rest of the run and be
// reported as valid; it is the field's fault, so the fluorometer says so instead.
TEST(Fluorometer, AFieldThatIsNotFiniteIsAnErrorNotAReading) {
  Fluorometer f(FluorometerParams{}, 1, 2);
  StepField field;
  const VehicleTruth v = vehicle_at({0.0, 0.0}, 0.0);
  f.update(0, kDt, v, field);
  field.value = std::nan("");
  EXPECT_THROW(f.update(kDtUs, kDt, v, field), std::runtime_error);
  field.value = INFINITY;
  EXPECT_THROW(f.update(2 * kDtUs, kDt, v, field), std::runtime_error);
}

TEST(Fluorometer, ReportsAtItsSampleRateOnThePhysicsGrid) {
  FluorometerParams p;
  p.sample_rate_hz = 3.0;  // period 333 333 us: not a multiple of the physics step
  Fluorometer f(p, 1, 2);
  StepField field;
  std::vector<std::uint64_t> stamps;
  for (std::uint64_t now = 0; now <= 10'000'000; now += kDtUs) {
    f.update(now, kDt, vehicle_at({0.0, 0.0}, 0.0), field);
    if (stamps.empty() || f.latest()->time_us != stamps.back()) stamps.push_back(f.latest()->time_us);
  }
  ASSERT_EQ(stamps.size(), 31u);  // t = 0 .. 10 s at 3 Hz
  for (std::size_t k = 0; k < stamps.size(); ++k) {
    // The first physics step at or after k * period.
    const std::uint64_t release = k * 333'333u;
    EXPECT_GE(stamps[k], release);
    EXPECT_LT(stamps[k], release + kDtUs);
    EXPECT_EQ(stamps[k] % kDtUs, 0u);
  }
}

TEST(Fluorometer, NoiseIsUnbiasedWithTheConfiguredStd) {
  FluorometerParams p;
  p.noise_std = 2.0;
  p.time_constant_s = 0.0;
  p.sample_rate_hz = 10.0;
  Fluorometer f(p, stream_seed(42, StreamPurpose::kChemicalSensorNoise), 3);
  StepField field;
  field.value = 50.0;
  std::vector<double> x;
  constexpr int kN = 20000;
  for (std::uint64_t k = 0; x.size() < kN; ++k) {
    f.update(k * 100'000u, 0.1, vehicle_at({0.0, 0.0}, 0.0), field);
    x.push_back(f.latest()->concentration);
  }
  const Stats s = stats(x);
  // Mean within 4 standard errors (2 / sqrt(20000) = 0.014); std within 3 % (its standard
  // error is 0.5 %).
  EXPECT_NEAR(s.mean, 50.0, 4.0 * 2.0 / std::sqrt(kN));
  EXPECT_NEAR(s.std, 2.0, 0.03 * 2.0);
}

TEST(Fluorometer, ClampsToItsRange) {
  FluorometerParams p;
  p.noise_std = 1.0;
  p.full_scale = 10.0;
  p.time_constant_s = 0.0;
  Fluorometer f(p, 5, 6);
  StepField zero;
  bool saw_zero = false;
  for (std::uint64_t k = 0; k < 200; ++k) {
    f.update(k * 100'000u, 0.1, vehicle_at({0.0, 0.0}, 0.0), zero);
    EXPECT_GE(f.latest()->concentration, 0.0);
    saw_zero = saw_zero || f.latest()->concentration == 0.0;
  }
  EXPECT_TRUE(saw_zero);
  StepField high;
  high.value = 100.0;
  f.update(200 * 100'000u, 0.1, vehicle_at({0.0, 0.0}, 0.0), high);
  EXPECT_EQ(f.latest()->concentration, 10.0);
}

TEST(Fluorometer, SamplesAtItsMountingPointAndDepth) {
  FluorometerParams p;
  p.time_constant_s = 0.0;
  p.offset_forward_m = 0.6;
  p.offset_down_m = 0.25;
  StepField field;
  field.value = 7.0;
  field.edge_x = 0.5;  // the vehicle's origin at x = 0 is outside, its nose at 0.6 inside
  field.z_lo = 3.2;
  field.z_hi = 3.3;  // only the sensor's depth 3.0 + 0.25 is in the dye layer
  {
    Fluorometer f(p, 1, 2);
    f.update(0, kDt, vehicle_at({0.0, 0.0}, 0.0, 3.0), field);
    EXPECT_EQ(f.latest()->concentration, 7.0);
  }
  {
    Fluorometer f(p, 1, 2);  // heading west: the nose is at x = -0.6
    f.update(0, kDt, vehicle_at({0.0, 0.0}, std::numbers::pi, 3.0), field);
    EXPECT_EQ(f.latest()->concentration, 0.0);
  }
  {
    Fluorometer f(p, 1, 2);  // too deep
    f.update(0, kDt, vehicle_at({0.0, 0.0}, 0.0, 3.5), field);
    EXPECT_EQ(f.latest()->concentration, 0.0);
  }
}

TEST(Fluorometer, DropsReportsAtTheConfiguredRate) {
  FluorometerParams p;
  p.dropout_probability = 0.3;
  p.sample_rate_hz = 10.0;
  Fluorometer f(p, 1, stream_seed(9, StreamPurpose::kSensorDropouts, 0));
  StepField field;
  field.value = 1.0;
  constexpr int kN = 10000;
  int lost = 0;
  for (std::uint64_t k = 0; k < kN; ++k) {
    f.update(k * 100'000u, 0.1, vehicle_at({0.0, 0.0}, 0.0), field);
    ASSERT_EQ(f.latest()->time_us, k * 100'000u);
    if (!f.latest()->valid) {
      ++lost;
      EXPECT_TRUE(std::isnan(f.latest()->concentration));
    }
  }
  // Binomial: within 4 standard deviations (sqrt(0.3 * 0.7 / 10000) = 0.0046).
  EXPECT_NEAR(lost / static_cast<double>(kN), 0.3, 4.0 * 0.0046);
}

TEST(Fluorometer, ValidateNamesTheField) {
  FluorometerParams p;
  p.time_constant_s = -1.0;
  try {
    p.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("time_constant_s"), std::string::npos);
  }
  p = {};
  p.sample_rate_hz = 0.0;
  EXPECT_THROW(Fluorometer(p, 1, 2), std::invalid_argument);
  // Below one report in T_max (whose period in microseconds would not even fit its integer
  // at 1e-20 Hz) a rate is refused too.
  p.sample_rate_hz = 1e-20;
  EXPECT_THROW(Fluorometer(p, 1, 2), std::invalid_argument);
  EXPECT_THROW(SampleClock(1e-20, "rate"), std::invalid_argument);
  EXPECT_EQ(SampleClock(1e-6, "rate").period_us(), 1'000'000'000'000u);
}

// ------------------------------------------------------------------------ DVL -------------

// A vehicle moving at 2 m/s through the water, heading 60 deg, in a current.
VehicleTruth moving_vehicle(double heading, Vec2 current) {
  VehicleTruth t = vehicle_at({10.0, 20.0}, heading);
  t.surge_mps = 2.0;
  t.sway_mps = -0.1;
  t.water_velocity_mps = {2.0 * std::cos(heading) + 0.1 * std::sin(heading),
                          2.0 * std::sin(heading) - 0.1 * std::cos(heading)};
  t.current_mps = current;
  t.ground_velocity_mps = t.water_velocity_mps + current;
  return t;
}

TEST(Dvl, FlowEstimateIsUnbiasedWithTheConfiguredNoise) {
  DvlParams p;
  p.bottom_noise_std_mps = 0.01;
  p.water_noise_std_mps = 0.03;
  const Vec2 current{0.8, 0.3};
  const UniformCurrent flow(current);
  Dvl dvl(p, stream_seed(7, StreamPurpose::kFlowSensorNoise), 1);
  constexpr int kN = 20000;
  std::vector<double> fx, fy, bx, wy;
  std::uint64_t now = 0, last = 1;
  for (int k = 0; static_cast<int>(fx.size()) < kN; ++k, now += kDtUs) {
    const double heading = 0.001 * k;  // turning slowly: the rotation to world must be right
    const VehicleTruth v = moving_vehicle(heading, current);
    dvl.update(now, v, flow);
    const auto& s = *dvl.latest();
    if (s.time_us == last) continue;
    last = s.time_us;
    ASSERT_TRUE(s.bottom_valid && s.water_valid);
    const Vec2 estimate = s.bottom_velocity_mps - s.water_velocity_mps;
    fx.push_back(estimate.x);
    fy.push_back(estimate.y);
    bx.push_back(s.bottom_velocity_mps.x - v.ground_velocity_mps.x);
    wy.push_back(s.water_velocity_mps.y - v.water_velocity_mps.y);
  }
  const double sigma = std::hypot(0.01, 0.03);  // per axis of the difference
  const Stats sx = stats(fx), sy = stats(fy);
  // Unbiased: within 4 standard errors (sigma / sqrt(N) = 2.2e-4).
  EXPECT_NEAR(sx.mean, current.x, 4.0 * sigma / std::sqrt(kN));
  EXPECT_NEAR(sy.mean, current.y, 4.0 * sigma / std::sqrt(kN));
  // Noise: within 3 % (the standard error of a std estimate here is 0.5 %).
  EXPECT_NEAR(sx.std, sigma, 0.03 * sigma);
  EXPECT_NEAR(sy.std, sigma, 0.03 * sigma);
  EXPECT_NEAR(stats(bx).std, 0.01, 0.03 * 0.01);
  EXPECT_NEAR(stats(wy).std, 0.03, 0.03 * 0.03);
  EXPECT_NEAR(stats(bx).mean, 0.0, 4.0 * 0.01 / std::sqrt(kN));
}

// A DVL without noise, whose samples are exactly what it is rotated to report.
DvlParams noiseless_dvl() {
  DvlParams p;
  p.bottom_noise_std_mps = 0.0;
  p.water_noise_std_mps = 0.0;
  return p;
}

TEST(Dvl, WithoutNoiseTheDifferenceIsTheCurrentInTheWorldFrame) {
  const DvlParams p = noiseless_dvl();
  const Vec2 current{-0.4, 0.9};
  const UniformCurrent flow(current);
  Dvl dvl(p, 1, 2);
  const VehicleTruth v = moving_vehicle(2.0, current);
  dvl.update(0, v, flow);
  const auto& s = *dvl.latest();
  EXPECT_NEAR(s.bottom_velocity_mps.x, v.ground_velocity_mps.x, 1e-15);
  EXPECT_NEAR(s.bottom_velocity_mps.y, v.ground_velocity_mps.y, 1e-15);
  EXPECT_NEAR(s.water_velocity_mps.x, v.water_velocity_mps.x, 1e-15);
  EXPECT_NEAR((s.bottom_velocity_mps - s.water_velocity_mps).x, current.x, 1e-15);
  EXPECT_NEAR((s.bottom_velocity_mps - s.water_velocity_mps).y, current.y, 1e-15);
}

// A current that is not finite would give a NaN water-track or bottom-track velocity that
// still reads as valid: the DVL says the flow field is broken instead.
TEST(Dvl, AFlowThatIsNotFiniteIsAnErrorNotASample) {
  Dvl dvl(noiseless_dvl(), 1, 2);
  const VehicleTruth v = moving_vehicle(2.0, {0.0, 0.0});
  dvl.update(0, v, UniformCurrent({0.0, 0.0}));
  ASSERT_TRUE(dvl.latest().has_value());
  const auto before = *dvl.latest();
  std::uint64_t t_us = 0;
  for (double bad : {std::nan(""), -std::numeric_limits<double>::infinity()}) {
    t_us += 1'000'000;
    EXPECT_THROW(dvl.update(t_us, v, UniformCurrent({bad, 0.0})), std::runtime_error);
    EXPECT_EQ(dvl.latest()->time_us, before.time_us);  // no sample from it
  }
}

// The instrument measures in its own frame and is rotated to the world with the compass:
// a compass bias turns both velocities, and the flow over ground, by the bias.
TEST(Dvl, ACompassBiasTurnsTheVelocitiesAndTheFlowByIt) {
  const DvlParams p = noiseless_dvl();
  const Vec2 current{1.0, 0.0};
  const UniformCurrent flow(current);
  const VehicleTruth v = moving_vehicle(2.0, current);
  const double bias = 10.0 * std::numbers::pi / 180.0;
  Dvl biased(p, 1, 2, bias);
  biased.update(0, v, flow);
  const Vec2 seen = biased.latest()->bottom_velocity_mps - biased.latest()->water_velocity_mps;
  EXPECT_NEAR(std::atan2(seen.y, seen.x), bias, 1e-12);  // the flow toward +x, seen at +10 deg
  EXPECT_NEAR(cpt::hal::norm(seen), 1.0, 1e-12);
  const Vec2 ground = biased.latest()->bottom_velocity_mps;
  EXPECT_NEAR(std::atan2(ground.y, ground.x),
              std::atan2(v.ground_velocity_mps.y, v.ground_velocity_mps.x) + bias, 1e-12);
  // No bias, no rotation at all: the samples are the truth's bits.
  Dvl unbiased(p, 1, 2, 0.0);
  unbiased.update(0, v, flow);
  EXPECT_EQ(unbiased.latest()->bottom_velocity_mps, v.ground_velocity_mps);
  EXPECT_THROW(Dvl(p, 1, 2, std::nan("")), std::invalid_argument);
}

TEST(Dvl, PingsAtItsRateAndDropsTracksAtTheConfiguredRate) {
  DvlParams p;
  EXPECT_EQ(p.ping_rate_hz, 2.5);
  EXPECT_EQ(p.dropout_probability, 0.0);
  const UniformCurrent flow({1.0, 0.0});
  {
    Dvl dvl(p, 1, 2);
    int pings = 0;
    std::uint64_t last = 1;
    for (std::uint64_t now = 0; now < 100'000'000; now += kDtUs) {
      dvl.update(now, moving_vehicle(0.0, {1.0, 0.0}), flow);
      if (dvl.latest()->time_us != last) {
        last = dvl.latest()->time_us;
        ++pings;
        EXPECT_EQ(last % 400'000u, 0u);  // 2.5 Hz: every 400 ms
        EXPECT_TRUE(dvl.latest()->bottom_valid && dvl.latest()->water_valid);  // 0 by default
      }
    }
    EXPECT_EQ(pings, 250);
  }
  p.dropout_probability = 0.2;
  Dvl dvl(p, 1, stream_seed(3, StreamPurpose::kSensorDropouts, 1));
  int bottom_lost = 0, water_lost = 0, n = 0;
  for (std::uint64_t now = 0; n < 10000; now += 400'000u, ++n) {
    dvl.update(now, moving_vehicle(0.0, {1.0, 0.0}), flow);
    if (!dvl.latest()->bottom_valid) {
      ++bottom_lost;
      EXPECT_TRUE(std::isnan(dvl.latest()->bottom_velocity_mps.x));
    }
    if (!dvl.latest()->water_valid) ++water_lost;
  }
  // Binomial: within 4 standard deviations (sqrt(0.2 * 0.8 / 10000) = 0.004).
  EXPECT_NEAR(bottom_lost / 10000.0, 0.2, 0.016);
  EXPECT_NEAR(water_lost / 10000.0, 0.2, 0.016);
}

TEST(Dvl, ValidateNamesTheField) {
  DvlParams p;
  p.water_noise_std_mps = -0.1;
  try {
    p.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("water_noise_std_mps"), std::string::npos);
  }
}

// ----------------------------------------------------------------- navigation -------------

TEST(Navigation, SystematicDriftGrowsLinearly) {
  NavigationParams p;
  p.position_noise_std_m = 0.0;
  p.drift_random_walk_m_per_sqrt_s = 0.0;
  p.heading_noise_std_rad = 0.0;
  p.depth_noise_std_m = 0.0;
  p.heading_bias_rad = 0.01;
  p.drift_velocity_mps = {0.01, -0.02};
  NavigationModel nav(p, 1, 2);
  const VehicleTruth v = vehicle_at({3.0, 4.0}, 3.14, 5.0);
  for (std::uint64_t now = 0; now <= 100'000'000; now += kDtUs) nav.update(now, v);
  const auto& s = *nav.latest();
  EXPECT_EQ(s.time_us, 100'000'000u);
  EXPECT_NEAR(s.position_m.x, 3.0 + 0.01 * 100.0, 1e-9);
  EXPECT_NEAR(s.position_m.y, 4.0 - 0.02 * 100.0, 1e-9);
  EXPECT_NEAR(s.heading_rad, 3.15 - 2.0 * std::numbers::pi, 1e-12);  // wrapped
  EXPECT_EQ(s.depth_m, 5.0);
  EXPECT_TRUE(s.valid);
}

// Dead reckoning integrates velocities the compass turned: a compass bias turns the whole
// navigated track by the bias about where navigation began, so the error grows with the
// distance from there (10 deg at 100 m: 17 m), whatever the path between.
TEST(Navigation, ACompassBiasTurnsTheNavigatedTrackAboutItsStart) {
  NavigationParams p;
  p.position_noise_std_m = 0.0;
  p.drift_random_walk_m_per_sqrt_s = 0.0;
  p.heading_noise_std_rad = 0.0;
  p.heading_bias_rad = 10.0 * std::numbers::pi / 180.0;
  NavigationModel nav(p, 1, 2);
  const Vec2 home{110.0, 40.0};
  nav.update(0, vehicle_at(home, 3.0, 2.0));
  EXPECT_EQ(nav.latest()->position_m, home);  // no error where it began
  nav.update(1'000'000'000u, vehicle_at({60.0, 90.0}, 3.0, 2.0));
  nav.update(2'000'000'000u, vehicle_at({10.0, 40.0}, 3.0, 2.0));
  const Vec2 seen = nav.latest()->position_m;
  // 100 m due -x of home, turned 10 deg counter-clockwise: (-100 cos b, -100 sin b) from home.
  const double b = p.heading_bias_rad;
  EXPECT_NEAR(seen.x, home.x - 100.0 * std::cos(b), 1e-9);
  EXPECT_NEAR(seen.y, home.y - 100.0 * std::sin(b), 1e-9);
  EXPECT_NEAR(cpt::hal::norm(seen - Vec2{10.0, 40.0}), 2.0 * 100.0 * std::sin(b / 2.0), 1e-9);
  // Aided by fixes that do not go through the compass, the position keeps only its truth.
  p.dead_reckoning = false;
  NavigationModel aided(p, 1, 2);
  aided.update(0, vehicle_at(home, 3.0, 2.0));
  aided.update(2'000'000'000u, vehicle_at({10.0, 40.0}, 3.0, 2.0));
  EXPECT_EQ(aided.latest()->position_m, (Vec2{10.0, 40.0}));
  EXPECT_NEAR(aided.latest()->heading_rad, 3.0 + b - 2.0 * std::numbers::pi, 1e-12);  // biased, wrapped
}

TEST(Navigation, RandomWalkDriftVarianceGrowsWithTime) {
  // Var(drift(T)) = sigma^2 T per axis. 400 independent runs x 2 axes = 800 values: the
  // standard error of the variance is sqrt(2 / 800) = 5 %; tolerance 20 % (4 standard errors).
  NavigationParams p;
  p.position_noise_std_m = 0.0;
  p.drift_random_walk_m_per_sqrt_s = 0.05;
  std::vector<double> at_25, at_100;
  for (std::uint64_t run = 0; run < 400; ++run) {
    NavigationModel nav(p, stream_seed(run, StreamPurpose::kNavigationNoise), 1);
    const VehicleTruth v = vehicle_at({0.0, 0.0}, 0.0);
    for (std::uint64_t now = 0; now <= 100'000'000; now += 100'000u) {
      nav.update(now, v);
      if (now == 25'000'000u) {
        at_25.push_back(nav.drift_m().x);
        at_25.push_back(nav.drift_m().y);
      }
    }
    at_100.push_back(nav.drift_m().x);
    at_100.push_back(nav.drift_m().y);
  }
  const double var25 = std::pow(stats(at_25).std, 2), var100 = std::pow(stats(at_100).std, 2);
  EXPECT_NEAR(var25, 0.05 * 0.05 * 25.0, 0.2 * 0.05 * 0.05 * 25.0);
  EXPECT_NEAR(var100, 0.05 * 0.05 * 100.0, 0.2 * 0.05 * 0.05 * 100.0);
  EXPECT_NEAR(stats(at_100).mean, 0.0, 4.0 * 0.5 / std::sqrt(800.0));
}

TEST(Navigation, WhiteNoiseHasTheConfiguredStd) {
  NavigationParams p;
  p.drift_random_walk_m_per_sqrt_s = 0.0;
  p.position_noise_std_m = 0.3;
  p.heading_noise_std_rad = 0.01;
  p.depth_noise_std_m = 0.05;
  NavigationModel nav(p, 11, 12);
  std::vector<double> ex, eh, ez;
  const VehicleTruth v = vehicle_at({1.0, 2.0}, 0.5, 10.0);
  for (std::uint64_t now = 0; ex.size() < 20000; now += 100'000u) {
    nav.update(now, v);
    ex.push_back(nav.latest()->position_m.x - 1.0);
    eh.push_back(nav.latest()->heading_rad - 0.5);
    ez.push_back(nav.latest()->depth_m - 10.0);
  }
  // Std within 3 % (standard error 0.5 %), means within 4 standard errors.
  EXPECT_NEAR(stats(ex).std, 0.3, 0.009);
  EXPECT_NEAR(stats(eh).std, 0.01, 0.0003);
  EXPECT_NEAR(stats(ez).std, 0.05, 0.0015);
  EXPECT_NEAR(stats(ex).mean, 0.0, 4.0 * 0.3 / std::sqrt(20000.0));
}

TEST(Navigation, ReportsAtItsRateAndValidates) {
  NavigationParams p;
  p.rate_hz = 5.0;
  NavigationModel nav(p, 1, 2);
  int reports = 0;
  std::uint64_t last = 1;
  for (std::uint64_t now = 0; now < 10'000'000; now += kDtUs) {
    nav.update(now, vehicle_at({0.0, 0.0}, 0.0));
    if (nav.latest()->time_us != last) {
      last = nav.latest()->time_us;
      ++reports;
    }
  }
  EXPECT_EQ(reports, 50);
  p.dropout_probability = 2.0;
  try {
    p.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("dropout_probability"), std::string::npos);
  }
}

}  // namespace
