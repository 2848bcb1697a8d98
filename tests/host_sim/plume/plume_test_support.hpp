#pragma once
// Shared helpers of the plume tests.
#include <cmath>
#include <cstdint>
#include <vector>

#include "host_sim/plume/plume_model.hpp"

namespace cpt::sim::test {

// Simulated durations of the statistical tests are multiplied by this. Under the sanitizers
// (Debug, CPT_PLUME_QUICK_TESTS) a quarter keeps the suite within its CI budget; every
// tolerance below is chosen to hold at both lengths for the fixed seeds used.
#if defined(CPT_PLUME_QUICK_TESTS)
inline constexpr double kTimeScale = 0.25;
#else
inline constexpr double kTimeScale = 1.0;
#endif

// Runs n steps of dt.
inline void run_for(PlumeModel& m, double seconds, double dt = 0.01) {
  const auto n = static_cast<long>(std::llround(seconds / dt));
  for (long k = 0; k < n; ++k) m.advance(dt);
}

struct MeanStd {
  double mean = 0.0;
  double std = 0.0;
};

inline MeanStd mean_std(const std::vector<double>& v) {
  MeanStd r;
  if (v.empty()) return r;
  for (double x : v) r.mean += x;
  r.mean /= static_cast<double>(v.size());
  double s2 = 0.0;
  for (double x : v) s2 += (x - r.mean) * (x - r.mean);
  r.std = v.size() > 1 ? std::sqrt(s2 / static_cast<double>(v.size() - 1)) : 0.0;
  return r;
}

// No meander, no dispersion: the wind is the mean flow everywhere, filaments are carried
// deterministically.
inline PlumeParams quiet_params() {
  PlumeParams p;
  p.meander.gain = 0.0;
  p.centre_rel_dispersion_mps = 0.0;
  return p;
}

}  // namespace cpt::sim::test
