#pragma once
// When a periodic sensor samples: at the first physics step at or after each multiple of its
// period (t = 0, P, 2P, ...). The sample's timestamp is that physics step's time, so it is on
// the simulation's time grid; the next release stays on the period's grid (no drift).
#include <cstdint>
#include <stdexcept>
#include <string>

namespace cpt::sim {

class SampleClock {
 public:
  explicit SampleClock(double rate_hz, const std::string& field) {
    // Bounded below too: the period in whole microseconds must fit its integer.
    if (!(rate_hz >= 1.0e-6) || !(rate_hz <= 1.0e6)) {
      throw std::invalid_argument(field + " must be in [1e-6, 1e6] Hz");
    }
    period_us_ = static_cast<std::uint64_t>(1.0e6 / rate_hz + 0.5);
    if (period_us_ == 0) period_us_ = 1;
  }
  // True when a sample is due at now_us; then arms the next release.
  bool due(std::uint64_t now_us) {
    if (now_us < next_us_) return false;
    next_us_ += ((now_us - next_us_) / period_us_ + 1) * period_us_;
    return true;
  }
  std::uint64_t period_us() const { return period_us_; }

 private:
  std::uint64_t period_us_ = 1;
  std::uint64_t next_us_ = 0;
};

}  // namespace cpt::sim
