// The simulator's random streams (host_sim/random/rng.hpp).
#include "host_sim/random/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace cpt::sim {
namespace {

TEST(Rng, StreamSeedsDifferByRunPurposeAndIndex) {
  std::set<std::uint64_t> seeds;
  for (std::uint64_t run = 0; run < 20; ++run) {
    for (auto purpose : {StreamPurpose::kWindBoundary, StreamPurpose::kFilamentDispersion,
                         StreamPurpose::kFilamentRelease}) {
      for (std::uint64_t index = 0; index < 5; ++index)
        seeds.insert(stream_seed(run, purpose, index));
    }
  }
  EXPECT_EQ(seeds.size(), 20u * 3u * 5u);
  static_assert(stream_seed(1, StreamPurpose::kWindBoundary) ==
                stream_seed(1, StreamPurpose::kWindBoundary));
}

TEST(Rng, XoshiroIsReproducibleAndUniform) {
  Xoshiro256pp a(42), b(42), c(43);
  double sum = 0.0;
  for (int k = 0; k < 100000; ++k) {
    const auto x = a();
    EXPECT_EQ(x, b());
    (void)c();
    sum += a.uniform();
    (void)b.uniform();
  }
  EXPECT_NEAR(sum / 100000.0, 0.5, 0.005);  // standard error 0.0009
  EXPECT_NE(Xoshiro256pp(42)(), Xoshiro256pp(43)());
}

TEST(Rng, NormalHasUnitVariance) {
  Xoshiro256pp g(7);
  double s = 0.0, s2 = 0.0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    const double x = g.normal();
    s += x;
    s2 += x * x;
  }
  EXPECT_NEAR(s / n, 0.0, 0.01);    // standard error 0.0022
  EXPECT_NEAR(s2 / n, 1.0, 0.015);  // standard error 0.0032
}

}  // namespace
}  // namespace cpt::sim
