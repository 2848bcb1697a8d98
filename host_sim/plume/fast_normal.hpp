#pragma once
// A fast, vectorisable source of standard normal numbers in single precision, for the
// filament dispersion noise (about a thousand numbers per step).
//
// kLanes independent xoshiro128++ generators (Blackman and Vigna) run side by side in
// structure-of-arrays state, so that the compiler turns one step of all lanes into a few SIMD
// instructions; each pair of 32-bit outputs becomes two normals by the Box-Muller transform,
// computed with branch-free polynomial approximations of log, sin and cos (no libm calls, so
// the loop vectorises and gives the same bits with any instruction set that has IEEE float
// add, mul, div and sqrt). Accuracy: the transform's relative error is below 1e-6; u1 has 24
// bits, so |z| <= sqrt(-2 ln 2^-24) = 5.77 (the N(0,1) mass beyond is 8e-9).
//
// The lanes are seeded from one 64-bit stream seed through SplitMix64.
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "host_sim/random/rng.hpp"

namespace cpt::sim {

class FastNormal {
 public:
  static constexpr std::size_t kLanes = 16;
  static constexpr std::size_t kBlock = 2 * kLanes;  // normals per block

  explicit FastNormal(std::uint64_t seed) {
    std::uint64_t s = seed;
    for (std::size_t j = 0; j < kLanes; ++j) {
      const std::uint64_t a = splitmix64(s);
      const std::uint64_t b = splitmix64(s);
      s0_[j] = static_cast<std::uint32_t>(a);
      s1_[j] = static_cast<std::uint32_t>(a >> 32);
      s2_[j] = static_cast<std::uint32_t>(b);
      s3_[j] = static_cast<std::uint32_t>(b >> 32);
      if ((s0_[j] | s1_[j] | s2_[j] | s3_[j]) == 0) s0_[j] = 1;  // the one forbidden state
    }
  }

  // The smallest multiple of kBlock that is >= n: fill() writes that many numbers.
  static constexpr std::size_t padded(std::size_t n) { return (n + kBlock - 1) / kBlock * kBlock; }

  // Writes padded(n) standard normals to out.
  void fill(float* __restrict out, std::size_t n) {
    const std::size_t blocks = padded(n) / kBlock;
    for (std::size_t b = 0; b < blocks; ++b) block(out + b * kBlock);
  }

 private:
  static std::uint32_t rotl(std::uint32_t x, int k) { return (x << k) | (x >> (32 - k)); }

  // ln(u) for u in (0, 1]: u = 2^e m with m in [sqrt(2)/2, sqrt(2)), ln m = 2 atanh(t),
  // t = (m - 1) / (m + 1), |t| < 0.172, series to t^7 (truncation error < 4e-8).
  static float log_unit(float u) {
    std::uint32_t bits = std::bit_cast<std::uint32_t>(u);
    std::int32_t e = static_cast<std::int32_t>(bits >> 23) - 127;
    std::uint32_t mbits = (bits & 0x007F'FFFFu) | 0x3F80'0000u;  // m in [1, 2)
    const std::uint32_t big = mbits > 0x3FB5'04F3u ? 1u : 0u;    // m > sqrt(2): halve it
    mbits -= big << 23;
    e += static_cast<std::int32_t>(big);
    const float m = std::bit_cast<float>(mbits);
    const float t = (m - 1.0f) / (m + 1.0f);
    const float t2 = t * t;
    const float p = 1.0f + t2 * (1.0f / 3.0f + t2 * (1.0f / 5.0f + t2 * (1.0f / 7.0f)));
    return static_cast<float>(e) * 0.693147180559945f + 2.0f * t * p;
  }

  void block(float* __restrict out) {
    for (std::size_t j = 0; j < kLanes; ++j) {
      std::uint32_t s0 = s0_[j], s1 = s1_[j], s2 = s2_[j], s3 = s3_[j];
      std::uint32_t r[2];
      for (int k = 0; k < 2; ++k) {  // two xoshiro128++ steps
        r[k] = rotl(s0 + s3, 7) + s0;
        const std::uint32_t t = s1 << 9;
        s2 ^= s0;
        s3 ^= s1;
        s1 ^= s2;
        s0 ^= s3;
        s2 ^= t;
        s3 = rotl(s3, 11);
      }
      s0_[j] = s0;
      s1_[j] = s1;
      s2_[j] = s2;
      s3_[j] = s3;
      // u1 in (0, 1] from the top 24 bits; the values fit int32, whose conversion every SIMD
      // instruction set has.
      const float u1 = static_cast<float>(static_cast<std::int32_t>((r[0] >> 8) + 1u)) * 0x1p-24f;
      const float rad = std::sqrt(-2.0f * log_unit(u1));
      // Angle: the top 3 bits pick one of the 8 symmetries of the square (swap cos and sin,
      // negate either), the other 29 a uniform angle phi in [0, pi/4); together a uniform
      // point on the unit circle.
      const std::uint32_t octant = r[1] >> 29;
      const float phi = static_cast<float>(static_cast<std::int32_t>(r[1] & 0x1FFF'FFFFu)) *
                        (0x1p-29f * 0.785398163397448f);
      const float p2 = phi * phi;
      // Taylor series on [0, pi/4]: errors below 3.3e-7 (sin) and 2.5e-8 (cos).
      const float sn =
          phi *
          (1.0f - p2 * (1.0f / 6.0f) * (1.0f - p2 * (1.0f / 20.0f) * (1.0f - p2 * (1.0f / 42.0f))));
      const float cs =
          1.0f - p2 * 0.5f *
                     (1.0f - p2 * (1.0f / 12.0f) *
                                 (1.0f - p2 * (1.0f / 30.0f) * (1.0f - p2 * (1.0f / 56.0f))));
      const bool swap = (octant & 1u) != 0;
      float c = swap ? sn : cs;
      float s = swap ? cs : sn;
      c = std::bit_cast<float>(std::bit_cast<std::uint32_t>(c) ^ ((octant & 2u) << 30));
      s = std::bit_cast<float>(std::bit_cast<std::uint32_t>(s) ^ ((octant & 4u) << 29));
      out[j] = rad * c;
      out[kLanes + j] = rad * s;
    }
  }

  alignas(64) std::uint32_t s0_[kLanes];
  alignas(64) std::uint32_t s1_[kLanes];
  alignas(64) std::uint32_t s2_[kLanes];
  alignas(64) std::uint32_t s3_[kLanes];
};

}  // namespace cpt::sim
