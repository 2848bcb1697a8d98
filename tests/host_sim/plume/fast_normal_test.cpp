// The filament noise generator: standard normal to the accuracy the model needs, and
// reproducible from its seed.
#include "host_sim/plume/fast_normal.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace cpt::sim {
namespace {

std::vector<float> draw(std::uint64_t seed, std::size_t n) {
  FastNormal g(seed);
  std::vector<float> v(FastNormal::padded(n));
  g.fill(v.data(), n);
  v.resize(n);
  return v;
}

TEST(FastNormal, MomentsAreThoseOfAStandardNormal) {
  const std::size_t n = 1 << 20;
  const auto v = draw(42, n);
  double m1 = 0, m2 = 0, m3 = 0, m4 = 0;
  for (float f : v) {
    const double x = f;
    m1 += x;
    m2 += x * x;
    m3 += x * x * x;
    m4 += x * x * x * x;
  }
  m1 /= n;
  m2 /= n;
  m3 /= n;
  m4 /= n;
  // Standard errors at n = 2^20: mean 0.001, variance 0.0014, skewness 0.0024, kurtosis 0.005.
  EXPECT_NEAR(m1, 0.0, 0.005);
  EXPECT_NEAR(m2, 1.0, 0.007);
  EXPECT_NEAR(m3, 0.0, 0.012);
  EXPECT_NEAR(m4, 3.0, 0.03);
}

TEST(FastNormal, DistributionMatchesTheNormalCdf) {
  // Kolmogorov-Smirnov distance; its 1 % critical value at n = 2^18 is 1.63 / 512 = 0.0032.
  const std::size_t n = 1 << 18;
  auto v = draw(7, n);
  std::sort(v.begin(), v.end());
  double d = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double cdf = 0.5 * std::erfc(-static_cast<double>(v[i]) / std::sqrt(2.0));
    d = std::max({d, std::abs(cdf - static_cast<double>(i) / n),
                  std::abs(cdf - static_cast<double>(i + 1) / n)});
  }
  EXPECT_LT(d, 0.0032);
  // Tails: the mass beyond 3 sigma is 0.0027.
  const auto beyond3 =
      std::count_if(v.begin(), v.end(), [](float x) { return std::abs(x) > 3.0f; });
  EXPECT_NEAR(static_cast<double>(beyond3) / n, 0.0027, 0.0005);
  EXPECT_LT(std::max(std::abs(v.front()), std::abs(v.back())), 5.8f);
}

TEST(FastNormal, ConsecutiveNumbersAreUncorrelated) {
  const std::size_t n = 1 << 18;
  const auto v = draw(9, n);
  for (std::size_t lag : {1u, 16u, 32u}) {
    double c = 0.0;
    for (std::size_t i = 0; i + lag < n; ++i) c += static_cast<double>(v[i]) * v[i + lag];
    EXPECT_NEAR(c / n, 0.0, 0.008) << "lag " << lag;  // standard error 0.002
  }
}

TEST(FastNormal, TheSeedDecidesEverything) {
  EXPECT_EQ(draw(1, 1000), draw(1, 1000));
  EXPECT_NE(draw(1, 1000), draw(2, 1000));
  EXPECT_EQ(FastNormal::padded(1), FastNormal::kBlock);
  EXPECT_EQ(FastNormal::padded(FastNormal::kBlock), FastNormal::kBlock);
}

}  // namespace
}  // namespace cpt::sim
