#pragma once
// Undoes a chemical sensor's first-order response, so that a thin filament crossed in a
// fraction of the response time reads nearer its true concentration.
//
// A fluorometer's flow cell and optics respond as a first-order lag: the reading y follows
// the water's concentration c as  tau dy/dt = c - y.  Over one sample interval dt, with c held
// over the interval, y_k = a y_{k-1} + (1 - a) c with a = exp(-dt / tau), so
//
//   c = (y_k - a y_{k-1}) / (1 - a)
//
// exactly, for the concentration averaged over the interval with the lag's own weighting.
// Oceanographers correct CTD cells and fluorometers the same way. Crossing the young plume's
// thread (centimetres to a metre wide) at 2.5 m/s takes far less than a 0.5 s response, so
// the lagged peak of a young filament is a fraction of its concentration while an old, wide
// one reads nearly in full: compensation restores the contrast between them that the
// thresholds rely on.
//
// The price is noise: at 10 Hz and tau = 0.5 s the estimate is 5.5 y_k - 4.5 y_{k-1}, so white
// reading noise grows about 7-fold (sqrt(5.5^2 + 4.5^2)). A negative estimate (noise, or the
// lag model not matching the instrument exactly as the signal falls) is clamped to 0: the
// detector refuses negative concentrations as faults, and this is not one.
//
// The estimate is always finite. Readings within the detector's full scale (<= 1e30) give at
// most 1e30 / (1 - a), about 1e37 at the slowest response (10 s) and a 1 us interval, but the
// division overflows for larger finite readings (0 then 1e307 at 10 s and 10 Hz), and +inf
// would pass every threshold as a detection and reach the telemetry. So an estimate that
// overflows is clamped to kMaxEstimate, the largest finite double: still above every
// threshold, as the true value is, but a number that every comparison and every consumer can
// use. (A reading outside the contract, NaN or an infinity, gives kMaxEstimate for +inf and 0
// otherwise.)
//
// The estimate needs the previous reading; the first one, and one more than `max_gap_us`
// after the previous (a dropout or a stale stretch: the lag state in between is unknown), is
// passed through as it is. tau = 0 turns compensation off (every reading passes through).
#include <cmath>
#include <cstdint>
#include <limits>

namespace cpt::sensing {

// It holds only the previous reading: the response time and the longest gap are the caller's
// parameters (ChemicalDetectorParams), passed with each reading, so a new configuration applies
// from the next reading on and there is no second copy of it to keep in step.
class ResponseCompensator {
 public:
  // The largest estimate update() returns: the largest finite double.
  static constexpr double kMaxEstimate = std::numeric_limits<double>::max();

  // The compensated concentration, finite and >= 0, of a reading y (finite, >= 0) taken at
  // time_us, which must be later than the previous reading's (SensorHealth guarantees it for
  // accepted samples), for a response time tau_s (finite, >= 0; 0: off) and a longest gap
  // max_gap_us. ChemicalDetectorParams::validate() checks both.
  double update(double y, std::uint64_t time_us, double tau_s, std::uint64_t max_gap_us) {
    const bool continuous = has_previous_ && time_us > previous_time_us_ &&
                            time_us - previous_time_us_ <= max_gap_us;
    double c = y;
    if (tau_s > 0.0 && continuous) {
      const double dt_s = static_cast<double>(time_us - previous_time_us_) * 1e-6;
      const double a = std::exp(-dt_s / tau_s);
      c = (y - a * previous_) / (1.0 - a);  // a < 1: dt_s > 0 and tau_s finite
      if (!(c > 0.0)) c = 0.0;
    }
    if (!std::isfinite(c)) c = c > 0.0 ? kMaxEstimate : 0.0;  // overflowed (see above)
    previous_ = y;
    previous_time_us_ = time_us;
    has_previous_ = true;
    return c;
  }

  // Forgets the previous reading (the next one passes through).
  void reset() { has_previous_ = false; }

 private:
  double previous_ = 0.0;
  std::uint64_t previous_time_us_ = 0;
  bool has_previous_ = false;
};

}  // namespace cpt::sensing
