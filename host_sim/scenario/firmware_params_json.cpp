#include "host_sim/scenario/firmware_params_json.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <utility>

#include "firmware/app/payload_app.hpp"

#include "host_sim/scenario/json_writer.hpp"

namespace cpt::sim {
namespace {

// SIZ_F's queue capacity in the payload application.
constexpr auto kLcdpCapacity = static_cast<long long>(app::PayloadApp::kLcdpCapacity);

// One visit per struct: the key names, units and ranges of the firmware's parameters.
template <typename V>
void visit(V& v, app::MissionParams& m) {
  v.point("area_min_m", m.operation_area.min_m.x, m.operation_area.min_m.y);
  v.point("area_max_m", m.operation_area.max_m.x, m.operation_area.max_m.y);
  v.point("home_m", m.home_m.x, m.home_m.y);
  v.number("geofence_margin_m", m.geofence_margin_m, 0, 1000);
  v.number("cruise_speed_mps", m.cruise_speed_mps, 0, 5, Bound::kExclusive);
  v.number("depth_m", m.depth_m, 0, 1000);
  v.number("lookahead_m", m.lookahead_m, 0, 1000, Bound::kExclusive);
  v.number("navigation_max_age_s", m.navigation_max_age_s, 0, 60, Bound::kExclusive);
  v.number("home_arrival_radius_m", m.home_arrival_radius_m, 0, 1000, Bound::kExclusive);
  v.boolean("auto_start", m.auto_start);
}

template <typename V>
void visit(V& v, sensing::ChemicalDetectorParams& p) {
  v.number("threshold", p.threshold, 0, 1e30, Bound::kExclusive);
  v.seconds_as_us("max_age_s", p.max_age_us, 0.001, 60);
}

template <typename V>
void visit(V& v, sensing::FlowEstimatorParams& p) {
  v.seconds_as_us("max_sample_age_s", p.max_sample_age_us, 0.001, 60);
  v.number("max_flow_speed_mps", p.max_flow_speed_mps, 0, 50, Bound::kExclusive);
  v.number("max_dvl_speed_mps", p.max_dvl_speed_mps, 0, 50, Bound::kExclusive);
  v.integer("window_samples", p.window_samples, 1, sensing::kFlowWindowCapacity);
  v.seconds_as_us("window_max_age_s", p.window_max_age_us, 0.001, 600);
  v.integer("min_samples", p.min_samples, 1, sensing::kFlowWindowCapacity);
  v.number("min_resultant_ratio", p.min_resultant_ratio, 0, 1, Bound::kExclusive);
  v.number("min_mean_flow_mps", p.min_mean_flow_mps, 0, 50, Bound::kExclusive);
}

template <typename V>
void visit(V& v, behaviour::BehaviourParams& p) {
  v.number("track_in_s", p.track_in_s, 0, 600, Bound::kExclusive);
  v.number("lambda_s", p.lambda_s, 0, 600, Bound::kExclusive);
  v.degrees("beta_deg", p.beta_rad, 0, 89.9);
  v.degrees("cast_deg", p.cast_rad, 0, 90);
  v.number("t_max_s", p.t_max_s, 0, 1e6, Bound::kExclusive);
  v.number("navigation_timeout_s", p.navigation_timeout_s, 0, 3600, Bound::kExclusive);
}

template <typename V>
void visit(V& v, siz::SizParams& p) {
  v.number("eps_f_m", p.eps_f_m, 0, siz::SizParams::kMaxEpsF_m, Bound::kExclusive);
  v.integer("n_ini", p.n_ini, 1, kLcdpCapacity);
  v.integer("n_min", p.n_min, 1, kLcdpCapacity);
  v.boolean("mean_flow_frame", p.mean_flow_frame);
  v.boolean("hold_while_front_advances", p.hold_while_front_advances);
  v.number("endpoint_gap_fraction", p.endpoint_gap_fraction, 0,
           siz::SizParams::kMaxGapFraction, Bound::kInclusive);
  v.number("endpoint_max_shift_m", p.endpoint_max_shift_m, 0, siz::SizParams::kMaxShift_m,
           Bound::kInclusive);
  v.integer("cross_flow_front_count", p.cross_flow_front_count, 1, kLcdpCapacity);
  v.number("anchor_radius_m", p.anchor_radius_m, 0, siz::SizParams::kMaxAnchorRadius_m);
  v.number("anchor_shift_m", p.anchor_shift_m, 0, siz::SizParams::kMaxShift_m);
}

template <typename V>
void visit(V& v, siz::NearSourceParams& p) {
  v.number("concentration", p.concentration, 0, 1e30);
  v.number("upflow_shift_m", p.upflow_shift_m, 0, siz::NearSourceParams::kMaxShift_m);
  v.integer("confirm_samples", p.confirm_samples, 1, siz::NearSourceParams::kMaxConfirmSamples);
}

template <typename V>
void visit(V& v, siz::DeadlineParams& p) {
  v.number("lead_s", p.lead_s, 0, siz::DeadlineParams::kMaxLead_s);
  v.number("min_concentration", p.min_concentration, 0,
           siz::DeadlineParams::kMaxConcentration);
}

template <typename V>
void visit(V& v, guidance::CloverleafParams& p) {
  v.number("leaf_length_m", p.leaf_length_m, 0, 1000, Bound::kExclusive);
  v.integer("leaves", p.leaves, 2, 8);
  v.integer("repetitions", p.repetitions, 1, 10);
  v.integer("first_leaf", p.first_leaf, 0, 7);
  v.number("turning_radius_m", p.turning_radius_m, 0, 1000, Bound::kExclusive);
}

template <typename V>
void visit(V& v, guidance::FindPlumeParams& p) {
  v.number("lane_spacing_m", p.lane_spacing_m, 0, 1000, Bound::kExclusive);
  v.number("edge_margin_m", p.edge_margin_m, 0, 1000);
  v.boolean("restart_at_last_detection", p.restart_at_last_detection);
  v.number("restart_downflow_m", p.restart_downflow_m, 0, 1000);
  v.boolean("square_to_area", p.square_to_area);
  v.number("trace_threshold", p.trace_threshold, 0, 1e30);
  v.number("focus_half_width_m", p.focus_half_width_m, 0, 1000, Bound::kExclusive);
  v.number("focus_widen_m", p.focus_widen_m, 0, 1000);
}

template <typename V>
void visit(V& v, guidance::WaypointParams& p) {
  v.number("acceptance_radius_m", p.acceptance_radius_m, 0, 1000, Bound::kExclusive);
  v.number("passing_radius_m", p.passing_radius_m, 0, 1000, Bound::kExclusive);
}

template <typename V, typename T>
void section(V& v, const char* key, T& part) {
  auto child = v.child(key);
  visit(child, part);
  child.finish();
}

template <typename V>
void visit_all(V& v, app::PayloadParams& p) {
  section(v, "mission", p.mission);
  section(v, "detector", p.detector);
  section(v, "flow", p.flow);
  section(v, "behaviour", p.behaviour);
  section(v, "siz", p.siz);
  section(v, "near_source", p.near_source);
  section(v, "deadline", p.deadline);
  section(v, "cloverleaf", p.cloverleaf);
  section(v, "find_plume", p.find_plume);
  section(v, "waypoint", p.waypoint);
}

// The rules that tie keys together, each with the keys it names.
void check_cross_field(const JsonReader& r, const app::PayloadParams& p) {
  const auto& a = p.mission.operation_area;
  if (!(a.min_m.x < a.max_m.x && a.min_m.y < a.max_m.y)) {
    r.fail("mission.area_max_m", "must be above and right of mission.area_min_m");
  }
  if (p.siz.n_min > p.siz.n_ini) r.fail("siz.n_min", "must be <= siz.n_ini");
  if (!(p.behaviour.lambda_s > p.behaviour.track_in_s)) {
    r.fail("behaviour.lambda_s", "must exceed behaviour.track_in_s");
  }
  if (!(p.behaviour.cast_rad > p.behaviour.beta_rad)) {
    r.fail("behaviour.cast_deg", "must exceed behaviour.beta_deg");
  }
  if (p.flow.min_samples > p.flow.window_samples) {
    r.fail("flow.min_samples", "must be <= flow.window_samples");
  }
  const double width = a.max_m.x - a.min_m.x;
  const double height = a.max_m.y - a.min_m.y;
  if (!(2.0 * p.find_plume.edge_margin_m < width && 2.0 * p.find_plume.edge_margin_m < height)) {
    r.fail("find_plume.edge_margin_m",
           "must be less than half the operation area's width and height (the lanes lie inside)");
  }
  if (!(p.flow.min_mean_flow_mps <= p.flow.max_flow_speed_mps)) {
    r.fail("flow.min_mean_flow_mps", "must be <= flow.max_flow_speed_mps");
  }
  if (!p.trace_threshold_fits()) {
    r.fail("find_plume.trace_threshold", "must be below detector.threshold (or 0: no focus)");
  }
  if (!p.near_source_threshold_fits()) {
    r.fail("near_source.concentration", "must be above detector.threshold (or 0: off)");
  }
  if (!p.deadline_fits()) r.fail("deadline.lead_s", "must be below behaviour.t_max_s");
  if (p.waypoint.passing_radius_m < p.waypoint.acceptance_radius_m) {
    r.fail("waypoint.passing_radius_m", "must be >= waypoint.acceptance_radius_m");
  }
  if (!hal::ok(p.cloverleaf.validate())) {
    r.fail("cloverleaf",
           "leaf_length_m must exceed turning_radius_m (the vehicle turns at the far end)");
  }
  if (!hal::ok(p.find_plume.validate()) || !hal::ok(p.validate())) {
    r.fail("", "the firmware parameters are inconsistent");
  }
}

// Finds one numeric key in the visit functions and describes, reads or writes it: the third
// visitor next to JsonReader and JsonWriter, with their conversions (degrees, seconds).
class NumericKeyVisitor {
 public:
  enum class Op { kDescribe, kGet, kSet };
  struct Search {
    std::string_view key;  // "section.key"
    Op op;
    double value = 0.0;    // kGet: the value found; kSet: the value to write
    std::optional<NumericParamKey> found;
  };

