#include "host_sim/tuning/tunable_parameter.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>

#include "host_sim/text/shortest_number.hpp"

namespace cpt::sim::tuning {
namespace {

// The searchable keys with their default search bounds: a plausible region around the paper
// scenario's values (Scenario::default_firmware), not the firmware's limits. What the firmware
// accepts, whether a key is an integer and how its value is read and written all come from
// the params-file map (firmware_params_json.cpp), so that map is the only list of fields.
// The detection threshold's default bounds end below the near-source rule's (a detection
// threshold at or above it is refused), so that no default search wastes evaluations there.
struct CatalogueEntry {
  const char* name;
  const char* unit;
  double default_lo;
  double default_hi;
  Scale scale;
};

constexpr CatalogueEntry kEntries[] = {
    {"siz.eps_f_m", "m", 2.0, 50.0, Scale::kLinear},
    {"siz.n_min", "", 2.0, 12.0, Scale::kLinear},
    {"siz.n_ini", "", 2.0, 20.0, Scale::kLinear},
    {"siz.endpoint_gap_fraction", "", 0.0, 1.0, Scale::kLinear},
    {"siz.cross_flow_front_count", "", 1.0, 6.0, Scale::kLinear},
    {"siz.anchor_radius_m", "m", 0.0, 10.0, Scale::kLinear},
    {"siz.anchor_shift_m", "m", 0.0, 8.0, Scale::kLinear},
    {"behaviour.lambda_s", "s", 2.0, 30.0, Scale::kLinear},
    {"behaviour.beta_deg", "deg", 0.0, 40.0, Scale::kLinear},
    {"behaviour.track_in_s", "s", 0.5, 15.0, Scale::kLinear},
    {"behaviour.cast_deg", "deg", 10.0, 89.0, Scale::kLinear},
    {"near_source.concentration", "sensor units", 1.5e10, 1e11, Scale::kLog10},
    {"near_source.upflow_shift_m", "m", 0.0, 5.0, Scale::kLinear},
    {"near_source.confirm_samples", "", 1.0, 3.0, Scale::kLinear},
    {"deadline.min_concentration", "sensor units", 6e9, 5e10, Scale::kLog10},
    {"cloverleaf.leaf_length_m", "m", 13.0, 40.0, Scale::kLinear},
    {"cloverleaf.repetitions", "", 1.0, 4.0, Scale::kLinear},
    {"cloverleaf.leaves", "", 2.0, 5.0, Scale::kLinear},
    {"detector.threshold", "sensor units", 1e8, 1e10, Scale::kLog10},
    {"detector.response_time_s", "s", 0.0, 1.5, Scale::kLinear},
    {"find_plume.lane_spacing_m", "m", 5.0, 50.0, Scale::kLinear},
    {"find_plume.trace_threshold", "sensor units", 3e8, 5e9, Scale::kLog10},
    {"find_plume.focus_half_width_m", "m", 5.0, 50.0, Scale::kLinear},
    {"find_plume.focus_widen_m", "m", 0.0, 20.0, Scale::kLinear},
    // Where the lanes turn: one turning radius inside the area by default, which the paper's
    // source at x = 10 happens to suit (README, "The source elsewhere in the area").
    {"find_plume.edge_margin_m", "m", 5.0, 25.0, Scale::kLinear},
};

std::vector<TunableParameter> build_catalogue() {
  std::vector<TunableParameter> out;
  for (const CatalogueEntry& e : kEntries) {
    const std::optional<NumericParamKey> key = numeric_param_key(e.name);
    // A programming error, caught by the first test that touches the catalogue.
    if (!key) throw std::logic_error(std::string("tuning catalogue: ") + e.name +
                                     " is not a numeric key of a params file");
    out.push_back({e.name, e.unit, e.default_lo, e.default_hi, key->lo, key->hi,
                   key->lo_exclusive, key->integer, e.scale});
  }
  return out;
}

// The largest first step of an integer, as a fraction of its range (see initial_step in the
// header): BOBYQA refuses a step above half the range, and one of exactly half may fail its
// check after it rescales the steps.
constexpr double kMaxIntegerStep = 0.45;

std::string in_quotes(std::string_view s) { return "'" + std::string(s) + "'"; }

double parse_bound(std::string_view text, std::string_view spec) {
  double v = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec != std::errc() || ptr != end) {
    throw TuningError("--param " + in_quotes(spec) + ": bound " + in_quotes(text) +
                      " is not a number");
  }
  return v;
}

}  // namespace

const std::vector<TunableParameter>& catalogue() {
  static const std::vector<TunableParameter> entries = build_catalogue();
  return entries;
}

double TunableParameter::get(const app::PayloadParams& p) const {
  return numeric_param_value(p, name);
}

void TunableParameter::set(app::PayloadParams& p, double value) const {
  set_numeric_param(p, name, value);
}

const TunableParameter* find_parameter(std::string_view name) {
  for (const TunableParameter& p : catalogue()) {
    if (name == p.name) return &p;
  }
  return nullptr;
}

std::string catalogue_names() {
  std::string out;
  for (const TunableParameter& p : catalogue()) {
    out += (out.empty() ? "" : ", ") + std::string(p.name);
  }
  return out;
}

