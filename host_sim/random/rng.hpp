#pragma once
// Random numbers of the simulator. One run seed determines everything; each purpose (wind
// boundary noise, filament dispersion, sensor noise, ...) draws from its own stream, derived
// from (run seed, purpose, index), so adding draws to one purpose never changes another and
// a run is reproducible whatever the thread count.
//
// Xoshiro256++ (Blackman and Vigna, 2019): fast, 256-bit state, passes BigCrush; seeded
// through SplitMix64 as its authors recommend. It satisfies UniformRandomBitGenerator, so
// <random>'s distributions accept it.
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

namespace cpt::sim {

// The purposes that own a random stream. Append new ones at the end: the values are part of
// what makes a seed reproduce a run.
enum class StreamPurpose : std::uint64_t {
  kWindBoundary = 1,
  kFilamentDispersion = 2,
  kFilamentRelease = 3,
  kFlowSensorNoise = 4,
  kChemicalSensorNoise = 5,
  kNavigationNoise = 6,
  kSensorDropouts = 7,
  kScenario = 8,
  kSourcePlacement = 9,
};

constexpr std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E37'79B9'7F4A'7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58'476D'1CE4'E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D0'49BB'1331'11EBull;
  return z ^ (z >> 31);
}

// A seed for stream (purpose, index) of a run: distinct inputs give unrelated seeds.
constexpr std::uint64_t stream_seed(std::uint64_t run_seed, StreamPurpose purpose,
                                    std::uint64_t index = 0) {
  std::uint64_t s = run_seed;
  std::uint64_t h = splitmix64(s);
  s = h ^ (static_cast<std::uint64_t>(purpose) * 0xD6E8'FEB8'6659'FD93ull);
  h = splitmix64(s);
  s = h ^ (index * 0xA076'1D64'78BD'642Full);
  return splitmix64(s);
}

class Xoshiro256pp {
 public:
  using result_type = std::uint64_t;
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return std::numeric_limits<result_type>::max(); }

  explicit constexpr Xoshiro256pp(std::uint64_t seed) {
    std::uint64_t s = seed;
    for (auto& word : state_) word = splitmix64(s);
  }

  constexpr result_type operator()() {
    const std::uint64_t result = rotl(state_[0] + state_[3], 23) + state_[0];
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }

  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>((*this)() >> 11) * 0x1.0p-53; }

  // Standard normal by Box-Muller (both values of a pair are used). Deterministic and
  // identical on every platform, unlike std::normal_distribution whose algorithm the
  // standard leaves to the library.
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = 1.0 - uniform();  // (0, 1]: log is finite
    const double u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2.0 * std::numbers::pi * u2);
    has_spare_ = true;
    return r * std::cos(2.0 * std::numbers::pi * u2);
  }

 private:
  static constexpr std::uint64_t rotl(std::uint64_t x, int k) {
    return (x << k) | (x >> (64 - k));
  }
  std::array<std::uint64_t, 4> state_{};
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace cpt::sim
