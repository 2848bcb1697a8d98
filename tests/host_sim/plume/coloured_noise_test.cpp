// The meander's coloured noise: its exact discretisation reproduces the published Euler step
// at dt = 0.01 s, and its statistics are those of the continuous process at any step.
#include "host_sim/plume/coloured_noise.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "plume_test_support.hpp"

namespace cpt::sim {
namespace {

// Autocorrelation of the damped oscillator's output at lag tau.
double analytic_autocorrelation(const ColouredNoiseParams& p, double tau) {
  const double w = p.bandwidth_rad_s;
  const double z = p.damping;
  const double wd = w * std::sqrt(1.0 - z * z);
  return std::exp(-z * w * tau) * (std::cos(wd * tau) + z * w / wd * std::sin(wd * tau));
}

TEST(ColouredNoise, AtTheReferenceStepItIsThePublishedEulerUpdateToFirstOrder) {
  // Published: s += (A s + B n) dt with n ~ N(0, 1) per step, dt = 0.01 s; its increment of
  // x' has variance (G w^2 dt)^2 and its transition is I + A dt.
  for (const Meander m : {Meander::kSmall, Meander::kLarge}) {
    const ColouredNoiseParams p = meander_params(m);
    const double dt = 0.01;
    ColouredNoise noise(p, 0.01, 1, dt, 1);
    const double w = p.bandwidth_rad_s;
    const Eigen::Matrix2d q = noise.noise_factor() * noise.noise_factor().transpose();
    const double published_var = std::pow(p.gain * w * w * dt, 2);
    EXPECT_NEAR(q(1, 1) / published_var, 1.0, 0.02) << to_string(m);
    EXPECT_NEAR(noise.transition()(0, 0), 1.0, 1e-3);
    EXPECT_NEAR(noise.transition()(0, 1), dt, 1e-5);
    EXPECT_NEAR(noise.transition()(1, 0), -w * w * dt, 1e-4);
    EXPECT_NEAR(noise.transition()(1, 1), 1.0 - 2.0 * p.damping * w * dt, 1e-3);
  }
}

TEST(ColouredNoise, StationaryStdIsTheContinuousProcesssAtAnyStep) {
  const ColouredNoiseParams p = meander_params(Meander::kLarge);
  // Analytic: G w^2 sqrt(ref) / (2 sqrt(zeta w^3)) = 20 * 0.04 * 0.1 / (2 * 0.02828) = 1.414.
  const double expected = 20.0 * 0.04 * 0.1 / (2.0 * std::sqrt(0.1 * 0.008));
  for (const double h : {0.02, 0.2, 1.0}) {
    const std::size_t channels = 64;
    ColouredNoise noise(p, 0.01, channels, h, 7);
    EXPECT_NEAR(noise.stationary_std(), expected, 1e-9);
    // 64 channels x 2000 s at a correlation time of 1 / (zeta w) = 50 s: about 2500
    // independent samples, so the sample std is within about 2 % (1 sigma); 8 % allowed.
    const auto steps = static_cast<long>(2000.0 * test::kTimeScale / h);
    double s2 = 0.0;
    long n = 0;
    for (long k = 0; k < steps; ++k) {
      noise.step();
      if (k % std::max(1L, static_cast<long>(1.0 / h)) != 0) continue;  // one sample per second
      for (std::size_t c = 0; c < channels; ++c) {
        s2 += noise.value(c) * noise.value(c);
        ++n;
      }
    }
    EXPECT_NEAR(std::sqrt(s2 / static_cast<double>(n)) / expected, 1.0, 0.08) << "h = " << h;
  }
}

TEST(ColouredNoise, AutocorrelationDoesNotDependOnTheStep) {
  // The same lag measured with steps of 0.05 s and 0.5 s, against the oscillator's analytic
  // autocorrelation (tolerance 0.1: about 3 standard errors for these sample sizes).
  const ColouredNoiseParams p = meander_params(Meander::kSmall);
  for (const double h : {0.05, 0.5}) {
    const std::size_t channels = 32;
    ColouredNoise noise(p, 0.01, channels, h, 11);
    const int lag = static_cast<int>(std::lround(2.0 / h));  // 2 s
    const auto steps = static_cast<long>(4000.0 * test::kTimeScale / h);
    std::vector<std::vector<double>> hist(channels);
    for (long k = 0; k < steps; ++k) {
      noise.step();
      for (std::size_t c = 0; c < channels; ++c) hist[c].push_back(noise.value(c));
    }
    double num = 0.0;
    double den = 0.0;
    for (const auto& x : hist) {
      for (std::size_t k = 0; k + static_cast<std::size_t>(lag) < x.size(); ++k) {
        num += x[k] * x[k + static_cast<std::size_t>(lag)];
        den += x[k] * x[k];
      }
    }
    EXPECT_NEAR(num / den, analytic_autocorrelation(p, 2.0), 0.1) << "h = " << h;
  }
}

TEST(ColouredNoise, ZeroGainIsSilentAndTheSeedDecidesTheRest) {
  ColouredNoiseParams p = meander_params(Meander::kLarge);
  p.gain = 0.0;
  ColouredNoise quiet(p, 0.01, 4, 0.05, 3);
  for (int k = 0; k < 100; ++k) quiet.step();
  for (std::size_t c = 0; c < 4; ++c) EXPECT_EQ(quiet.value(c), 0.0);

  const ColouredNoiseParams q = meander_params(Meander::kLarge);
  ColouredNoise a(q, 0.01, 2, 0.05, 5);
  ColouredNoise b(q, 0.01, 2, 0.05, 5);
  ColouredNoise c(q, 0.01, 2, 0.05, 6);
  for (int k = 0; k < 100; ++k) {
    a.step();
    b.step();
    c.step();
  }
  EXPECT_EQ(a.value(0), b.value(0));
  EXPECT_EQ(a.value(1), b.value(1));
  EXPECT_NE(a.value(0), c.value(0));
}

}  // namespace
}  // namespace cpt::sim
