#pragma once
// The params file's keys: one visit function per parameter struct names each field's key, its
// unit (degrees and seconds are converted) and its range, and the rules that tie keys
// together name the key they report. The board's reader (params_text_reader.hpp) and the
// simulator's (host_sim/scenario/firmware_params_json.cpp) both walk these, so the two
// cannot disagree about a key. A visitor V provides number, degrees, seconds_as_us, integer,
// boolean, point (an [x, y] with |x|, |y| <= a bound), child (a section's visitor) and finish
// (the section is done).
#include <array>

#include "firmware/app/payload_app.hpp"
#include "firmware/app/payload_params.hpp"
#include "firmware/config/key_units.hpp"

namespace cpt::config {

// SIZ_F's queue capacity in the payload application (PayloadApp::kLcdpCapacity).
inline constexpr auto kLcdpCapacity = static_cast<long long>(app::kLcdpQueueCapacity);
// The bound on both coordinates of every point of a mission.
inline constexpr double kMaxCoordinate_m = guidance::kMaxCoordinate_m;

// One visit per struct: the key names, units and ranges of the firmware's parameters.
template <typename V>
void visit(V& v, app::MissionParams& m) {
  v.point("area_min_m", m.operation_area.min_m.x, m.operation_area.min_m.y, kMaxCoordinate_m);
  v.point("area_max_m", m.operation_area.max_m.x, m.operation_area.max_m.y, kMaxCoordinate_m);
  v.point("home_m", m.home_m.x, m.home_m.y, kMaxCoordinate_m);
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
  v.number("response_time_s", p.response_time_s, 0,
           sensing::ChemicalDetectorParams::kMaxResponseTime_s);
  v.number("full_scale", p.full_scale, 0, sensing::ChemicalDetectorParams::kMaxFullScale,
           Bound::kExclusive);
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
  v.boolean("trace_on_sensor_reading", p.trace_on_sensor_reading);
  v.boolean("go_to_suspected_source", p.go_to_suspected_source);
  v.point("suspected_source_m", p.suspected_source_m.x, p.suspected_source_m.y,
          kMaxCoordinate_m);
  v.integer("suspected_source_passes", p.suspected_source_passes, 1,
            guidance::FindPlumeParams::kMaxSuspectedSourcePasses);
  v.number("suspected_source_cast_m", p.suspected_source_cast_m, 0, 1000, Bound::kExclusive);
  v.number("suspected_source_downflow_m", p.suspected_source_downflow_m, 0, 1000);
  v.boolean("suspected_source_every_search", p.suspected_source_every_search);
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

// Every section of a params file, in the order they are read (and written).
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

// A rule that ties keys together: the key it reports, why, and whether a set obeys it.
struct CrossFieldRule {
  const char* key;  // "" for the set as a whole
  const char* message;
  bool (*holds)(const app::PayloadParams&);
};

// Checked in this order once every key is read; the last catches whatever validate() refuses
// that no rule above names.
inline constexpr std::array<CrossFieldRule, 19> kCrossFieldRules{{
    {"mission.area_max_m", "must be above and right of mission.area_min_m",
     [](const app::PayloadParams& p) {
       const auto& a = p.mission.operation_area;
       return a.min_m.x < a.max_m.x && a.min_m.y < a.max_m.y;
     }},
    {"siz.n_min", "must be <= siz.n_ini",
     [](const app::PayloadParams& p) { return p.siz.n_min <= p.siz.n_ini; }},
    {"behaviour.lambda_s", "must exceed behaviour.track_in_s",
     [](const app::PayloadParams& p) { return p.behaviour.lambda_s > p.behaviour.track_in_s; }},
    {"behaviour.cast_deg", "must exceed behaviour.beta_deg",
     [](const app::PayloadParams& p) { return p.behaviour.cast_rad > p.behaviour.beta_rad; }},
    {"flow.min_samples", "must be <= flow.window_samples",
     [](const app::PayloadParams& p) { return p.flow.min_samples <= p.flow.window_samples; }},
    {"find_plume.edge_margin_m",
     "must be less than half the operation area's width and height (the lanes lie inside)",
     [](const app::PayloadParams& p) { return p.search_fits_area(); }},
    {"flow.min_mean_flow_mps", "must be <= flow.max_flow_speed_mps",
     [](const app::PayloadParams& p) {
       return p.flow.min_mean_flow_mps <= p.flow.max_flow_speed_mps;
     }},
    {"detector.full_scale", "must be above detector.threshold",
     [](const app::PayloadParams& p) { return p.detector.full_scale_fits(); }},
    {"find_plume.trace_threshold", "must be below detector.threshold (or 0: no focus)",
     [](const app::PayloadParams& p) { return p.trace_threshold_fits(); }},
    {"near_source.concentration", "must be above detector.threshold (or 0: off)",
     [](const app::PayloadParams& p) { return p.near_source_threshold_fits(); }},
    {"near_source.concentration",
     "must be below detector.full_scale (a reading above it is refused, so the rule could not "
     "fire)",
     [](const app::PayloadParams& p) { return p.near_source_within_full_scale(); }},
    {"find_plume.suspected_source_m",
     "must lie in the operation area (when find_plume.go_to_suspected_source is set)",
     [](const app::PayloadParams& p) { return p.suspected_source_fits(); }},
    {"find_plume.suspected_source_cast_m",
     "must be >= waypoint.passing_radius_m (when find_plume.go_to_suspected_source is set)",
     [](const app::PayloadParams& p) { return p.suspected_source_cast_fits(); }},
    {"deadline.lead_s", "must be below behaviour.t_max_s",
     [](const app::PayloadParams& p) { return p.deadline_fits(); }},
    {"deadline.min_concentration",
     "must be below detector.full_scale when deadline.lead_s is set (a reading above it is "
     "refused, so the rule could not fire)",
     [](const app::PayloadParams& p) { return p.deadline_within_full_scale(); }},
    {"waypoint.passing_radius_m", "must be >= waypoint.acceptance_radius_m",
     [](const app::PayloadParams& p) {
       return p.waypoint.passing_radius_m >= p.waypoint.acceptance_radius_m;
     }},
    {"cloverleaf.first_leaf", "must be < cloverleaf.leaves (the leaves are counted from 0)",
     [](const app::PayloadParams& p) { return p.cloverleaf.first_leaf < p.cloverleaf.leaves; }},
    {"cloverleaf",
     "leaf_length_m must exceed turning_radius_m (the vehicle turns at the far end)",
     [](const app::PayloadParams& p) { return hal::ok(p.cloverleaf.validate()); }},
    {"", "the firmware parameters are inconsistent",
     [](const app::PayloadParams& p) {
       return hal::ok(p.find_plume.validate()) && hal::ok(p.validate());
     }},
}};

// The first rule `p` breaks, or nullptr.
inline const CrossFieldRule* first_broken_rule(const app::PayloadParams& p) {
  for (const CrossFieldRule& rule : kCrossFieldRules) {
    if (!rule.holds(p)) return &rule;
  }
  return nullptr;
}

}  // namespace cpt::config