TunedParameter::TunedParameter(const TunableParameter& spec, double lo, double hi)
    : spec_(&spec), lo_(lo), hi_(hi) {
  const std::string who = std::string(spec.name) + ": ";
  if (!std::isfinite(lo) || !std::isfinite(hi)) throw TuningError(who + "bounds must be finite");
  if (!(lo < hi)) {
    throw TuningError(who + "lower bound " + shortest_number(lo) +
                      " must be below the upper bound " + shortest_number(hi));
  }
  // A log10 search needs a positive lower bound even where the key accepts 0 (0: off).
  const bool lo_exclusive =
      spec.limit_lo_exclusive || (spec.scale == Scale::kLog10 && spec.limit_lo <= 0.0);
  if (lo < spec.limit_lo || (lo_exclusive && lo <= spec.limit_lo) || hi > spec.limit_hi) {
    throw TuningError(who + "bounds must lie within " + (lo_exclusive ? "(" : "[") +
                      shortest_number(spec.limit_lo) + ", " + shortest_number(spec.limit_hi) + "]");
  }
  if (spec.integer && (lo != std::round(lo) || hi != std::round(hi))) {
    throw TuningError(who + "an integer parameter needs integer bounds, not " +
                      shortest_number(lo) + ":" + shortest_number(hi));
  }
}

double TunedParameter::to_search(double value) const {
  return spec_->scale == Scale::kLog10 ? std::log10(value) : value;
}

double TunedParameter::from_search(double x) const {
  const double value = spec_->scale == Scale::kLog10 ? std::pow(10.0, x) : x;
  // NLopt stays inside the search bounds, but 10^log10(hi) may land an ulp beyond hi.
  const double inside = clamp(value);
  return spec_->integer ? std::round(inside) : inside;
}

double TunedParameter::initial_step(double start_x, StepRule rule) const {
  const double range = search_hi() - search_lo();
  const double quarter = 0.25 * range;
  const double to_bound = std::min(start_x - search_lo(), search_hi() - start_x);
  // On a bound (or outside) BOBYQA keeps the start and steps inward; inside, the step stays
  // within the nearer bound, so that BOBYQA does not move the start.
  const double step =
      to_bound > 0.0 ? std::max(0.01 * range, std::min(quarter, to_bound)) : quarter;
  if (!integer()) return step;
  // An integer's first steps must land on other integers. From inside, a step of 0.5 from 2
  // reaches 2.5 (3) but 1.5 rounds back to 2, a cache hit that never tries 1; any step in
  // (0.5, 1.5) reaches both neighbours. From a bound BOBYQA steps once and then twice as far
  // inward: from 4 in [2, 4] a step of 0.75 reaches 3.25 (3) and then 2.5 (3 again); a step
  // in (0.75, 1.25) reaches both 3 and 2. So at least 1, and for BOBYQA at most 0.45 of the
  // range: it refuses a step above half, and one of exactly half may fail its check after it
  // rescales the steps ("insufficient space between the bounds"). With a range of 1 only
  // BOBYQA's second step from a bound (0.9) can reach the other one; the others step back
  // inside from a bound a step would cross, so 1 reaches it at once.
  const double at_least_one = std::max(step, 1.0);
  return rule == StepRule::kBobyqa ? std::min(at_least_one, kMaxIntegerStep * range)
                                   : std::min(at_least_one, range);
}

double TunedParameter::clamp(double value) const { return std::clamp(value, lo_, hi_); }

TunedParameter parse_parameter_spec(std::string_view spec) {
  const std::size_t eq = spec.find('=');
  const std::string_view name = spec.substr(0, eq);
  const TunableParameter* p = find_parameter(name);
  if (p == nullptr) {
    throw TuningError("--param " + in_quotes(spec) + ": unknown parameter " + in_quotes(name) +
                      " (tunable: " + catalogue_names() + ")");
  }
  if (eq == std::string_view::npos) return TunedParameter(*p, p->default_lo, p->default_hi);
  const std::string_view range = spec.substr(eq + 1);
  const std::size_t colon = range.find(':');
  if (colon == std::string_view::npos) {
    throw TuningError("--param " + in_quotes(spec) + ": bounds must be written LO:HI");
  }
  const double lo = parse_bound(range.substr(0, colon), spec);
  const double hi = parse_bound(range.substr(colon + 1), spec);
  try {
    return TunedParameter(*p, lo, hi);
  } catch (const TuningError& e) {
    throw TuningError("--param " + in_quotes(spec) + ": " + e.what());
  }
}

std::vector<TunedParameter> parse_parameter_specs(const std::vector<std::string>& specs) {
  if (specs.empty()) throw TuningError("--param: name at least one parameter (" + catalogue_names() + ")");
  std::vector<TunedParameter> out;
  std::set<std::string> seen;
  for (const std::string& s : specs) {
    out.push_back(parse_parameter_spec(s));
    if (!seen.insert(out.back().name()).second) {
      throw TuningError("--param " + in_quotes(s) + ": parameter " + in_quotes(out.back().name()) +
                        " is given twice");
    }
  }
  return out;
}

std::vector<double> values_of(const app::PayloadParams& p, const std::vector<TunedParameter>& params) {
  std::vector<double> v;
  v.reserve(params.size());
  for (const TunedParameter& t : params) v.push_back(t.spec().get(p));
  return v;
}

app::PayloadParams with_values(const app::PayloadParams& base,
                               const std::vector<TunedParameter>& params,
                               const std::vector<double>& values) {
  if (values.size() != params.size()) throw std::invalid_argument("with_values: size mismatch");
  app::PayloadParams p = base;
  for (std::size_t k = 0; k < params.size(); ++k) params[k].spec().set(p, values[k]);
  return p;
}

std::vector<double> clamped_values_of(const app::PayloadParams& p,
                                      const std::vector<TunedParameter>& params) {
  std::vector<double> v = values_of(p, params);
  for (std::size_t k = 0; k < params.size(); ++k) v[k] = params[k].clamp(v[k]);
  return v;
}

}  // namespace cpt::sim::tuning
