#include "host_sim/tuning/tuner.hpp"

#include <array>
#include <cmath>
#include <exception>
#include <limits>
#include <map>
#include <stdexcept>
#include <utility>

#include <nlopt.hpp>

#include "host_sim/campaign/distributed.hpp"

namespace cpt::sim::tuning {
namespace {

struct AlgorithmName {
  Algorithm algorithm;
  const char* name;
  nlopt::algorithm nlopt;
};

constexpr std::array<AlgorithmName, 5> kAlgorithms = {{
    {Algorithm::kBobyqa, "bobyqa", nlopt::LN_BOBYQA},
    {Algorithm::kCobyla, "cobyla", nlopt::LN_COBYLA},
    {Algorithm::kSbplx, "sbplx", nlopt::LN_SBPLX},
    {Algorithm::kNelderMead, "neldermead", nlopt::LN_NELDERMEAD},
    {Algorithm::kCrs2, "crs2", nlopt::GN_CRS2_LM},
}};

nlopt::algorithm nlopt_algorithm(Algorithm a) {
  for (const AlgorithmName& n : kAlgorithms) {
    if (n.algorithm == a) return n.nlopt;
  }
  throw std::invalid_argument("unknown tuning algorithm");
}

const char* describe(nlopt::result r) {
  switch (r) {
    case nlopt::MAXEVAL_REACHED: return "max-evals reached";
    case nlopt::XTOL_REACHED: return "steps below tolerance";
    case nlopt::FTOL_REACHED: return "objective change below tolerance";
    default: return "converged";
  }
}

// Whether J `j` beats the best so far, `best`: lower, and a NaN worse than any number. No
// comparison orders a NaN, so a NaN best would never be beaten.
bool beats(double j, double best) { return std::isnan(best) ? !std::isnan(j) : j < best; }

// Stop when a step moves every variable by less than this (see tuner.hpp). The same share of
// the range for an integer: BOBYQA and COBYLA keep one trust radius for all the variables and
// stop at the coarsest tolerance, so an integer's 0.05 once stopped them with every other
// variable still moving by a hundred times its own.
double step_tolerance(const TunedParameter& p) { return 1e-4 * (p.search_hi() - p.search_lo()); }

// Whether search variable `x` is the start's `start_x` but for NLopt's rescaling: BOBYQA and
// COBYLA search x / s and call back with (x / s) * s, which may be an ulp or two off. No step
// of the search is that small (its tolerance is 1e-4 of the range).
bool at_start(double x, double start_x) {
  constexpr double kRescalingUlps = 8.0;
  return std::abs(x - start_x) <=
         kRescalingUlps * std::numeric_limits<double>::epsilon() * std::abs(start_x);
}

// The state of one tune() call, reached from NLopt's C callback through its data pointer.
class Loop {
 public:
  Loop(const app::PayloadParams& start, const std::vector<TunedParameter>& params,
       const EvalFn& evaluate, const TunerOptions& options)
      : start_(start), params_(params), evaluate_(evaluate), options_(options) {}

  TuneResult run();

 private:
  static double callback(unsigned n, const double* x, double* grad, void* data);
  double objective(const double* x);
  EvalResult evaluate_values(const std::vector<double>& values, bool& cached);
  void record(std::vector<double> values, bool cached, const EvalResult& r);
  // The value parameter k takes at search variable x.
  double applied_value(std::size_t k, double x) const;
  // The optimiser with its bounds, tolerances and first steps from the start `start_x`.
  nlopt::opt make_optimiser(const std::vector<double>& start_x);
  // Ends the run after `error`, thrown by an evaluation, with the best so far (see tune()).
  void keep_best_after(const std::exception_ptr& error);

