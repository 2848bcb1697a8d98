#include "host_sim/tuning/objective.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "host_sim/campaign/summary.hpp"

namespace cpt::sim::tuning {

void check(const ObjectiveOptions& options) {
  if (!std::isfinite(options.time_weight) || options.time_weight < 0.0) {
    throw std::invalid_argument("the time weight must be finite and >= 0");
  }
  if (!std::isfinite(options.t_max_s) || options.t_max_s <= 0.0) {
    throw std::invalid_argument("T_max must be finite and > 0");
  }
  if (!(options.min_success >= 0.0 && options.min_success <= 1.0)) {
    throw std::invalid_argument("the minimum success rate must be in [0, 1]");
  }
}

EvalResult score(const std::vector<MissionResult>& runs, const ObjectiveOptions& options) {
  check(options);
  if (runs.empty()) throw std::invalid_argument("score: no runs to score");
  // The campaign's own statistics, so that the tuner and `cpt-sim campaign` agree on what a
  // success rate and a mean time are.
  const campaign::CampaignSummary s = campaign::summarize(runs);
  EvalResult r;
  r.runs = s.runs;
  r.successes = s.successes;
  r.success_rate = s.success_rate;
  r.mean_time_s = s.time_s.mean;
  r.mean_error_m = s.error_m.mean;
  const double time_term = r.mean_time_s ? *r.mean_time_s / options.t_max_s : 1.0;
  const double shortfall = std::max(0.0, options.min_success - *s.success_rate);
  r.objective = (1.0 - *s.success_rate) + options.time_weight * time_term +
                ObjectiveOptions::kShortfallWeight * shortfall;
  return r;
}

double invalid_objective(const ObjectiveOptions& options) {
  return 2.0 + options.time_weight + ObjectiveOptions::kShortfallWeight * options.min_success;
}

EvalResult invalid_result(const ObjectiveOptions& options) {
  EvalResult r;
  r.valid = false;
  r.objective = invalid_objective(options);
  return r;
}

}  // namespace cpt::sim::tuning
