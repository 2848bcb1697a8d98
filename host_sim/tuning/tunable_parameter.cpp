#include "host_sim/tuning/tunable_parameter.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <set>

#include "firmware/app/payload_app.hpp"

namespace cpt::sim::tuning {
namespace {

constexpr double kLcdpCapacity = static_cast<double>(app::PayloadApp::kLcdpCapacity);
constexpr double kDegPerRad = 180.0 / std::numbers::pi;

// Nearest integer, held inside the field's type so that no value can wrap around.
template <typename Int>
Int to_count(double v) {
  const double r = std::round(v);
  const double top = static_cast<double>(std::numeric_limits<Int>::max());
  return static_cast<Int>(std::clamp(r, 0.0, top));
}

// The limits are those the params-file reader and validate() accept (an exclusive zero
// becomes a small positive number); the default bounds are a plausible region around the
// paper scenario's values (Scenario::default_firmware), not the firmware's limits.
const std::vector<TunableParameter> kCatalogue = {
    {"siz.eps_f_m", "m", 2.0, 50.0, 0.1, siz::SizParams::kMaxEpsF_m, false, Scale::kLinear,
     [](const app::PayloadParams& p) { return p.siz.eps_f_m; },
     [](app::PayloadParams& p, double v) { p.siz.eps_f_m = v; }},
    {"siz.n_min", "", 2.0, 12.0, 1.0, kLcdpCapacity, true, Scale::kLinear,
     [](const app::PayloadParams& p) { return static_cast<double>(p.siz.n_min); },
     [](app::PayloadParams& p, double v) { p.siz.n_min = to_count<std::uint16_t>(v); }},
    {"siz.n_ini", "", 2.0, 20.0, 1.0, kLcdpCapacity, true, Scale::kLinear,
     [](const app::PayloadParams& p) { return static_cast<double>(p.siz.n_ini); },
     [](app::PayloadParams& p, double v) { p.siz.n_ini = to_count<std::uint16_t>(v); }},
    {"siz.endpoint_gap_fraction", "", 0.0, 1.0, 0.0, siz::SizParams::kMaxGapFraction, false,
     Scale::kLinear, [](const app::PayloadParams& p) { return p.siz.endpoint_gap_fraction; },
     [](app::PayloadParams& p, double v) { p.siz.endpoint_gap_fraction = v; }},
    {"siz.cross_flow_front_count", "", 1.0, 6.0, 1.0, kLcdpCapacity, true, Scale::kLinear,
     [](const app::PayloadParams& p) { return static_cast<double>(p.siz.cross_flow_front_count); },
     [](app::PayloadParams& p, double v) {
       p.siz.cross_flow_front_count = to_count<std::uint16_t>(v);
     }},
    {"siz.anchor_radius_m", "m", 0.0, 10.0, 0.0, siz::SizParams::kMaxAnchorRadius_m, false,
     Scale::kLinear, [](const app::PayloadParams& p) { return p.siz.anchor_radius_m; },
     [](app::PayloadParams& p, double v) { p.siz.anchor_radius_m = v; }},
    {"siz.anchor_shift_m", "m", 0.0, 8.0, 0.0, siz::SizParams::kMaxShift_m, false,
     Scale::kLinear, [](const app::PayloadParams& p) { return p.siz.anchor_shift_m; },
     [](app::PayloadParams& p, double v) { p.siz.anchor_shift_m = v; }},
    {"behaviour.lambda_s", "s", 2.0, 30.0, 0.1, 600.0, false, Scale::kLinear,
     [](const app::PayloadParams& p) { return p.behaviour.lambda_s; },
     [](app::PayloadParams& p, double v) { p.behaviour.lambda_s = v; }},
    {"behaviour.beta_deg", "deg", 0.0, 40.0, 0.0, 89.9, false, Scale::kLinear,
     [](const app::PayloadParams& p) { return p.behaviour.beta_rad * kDegPerRad; },
     [](app::PayloadParams& p, double v) { p.behaviour.beta_rad = v / kDegPerRad; }},
    {"behaviour.track_in_s", "s", 0.5, 15.0, 0.1, 600.0, false, Scale::kLinear,
     [](const app::PayloadParams& p) { return p.behaviour.track_in_s; },
     [](app::PayloadParams& p, double v) { p.behaviour.track_in_s = v; }},
    {"behaviour.cast_deg", "deg", 10.0, 89.0, 0.1, 90.0, false, Scale::kLinear,
     [](const app::PayloadParams& p) { return p.behaviour.cast_rad * kDegPerRad; },
     [](app::PayloadParams& p, double v) { p.behaviour.cast_rad = v / kDegPerRad; }},
    {"near_source.concentration", "sensor units", 1.5e10, 1e11, 1e-3, 1e30, false,
     Scale::kLog10, [](const app::PayloadParams& p) { return p.near_source.concentration; },
     [](app::PayloadParams& p, double v) { p.near_source.concentration = v; }},
    {"near_source.upflow_shift_m", "m", 0.0, 5.0, 0.0, siz::NearSourceParams::kMaxShift_m, false,
     Scale::kLinear, [](const app::PayloadParams& p) { return p.near_source.upflow_shift_m; },
     [](app::PayloadParams& p, double v) { p.near_source.upflow_shift_m = v; }},
    {"near_source.confirm_samples", "", 1.0, 3.0, 1.0,
     static_cast<double>(siz::NearSourceParams::kMaxConfirmSamples), true, Scale::kLinear,
     [](const app::PayloadParams& p) { return static_cast<double>(p.near_source.confirm_samples); },
     [](app::PayloadParams& p, double v) {
       p.near_source.confirm_samples = to_count<std::uint8_t>(v);
     }},
    {"cloverleaf.leaf_length_m", "m", 13.0, 40.0, 0.1, 1000.0, false, Scale::kLinear,
     [](const app::PayloadParams& p) { return p.cloverleaf.leaf_length_m; },
     [](app::PayloadParams& p, double v) { p.cloverleaf.leaf_length_m = v; }},
    {"cloverleaf.repetitions", "", 1.0, 4.0, 1.0, 10.0, true, Scale::kLinear,
     [](const app::PayloadParams& p) { return static_cast<double>(p.cloverleaf.repetitions); },
     [](app::PayloadParams& p, double v) { p.cloverleaf.repetitions = to_count<std::uint8_t>(v); }},
    {"detector.threshold", "sensor units", 1e8, 1e11, 1e-3, 1e30, false, Scale::kLog10,
     [](const app::PayloadParams& p) { return p.detector.threshold; },
     [](app::PayloadParams& p, double v) { p.detector.threshold = v; }},
    {"find_plume.lane_spacing_m", "m", 5.0, 50.0, 0.1, 1000.0, false, Scale::kLinear,
     [](const app::PayloadParams& p) { return p.find_plume.lane_spacing_m; },
     [](app::PayloadParams& p, double v) { p.find_plume.lane_spacing_m = v; }},
    {"find_plume.trace_threshold", "sensor units", 3e8, 5e9, 1e-3, 1e30, false, Scale::kLog10,
     [](const app::PayloadParams& p) { return p.find_plume.trace_threshold; },
     [](app::PayloadParams& p, double v) { p.find_plume.trace_threshold = v; }},
    {"find_plume.focus_half_width_m", "m", 5.0, 50.0, 0.1, 1000.0, false, Scale::kLinear,
     [](const app::PayloadParams& p) { return p.find_plume.focus_half_width_m; },
     [](app::PayloadParams& p, double v) { p.find_plume.focus_half_width_m = v; }},
};

std::string quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

std::string shortest(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

double parse_bound(std::string_view text, std::string_view spec) {
  double v = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec != std::errc() || ptr != end) {
    throw TuningError("--param " + quoted(spec) + ": bound " + quoted(text) + " is not a number");
  }
  return v;
}

}  // namespace

const std::vector<TunableParameter>& catalogue() { return kCatalogue; }

const TunableParameter* find_parameter(std::string_view name) {
  for (const TunableParameter& p : kCatalogue) {
    if (name == p.name) return &p;
  }
  return nullptr;
}

std::string catalogue_names() {
  std::string out;
  for (const TunableParameter& p : kCatalogue) out += (out.empty() ? "" : ", ") + std::string(p.name);
  return out;
}

TunedParameter::TunedParameter(const TunableParameter& spec, double lo, double hi)
    : spec_(&spec), lo_(lo), hi_(hi) {
  const std::string who = std::string(spec.name) + ": ";
  if (!std::isfinite(lo) || !std::isfinite(hi)) throw TuningError(who + "bounds must be finite");
  if (!(lo < hi)) {
    throw TuningError(who + "lower bound " + shortest(lo) + " must be below the upper bound " +
                      shortest(hi));
  }
  if (lo < spec.limit_lo || hi > spec.limit_hi) {
    throw TuningError(who + "bounds must lie within [" + shortest(spec.limit_lo) + ", " +
                      shortest(spec.limit_hi) + "]");
  }
  if (spec.integer && (lo != std::round(lo) || hi != std::round(hi))) {
    throw TuningError(who + "an integer parameter needs integer bounds, not " + shortest(lo) +
                      ":" + shortest(hi));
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

double TunedParameter::clamp(double value) const { return std::clamp(value, lo_, hi_); }

TunedParameter parse_parameter_spec(std::string_view spec) {
  const std::size_t eq = spec.find('=');
  const std::string_view name = spec.substr(0, eq);
  const TunableParameter* p = find_parameter(name);
  if (p == nullptr) {
    throw TuningError("--param " + quoted(spec) + ": unknown parameter " + quoted(name) +
                      " (tunable: " + catalogue_names() + ")");
  }
  if (eq == std::string_view::npos) return TunedParameter(*p, p->default_lo, p->default_hi);
  const std::string_view range = spec.substr(eq + 1);
  const std::size_t colon = range.find(':');
  if (colon == std::string_view::npos) {
    throw TuningError("--param " + quoted(spec) + ": bounds must be written LO:HI");
  }
  const double lo = parse_bound(range.substr(0, colon), spec);
  const double hi = parse_bound(range.substr(colon + 1), spec);
  try {
    return TunedParameter(*p, lo, hi);
  } catch (const TuningError& e) {
    throw TuningError("--param " + quoted(spec) + ": " + e.what());
  }
}

std::vector<TunedParameter> parse_parameter_specs(const std::vector<std::string>& specs) {
  if (specs.empty()) throw TuningError("--param: name at least one parameter (" + catalogue_names() + ")");
  std::vector<TunedParameter> out;
  std::set<std::string> seen;
  for (const std::string& s : specs) {
    out.push_back(parse_parameter_spec(s));
    if (!seen.insert(out.back().name()).second) {
      throw TuningError("--param " + quoted(s) + ": parameter " + quoted(out.back().name()) +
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