  const app::PayloadParams& start_;
  const std::vector<TunedParameter>& params_;
  const EvalFn& evaluate_;
  const TunerOptions& options_;
  nlopt::opt* opt_ = nullptr;
  std::map<std::vector<double>, EvalResult> cache_;
  std::exception_ptr error_;  // thrown by the evaluation, rethrown once NLopt has returned
  std::vector<double> start_x_;  // the start's search variables
  TuneResult result_;
};

double Loop::callback(unsigned, const double* x, double* grad, void* data) {
  (void)grad;  // derivative-free algorithms only: NLopt never asks for a gradient
  Loop& loop = *static_cast<Loop*>(data);
  try {
    return loop.objective(x);
  } catch (...) {
    // An exception must not cross NLopt's C code; NLopt's own wrapper would swallow its
    // type. Keep it and ask NLopt to stop.
    loop.error_ = std::current_exception();
    loop.opt_->force_stop();
    return loop.options_.invalid_objective;
  }
}

double Loop::objective(const double* x) {
  // Once stopped, NLopt may still call back before it notices: evaluate nothing more. The
  // budget check also holds max_evals should an algorithm overshoot its maxeval.
  if (error_ || result_.trace.size() >= options_.max_evals) {
    opt_->force_stop();
    return options_.invalid_objective;
  }
  std::vector<double> values(params_.size());
  for (std::size_t k = 0; k < params_.size(); ++k) values[k] = applied_value(k, x[k]);
  bool cached = false;
  const EvalResult r = evaluate_values(values, cached);
  record(std::move(values), cached, r);
  // A NaN J (no valid mission gives one) would leave NLopt's models NaN: it gets the score of
  // a refused candidate, worse than any flown one.
  return std::isnan(r.objective) ? options_.invalid_objective : r.objective;
}

// At the start's own search variable the start's value itself: 10^log10(v) is not always v
// (6e9 comes back as 6000000000.000003), NLopt's rescaling may return the variable an ulp
// off (a leaf of 14 m as 14.000000000000002), and the start must fly as the params file gave
// it, so that its figure is the one `cpt-sim campaign --params` gives for that file.
double Loop::applied_value(std::size_t k, double x) const {
  return at_start(x, start_x_[k]) ? result_.start_values[k] : params_[k].from_search(x);
}

EvalResult Loop::evaluate_values(const std::vector<double>& values, bool& cached) {
  if (const auto hit = cache_.find(values); hit != cache_.end()) {
    cached = true;
    ++result_.cache_hits;
    return hit->second;
  }
  const app::PayloadParams candidate = with_values(start_, params_, values);
  EvalResult r;
  if (!hal::ok(candidate.validate())) {
    r.valid = false;
    r.objective = options_.invalid_objective;
    ++result_.invalid;
  } else {
    r = evaluate_(candidate);
    ++result_.evaluated;
  }
  cache_.emplace(values, r);
  return r;
}

void Loop::record(std::vector<double> values, bool cached, const EvalResult& r) {
  TraceRow row;
  row.eval = result_.trace.size() + 1;
  row.values = std::move(values);
  row.cached = cached;
  row.result = r;
  const bool better =
      !result_.best_row || beats(r.objective, result_.trace[*result_.best_row].result.objective);
  if (better) result_.best_row = result_.trace.size();
  row.best_so_far = better ? r.objective : result_.trace[*result_.best_row].result.objective;
  result_.trace.push_back(row);
  if (options_.on_eval) options_.on_eval(result_.trace.back());
}

nlopt::opt Loop::make_optimiser(const std::vector<double>& start_x) {
  const auto n = static_cast<unsigned>(params_.size());
  nlopt::opt opt(nlopt_algorithm(options_.algorithm), n);
  std::vector<double> lo(n), hi(n), step(n), xtol(n);
  const auto step_rule = options_.algorithm == Algorithm::kBobyqa
                             ? TunedParameter::StepRule::kBobyqa
                             : TunedParameter::StepRule::kOther;
  for (unsigned k = 0; k < n; ++k) {
    lo[k] = params_[k].search_lo();
    hi[k] = params_[k].search_hi();
    step[k] = params_[k].initial_step(start_x[k], step_rule);
    xtol[k] = step_tolerance(params_[k]);
  }
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  opt.set_initial_step(step);
  opt.set_xtol_abs(xtol);
  opt.set_maxeval(static_cast<int>(options_.max_evals));
  return opt;
}

void Loop::keep_best_after(const std::exception_ptr& error) {
  std::string what;  // ": its message", when it has one
  try {
    std::rethrow_exception(error);
  } catch (const campaign::Interrupted&) {
    result_.interrupted = true;
    result_.stop_reason = "interrupted";
    return;
  } catch (const std::exception& e) {
    what = std::string(": ") + e.what();
  } catch (...) {
  }
  if (result_.trace.empty()) std::rethrow_exception(error);  // nothing to keep
  result_.evaluation_error = error;
  result_.stop_reason = "evaluation " + std::to_string(result_.trace.size() + 1) + " failed" + what;
}

TuneResult Loop::run() {
  result_.start_values = clamped_values_of(start_, params_);
  result_.start_params = with_values(start_, params_, result_.start_values);
  std::vector<double> x(params_.size());
  for (std::size_t k = 0; k < params_.size(); ++k) x[k] = params_[k].to_search(result_.start_values[k]);
  start_x_ = x;

  nlopt::opt opt = make_optimiser(x);
  opt_ = &opt;
  opt.set_min_objective(&Loop::callback, this);
  nlopt::srand(options_.rng_seed);  // CRS2's draws: the same on every run and every rank
  double f = 0.0;
  try {
    result_.stop_reason = describe(opt.optimize(x, f));
  } catch (const nlopt::forced_stop&) {
    result_.stop_reason = "max-evals reached";  // unless an evaluation threw: see below
  } catch (const nlopt::roundoff_limited&) {
    result_.stop_reason = "limited by round-off";
  } catch (const std::exception& e) {
    // NLopt's own failure: std::runtime_error (NLOPT_FAILURE, e.g. Nelder-Mead's first
    // simplex too small), std::invalid_argument (NLOPT_INVALID_ARGS) or std::bad_alloc. Keep
    // what was evaluated; before the first evaluation there is nothing to keep.
    if (result_.trace.empty()) throw;
    result_.stop_reason = std::string("NLopt failed: ") + e.what();
  }
  opt_ = nullptr;
  if (error_) keep_best_after(error_);

  result_.best_values = result_.best_row ? result_.trace[*result_.best_row].values : result_.start_values;
  result_.best_params = with_values(start_, params_, result_.best_values);
  return std::move(result_);
}

}  // namespace

std::optional<Algorithm> parse_algorithm(std::string_view name) {
  for (const AlgorithmName& n : kAlgorithms) {
    if (name == n.name) return n.algorithm;
  }
  return std::nullopt;
}

const char* to_string(Algorithm a) {
  for (const AlgorithmName& n : kAlgorithms) {
    if (n.algorithm == a) return n.name;
  }
  return "unknown";
}

std::string algorithm_names() {
  std::string out;
  for (const AlgorithmName& n : kAlgorithms) out += (out.empty() ? "" : ", ") + std::string(n.name);
  return out;
}

TuneResult tune(const app::PayloadParams& start, const std::vector<TunedParameter>& params,
                const EvalFn& evaluate, const TunerOptions& options) {
  if (params.empty()) throw TuningError("tune: no parameter to tune");
  if (options.max_evals < 1) throw TuningError("tune: max-evals must be at least 1");
  if (!evaluate) throw std::invalid_argument("tune: no evaluation function");
  return Loop(start, params, evaluate, options).run();
}

}  // namespace cpt::sim::tuning