  NumericKeyVisitor(Search& search, std::string prefix)
      : search_(search), prefix_(std::move(prefix)) {}

  void number(const char* key, double& v, double lo, double hi,
              Bound lo_bound = Bound::kInclusive) {
    if (!matches(key, lo, hi, lo_bound == Bound::kExclusive, false)) return;
    if (search_.op == Op::kGet) search_.value = v;
    if (search_.op == Op::kSet) v = search_.value;
  }
  void degrees(const char* key, double& rad, double lo, double hi) {
    if (!matches(key, lo, hi, false, false)) return;
    if (search_.op == Op::kGet) search_.value = rad * 180.0 / std::numbers::pi;
    if (search_.op == Op::kSet) rad = search_.value * std::numbers::pi / 180.0;
  }
  void seconds_as_us(const char* key, std::uint64_t& us, double lo, double hi) {
    if (!matches(key, lo, hi, false, false)) return;
    if (search_.op == Op::kGet) search_.value = static_cast<double>(us) * 1e-6;
    if (search_.op == Op::kSet) {
      us = static_cast<std::uint64_t>(std::llround(std::clamp(search_.value, lo, hi) * 1e6));
    }
  }
  template <typename Int>
  void integer(const char* key, Int& v, long long lo, long long hi) {
    const auto lo_d = static_cast<double>(lo);
    const auto hi_d = static_cast<double>(hi);
    if (!matches(key, lo_d, hi_d, false, true)) return;
    if (search_.op == Op::kGet) search_.value = static_cast<double>(v);
    if (search_.op == Op::kSet) {
      v = static_cast<Int>(std::clamp(std::round(search_.value), lo_d, hi_d));
    }
  }
  void boolean(const char*, bool&) {}
  void point(const char*, double&, double&) {}
  NumericKeyVisitor child(const char* key) { return {search_, prefix_ + key + "."}; }
  void finish() const {}

