#pragma once
// Every value a params file can set, walked with the file's own key map (params_keys.hpp) and
// kept as bits: two parameter sets compared field by field, as the file sees them, without
// relying on the struct's padding.
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "firmware/app/payload_params.hpp"
#include "firmware/config/params_keys.hpp"

namespace cpt::fuzz {

struct ParamsFingerprint {
  static constexpr std::size_t kCapacity = 192;  // a params file has under 80 values
  std::array<std::uint64_t, kCapacity> bits{};
  std::size_t count = 0;

  bool operator==(const ParamsFingerprint&) const = default;
};

// A visitor of params_keys.hpp that records instead of reading.
class FingerprintVisitor {
 public:
  explicit FingerprintVisitor(ParamsFingerprint& out) : out_(&out) {}

  void number(const char*, double& x, double, double, config::Bound = config::Bound::kInclusive) {
    add(x);
  }
  void degrees(const char*, double& rad, double, double) { add(rad); }
  void seconds_as_us(const char*, std::uint64_t& us, double, double) { add_bits(us); }
  template <typename Int>
  void integer(const char*, Int& v, long long, long long) {
    add_bits(static_cast<std::uint64_t>(v));
  }
  void boolean(const char*, bool& b) { add_bits(b ? 1U : 0U); }
  void point(const char*, double& x, double& y, double) {
    add(x);
    add(y);
  }
  FingerprintVisitor child(const char*) { return *this; }
  void finish() {}

 private:
  void add(double x) {
    std::uint64_t b = 0;
    std::memcpy(&b, &x, sizeof b);
    add_bits(b);
  }
  void add_bits(std::uint64_t b) {
    if (out_->count < ParamsFingerprint::kCapacity) out_->bits[out_->count++] = b;
  }

  ParamsFingerprint* out_;
};

inline ParamsFingerprint fingerprint(const app::PayloadParams& p) {
  ParamsFingerprint f;
  app::PayloadParams copy = p;  // the visit functions take the struct by reference
  FingerprintVisitor v(f);
  config::visit_all(v, copy);
  return f;
}

}  // namespace cpt::fuzz
