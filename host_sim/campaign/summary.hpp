#pragma once
// The statistics of a campaign, computed from its per-run records in index order, so the
// same runs always give bit-identical numbers whatever computed them.
//
// Definitions:
// - success_rate = successes / runs; success_ci95 is the Wilson score interval at 95 %
//   (z = 1.959963984540054), which stays inside [0, 1] and is sensible at 0 and n successes.
// - Identification time: over the successful runs (Outcome::kSuccess) only.
// - Localisation error: over every run that declared a source (MissionResult::declared:
//   successes, declared-but-wrong runs and any aborted run that had declared), i.e. the
//   accuracy of the declarations the vehicle made. The same statistics over the successes
//   alone are reported as well (the *_success_* fields).
// - Percentiles (median = p50, p90) use linear interpolation between closest ranks (the
//   "type 7" definition, numpy's default, Excel's PERCENTILE.INC): for the sorted values
//   x[0..n-1], h = (n - 1) p and P(p) = x[floor h] + (h - floor h) (x[floor h + 1] - x[floor h]).
// - Mean distance travelled: over every completed run.
// A statistic over an empty set is undefined: std::nullopt here, null in the JSON. A NaN
// among the values (a mission that reported one) makes the statistics NaN (null in JSON).
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "host_sim/mission/mission_result.hpp"

namespace cpt::sim::campaign {

inline constexpr double kZ95 = 1.959963984540054;  // the 97.5 % quantile of N(0, 1)

struct Interval {
  double lo = 0.0;
  double hi = 0.0;
  friend bool operator==(const Interval&, const Interval&) = default;
};

// The Wilson score interval for `successes` out of `trials` at quantile z; empty when
// trials == 0. Throws std::invalid_argument when successes > trials or z is not positive.
std::optional<Interval> wilson_interval(std::size_t successes, std::size_t trials,
                                        double z = kZ95);

// Percentile p in [0, 1] by linear interpolation (see above); `values` need not be sorted.
// Empty when values is empty. Throws std::invalid_argument for p outside [0, 1].
std::optional<double> percentile(std::vector<double> values, double p);
std::optional<double> mean(const std::vector<double>& values);

// mean, median, p90 and max of one quantity.
struct Stats {
  std::size_t count = 0;
  std::optional<double> mean;
  std::optional<double> median;
  std::optional<double> p90;
  std::optional<double> max;
  friend bool operator==(const Stats&, const Stats&) = default;
};
Stats describe(const std::vector<double>& values);

struct CampaignSummary {
  std::size_t requested = 0;  // runs asked for
  std::size_t runs = 0;       // runs completed and summarised here
  bool interrupted = false;   // runs < requested because the campaign was cancelled
  std::size_t successes = 0;
  std::size_t declared_wrong = 0;
  std::size_t over_time = 0;
  std::size_t aborted = 0;
  std::size_t declared = 0;      // runs with a declared source (the error statistics' count)
  std::size_t declared_near_source = 0;  // of those, declared by the near-source rule
  std::size_t declared_deadline = 0;     // of those, by the deadline rule (just before T_max)
  std::size_t deadline_successes = 0;    // of the successes, declared by the deadline rule
  std::size_t home_reached = 0;
  std::optional<double> success_rate;
  std::optional<Interval> success_ci95;
  Stats time_s;              // identification time of the successes
  Stats error_m;             // localisation error of the declared sources
  Stats error_success_m;     // localisation error of the successes
  std::optional<double> mean_distance_m;      // over every run
  std::optional<double> mean_mission_time_s;  // over every run
  friend bool operator==(const CampaignSummary&, const CampaignSummary&) = default;
};

// Summarises completed runs. The first form is for a complete set (requested = runs).
CampaignSummary summarize(const std::vector<MissionResult>& results);
CampaignSummary summarize(const std::vector<MissionResult>& results, std::size_t requested);

// The summary as JSON. Keys, in this order: requested, runs, interrupted, successes,
// success_rate, success_ci95 [lo, hi], declared_wrong, over_time, aborted, declared,
// declared_near_source, declared_deadline, deadline_successes, home_reached, mean_time_s,
// median_time_s, p90_time_s, max_time_s, mean_error_m, median_error_m, p90_error_m,
// max_error_m, mean_error_success_m, median_error_success_m, max_error_success_m,
// mean_distance_m, mean_mission_time_s. Undefined values are null.
nlohmann::ordered_json to_json(const CampaignSummary& s);

// The summary for people, several lines, each ending in '\n'.
std::string to_text(const CampaignSummary& s);

// "1 run", "20 runs": `n` with the noun in the number it needs (for every message that counts).
std::string counted(std::size_t n, const char* one, const char* many);

}  // namespace cpt::sim::campaign