 private:
  bool matches(const char* key, double lo, double hi, bool lo_exclusive, bool integer) {
    if (search_.found || prefix_ + key != search_.key) return false;
    search_.found = NumericParamKey{lo, hi, lo_exclusive, integer};
    return true;
  }

  Search& search_;
  std::string prefix_;
};

NumericKeyVisitor::Search find_numeric(app::PayloadParams& params, std::string_view key,
                                       NumericKeyVisitor::Op op, double value) {
  NumericKeyVisitor::Search search{key, op, value, std::nullopt};
  NumericKeyVisitor v(search, "");
  visit_all(v, params);
  if (op != NumericKeyVisitor::Op::kDescribe && !search.found) {
    throw ScenarioError(std::string(key) + ": not a numeric firmware parameter");
  }
  return search;
}

}  // namespace

std::optional<NumericParamKey> numeric_param_key(std::string_view key) {
  app::PayloadParams scratch;
  return find_numeric(scratch, key, NumericKeyVisitor::Op::kDescribe, 0.0).found;
}

double numeric_param_value(const app::PayloadParams& params, std::string_view key) {
  app::PayloadParams copy = params;
  return find_numeric(copy, key, NumericKeyVisitor::Op::kGet, 0.0).value;
}

void set_numeric_param(app::PayloadParams& params, std::string_view key, double value) {
  if (!std::isfinite(value)) {
    throw ScenarioError(std::string(key) + ": a value must be a finite number");
  }
  (void)find_numeric(params, key, NumericKeyVisitor::Op::kSet, value);
}

void read_firmware_params(JsonReader& reader, app::PayloadParams& params) {
  app::PayloadParams p = params;
  visit_all(reader, p);
  reader.finish();
  check_cross_field(reader, p);
  params = p;
}

nlohmann::ordered_json firmware_params_to_json(const app::PayloadParams& params) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  JsonWriter w(out);
  app::PayloadParams copy = params;
  visit_all(w, copy);
  return out;
}

app::PayloadParams load_params_file(const std::string& path, const app::PayloadParams& base) {
  const nlohmann::json j = parse_json_file(path);
  try {
    JsonReader r(j, "");
    app::PayloadParams p = base;
    read_firmware_params(r, p);
    return p;
  } catch (const ScenarioError& e) {
    throw ScenarioError(path + ": " + e.what());
  }
}

}  // namespace cpt::sim
