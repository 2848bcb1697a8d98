#pragma once
// The tuner's objective: what one candidate parameter set scores over its K runs. Minimised.
//
//   J = (1 - success_rate) + w_time * time_term + 10 * max(0, R - success_rate)
//   time_term = mean identification time of the successful runs / T_max   (some success)
//             = 1                                                           (no success)
//
// success_rate = successes / K (Outcome::kSuccess: declared within T_max and within the
// scenario's success radius). With no success the time term is its worst value, so that a
// set that never succeeds never looks better than one that does for being "fast". T_max is
// the firmware's behaviour.t_max_s (not tuned). w_time (--time-weight) defaults to 0.25:
// finding the source matters first; one more success in 50 runs (0.02) is worth 80 s of mean
// time at T_max = 1000 s.
//
// R (--min-success, default 0: no floor) is a success rate the user will not trade away for
// time: each point of success below it costs ten times more than a point above it, so with
// a time weight that makes a point above it worth little (w_time 1: 10 s), the tuner looks
// for the fastest set that still succeeds in R of its runs (a point below it costs 110 s).
// Flown J lies in [0, 1 + w_time + 10 R].
//
// A candidate that fails PayloadParams::validate() (e.g. n_min > n_ini, lambda <= track_in)
// is not flown and scores J = 2 + w_time + 10 R, worse than any flown set.
#include <cstddef>
#include <optional>
#include <vector>

#include "host_sim/mission/mission_result.hpp"

namespace cpt::sim::tuning {

struct ObjectiveOptions {
  double time_weight = 0.25;  // w_time, finite and >= 0
  double t_max_s = 1000.0;    // T_max, > 0
  double min_success = 0.0;   // R in [0, 1]; 0: no floor
  // What each point of success below R costs on top of its plain (1 - success_rate) share.
  static constexpr double kShortfallWeight = 10.0;
};

// One evaluation of a candidate, as the tuner records it.
struct EvalResult {
  bool valid = true;  // false: rejected by validate(), not flown
  std::size_t runs = 0;
  std::size_t successes = 0;
  std::optional<double> success_rate;  // empty when invalid (or no runs)
  std::optional<double> mean_time_s;   // identification time over the successes
  std::optional<double> mean_error_m;  // localisation error over the declared sources
  double objective = 0.0;              // J
  friend bool operator==(const EvalResult&, const EvalResult&) = default;
};

// Throws std::invalid_argument for a negative or non-finite weight, a non-positive T_max or
// a floor outside [0, 1].
void check(const ObjectiveOptions& options);

// J and its parts over the runs of one candidate, in run order. Throws std::invalid_argument
// for an empty set (a candidate must be flown at least once).
EvalResult score(const std::vector<MissionResult>& runs, const ObjectiveOptions& options);

// The result recorded for a candidate that fails validation: J = invalid_objective().
double invalid_objective(const ObjectiveOptions& options);
EvalResult invalid_result(const ObjectiveOptions& options);

}  // namespace cpt::sim::tuning
