#pragma once
// The firmware parameters `cpt-sim tune` may search, and a chosen parameter with its bounds.
//
// Each catalogue entry is named by its params-JSON key ("section.key", as in a params file:
// see host_sim/scenario/firmware_params_json.cpp), in the JSON's units (degrees for angles),
// with default search bounds, the range the firmware accepts (user bounds must lie inside
// it), whether it is an integer, and whether it is searched in log10 space.
//
// The optimiser always searches a continuous variable x per parameter:
//   - linear parameters: x = value;
//   - log10 parameters (the detection, trace, near-source and deadline thresholds, which
//     span decades): x = log10(value);
//   - integer parameters: x is continuous and from_search() rounds it to the nearest integer
//     (halves away from zero) before the value is applied. Nearby x then give the same
//     value, which is why the tuner caches evaluations by the applied values.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "firmware/app/payload_params.hpp"
#include "host_sim/scenario/firmware_params_json.hpp"

namespace cpt::sim::tuning {

// Bad tuning input (an unknown parameter, bad bounds, ...); the message names the culprit.
struct TuningError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

enum class Scale { kLinear, kLog10 };

struct TunableParameter {
  const char* name;   // the params-JSON key, e.g. "siz.eps_f_m"
  const char* unit;   // for --help, e.g. "m", "deg", "" for a count
  double default_lo;  // default search bounds, in the parameter's units
  double default_hi;
  // What a params file accepts for the key (firmware_params_json's numeric_param_key): user
  // bounds must lie in [limit_lo, limit_hi], or (limit_lo, limit_hi] when limit_lo_exclusive.
  double limit_lo;
  double limit_hi;
  bool limit_lo_exclusive;
  bool integer;
  Scale scale;

  // The key's value in `p`, and `p` with it set (integers rounded), as a params file would.
  double get(const app::PayloadParams& p) const;
  void set(app::PayloadParams& p, double value) const;
};

// Every tunable parameter, in a fixed order.
const std::vector<TunableParameter>& catalogue();
// The entry named `name`, or nullptr.
const TunableParameter* find_parameter(std::string_view name);
// "siz.eps_f_m, siz.n_min, ..." for messages and --help.
std::string catalogue_names();

// A parameter chosen for a tuning run, with its search bounds [lo, hi] (parameter units).
class TunedParameter {
 public:
  // Throws TuningError naming the parameter unless limit_lo <= lo < hi <= limit_hi (lo above
  // limit_lo where that is excluded, and above 0 for a log10 search), both finite, and
  // integers for an integer parameter.
  TunedParameter(const TunableParameter& spec, double lo, double hi);

  const TunableParameter& spec() const { return *spec_; }
  const char* name() const { return spec_->name; }
  bool integer() const { return spec_->integer; }
  double lo() const { return lo_; }
  double hi() const { return hi_; }

  // The optimiser's variable and its bounds.
  double to_search(double value) const;
  double from_search(double x) const;  // clamped into [lo, hi], rounded for an integer
  double search_lo() const { return to_search(lo_); }
  double search_hi() const { return to_search(hi_); }
  // NLopt's first step from `start_x` (a search variable): a quarter of the search range
  // (NLopt's own default is poor at these scales, e.g. a step of 1 across [1e8, 1e11]), but
  // no more than the start's distance to the nearer bound when it lies strictly inside.
  // BOBYQA moves a start that lies closer than one step to a bound (onto the bound or one
  // step from it), so its first evaluation would not be the start the user gave; a start on
  // a bound is kept. The step is at least 1 % of the range, so a start closer than that to
  // a bound may still be moved, by less than 1 % of the range. An integer's step is at least
  // 1, so that the first steps reach other integers (both neighbours from inside; from a
  // bound the neighbour and then, with BOBYQA's second step twice as far, the next), and at
  // most its range; with kBobyqa at most 0.45 of its range: BOBYQA refuses a step above half
  // the range, and one of exactly half may fail its check after it rescales the steps (2 in
  // [1, 3] steps 0.9). With a range of 1 only BOBYQA's second step from a bound (0.9, from 2
  // in [1, 2] to 1.1) reaches the other integer; COBYLA, Sbplx and Nelder-Mead step 1.
  enum class StepRule { kBobyqa, kOther };
  double initial_step(double start_x, StepRule rule = StepRule::kBobyqa) const;

  double clamp(double value) const;

 private:
  const TunableParameter* spec_;
  double lo_;
  double hi_;
};

// "NAME" (default bounds) or "NAME=LO:HI"; throws TuningError naming the bad part.
TunedParameter parse_parameter_spec(std::string_view spec);
// Every spec of the repeated --param option; at least one, no name twice.
std::vector<TunedParameter> parse_parameter_specs(const std::vector<std::string>& specs);

// The values (parameter units) of `params` read from `p`.
std::vector<double> values_of(const app::PayloadParams& p, const std::vector<TunedParameter>& params);
// `base` with values[k] set for params[k] (integers rounded). No validation: the caller
// checks PayloadParams::validate().
app::PayloadParams with_values(const app::PayloadParams& base,
                               const std::vector<TunedParameter>& params,
                               const std::vector<double>& values);
// The tuner's starting point: `p`'s values clamped into each parameter's bounds.
std::vector<double> clamped_values_of(const app::PayloadParams& p,
                                      const std::vector<TunedParameter>& params);

}  // namespace cpt::sim::tuning
