#pragma once
// The tuning loop: an NLopt derivative-free optimiser over the chosen parameters, minimising
// the J an evaluation function returns (objective.hpp).
//
// The loop is generic over that function, so it is tested on synthetic problems; the CLI
// gives it one that flies the K common-random-number missions of a candidate.
//
// What it does with each point x NLopt proposes:
//  1. the applied values: from_search(x) per parameter (integers rounded to the nearest),
//     except that a variable at the start's own x (or a few ulps from it, as NLopt's
//     rescaling returns it) takes the start's value exactly (10^log10 of a threshold is not
//     always the threshold);
//  2. if these values were evaluated before, the recorded result is reused (a cache hit: not
//     evaluated again, but still a row of the trace, marked cached, and it counts against
//     max_evals as NLopt counts it);
//  3. otherwise, if start-with-values fails PayloadParams::validate(), J = invalid_objective
//     without calling the evaluation function (a row marked invalid);
//  4. otherwise J = evaluate(params).
// The best point is the first with the lowest J among every row; a NaN J (which no valid
// mission gives) is worse than any number, and NLopt is given invalid_objective for it.
//
// Stopping: after max_evals rows; or earlier when NLopt's steps move every search variable
// by less than 1e-4 of its range (an integer too: BOBYQA and COBYLA stop at the coarsest
// tolerance of all, and the integer's rounded value, unchanged by such steps, is a cache
// hit); or when NLopt fails (stop_reason "NLopt failed: " and its message), with the rows
// so far kept.
//
// Deterministic: the same inputs give the same trace (NLopt's random generator, used by
// CRS2, is seeded from TunerOptions::rng_seed before every run), so every MPI rank running
// this loop with the same evaluation results stays in lock-step.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "firmware/app/payload_params.hpp"
#include "host_sim/tuning/objective.hpp"
#include "host_sim/tuning/tunable_parameter.hpp"

namespace cpt::sim::tuning {

enum class Algorithm {
  kBobyqa,      // nlopt::LN_BOBYQA: local, quadratic trust-region models
  kCobyla,      // nlopt::LN_COBYLA: local, linear approximations
  kSbplx,       // nlopt::LN_SBPLX: local, Nelder-Mead on subspaces (Subplex)
  kNelderMead,  // nlopt::LN_NELDERMEAD: local simplex
  kCrs2,        // nlopt::GN_CRS2_LM: global controlled random search (uses the bounds only)
};

// "bobyqa", "cobyla", "sbplx", "neldermead", "crs2".
std::optional<Algorithm> parse_algorithm(std::string_view name);
const char* to_string(Algorithm a);
std::string algorithm_names();  // "bobyqa, cobyla, sbplx, neldermead, crs2"

using EvalFn = std::function<EvalResult(const app::PayloadParams&)>;

// One objective call.
struct TraceRow {
  std::size_t eval = 0;        // 1-based
  std::vector<double> values;  // the applied values (integers rounded), parameter units
  bool cached = false;         // a repeat of an earlier point: not evaluated again
  EvalResult result;
  double best_so_far = 0.0;    // the lowest J up to and including this row
};

struct TunerOptions {
  Algorithm algorithm = Algorithm::kBobyqa;
  std::size_t max_evals = 40;        // >= 1
  std::uint64_t rng_seed = 1;        // NLopt's random generator
  double invalid_objective = 2.25;   // J of a candidate that fails validate()
  std::function<void(const TraceRow&)> on_eval;  // after every row (progress, trace file)
};

struct TuneResult {
  std::vector<double> start_values;  // the start point, clamped into the bounds
  // The start as the loop flies it: `start` with start_values applied. Compare the best with
  // this, not with `start` itself, whose values may lie outside the bounds (a rule that is
  // off, 0, starts on at its lower bound).
  app::PayloadParams start_params;
  std::vector<TraceRow> trace;
  std::optional<std::size_t> best_row;  // index into trace; empty when nothing was evaluated
  std::vector<double> best_values;      // start_values when nothing was evaluated
  app::PayloadParams best_params;
  std::size_t evaluated = 0;   // rows that called the evaluation function
  std::size_t cache_hits = 0;
  std::size_t invalid = 0;     // rows rejected by validate() (cache hits excluded)
  bool interrupted = false;    // an evaluation threw campaign::Interrupted (Ctrl-C)
  // What an evaluation threw otherwise (a mission that failed): the run ended there, and the
  // best so far is kept as after Ctrl-C, so that hours of evaluations are not lost with it.
  // The caller rethrows it once it has kept what it keeps.
  std::exception_ptr evaluation_error;
  std::string stop_reason;
};

// Minimises J over `params` from `start` (its values clamped into the bounds; every other
// field of `start` is kept in every candidate). Throws TuningError for no parameters or
// max_evals == 0. An exception from `evaluate` ends the run with the best point so far:
// campaign::Interrupted with interrupted = true, any other with evaluation_error holding it;
// one thrown by the first evaluation, with nothing evaluated to keep, is rethrown. An NLopt failure
// ends the run with the best point so far, unless it comes before the first evaluation
// (NLopt refusing its arguments): that is thrown, as NLopt's C++ wrapper throws it.
TuneResult tune(const app::PayloadParams& start, const std::vector<TunedParameter>& params,
                const EvalFn& evaluate, const TunerOptions& options);

}  // namespace cpt::sim::tuning
