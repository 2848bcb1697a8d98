#include "host_sim/mission/scenario_json.hpp"

#include <limits>
#include <stdexcept>

#include "host_sim/scenario/firmware_params_json.hpp"
#include "host_sim/scenario/json_writer.hpp"
#include "host_sim/vehicle/vehicle_params.hpp"

namespace cpt::sim {
namespace {

constexpr double kBig = 1e12;  // numbers whose real range the struct's validate() checks

template <typename V>
void visit(V& v, PlumeParams& p) {
  v.number("area_x_min_m", p.area_x_min_m, -kBig, kBig);
  v.number("area_x_max_m", p.area_x_max_m, -kBig, kBig);
  v.number("area_y_min_m", p.area_y_min_m, -kBig, kBig);
  v.number("area_y_max_m", p.area_y_max_m, -kBig, kBig);
  v.number("wind_margin_x_min_m", p.wind_margin_x_min_m, 0, kBig);
  v.number("wind_margin_x_max_m", p.wind_margin_x_max_m, 0, kBig);
  v.number("wind_margin_y_min_m", p.wind_margin_y_min_m, 0, kBig);
  v.number("wind_margin_y_max_m", p.wind_margin_y_max_m, 0, kBig);
  v.number("grid_spacing_m", p.grid_spacing_m, 0, kBig, Bound::kExclusive);
  v.number("filament_margin_m", p.filament_margin_m, 0, kBig);
  v.point("source_m", p.source_m.x, p.source_m.y);
  v.number("source_depth_m", p.source_depth_m, 0, 1e4);
  v.number("release_rate_hz", p.release_rate_hz, 0, 1e4, Bound::kExclusive);
  const std::string mode = v.choice(
      "release_mode", p.release_mode == ReleaseMode::kPoisson ? "poisson" : "regular",
      {"regular", "poisson"});
  p.release_mode = mode == "poisson" ? ReleaseMode::kPoisson : ReleaseMode::kRegular;
  v.number("mean_flow_speed_mps", p.mean_flow_speed_mps, 0, 20);
  v.degrees("mean_flow_dir_deg", p.mean_flow_dir_rad, -360, 360);
  v.degrees("tide_rotation_deg_per_s", p.tide_rotation_rad_s, -10, 10);
  v.number("diffusivity_x_m2_s", p.diffusivity_x_m2_s, 0, kBig);
  v.number("diffusivity_y_m2_s", p.diffusivity_y_m2_s, 0, kBig);
  v.number("meander_gain", p.meander.gain, 0, 1e3);
  v.number("meander_bandwidth_rad_s", p.meander.bandwidth_rad_s, 0, 1e3, Bound::kExclusive);
  v.number("meander_damping", p.meander.damping, 0, 1e3, Bound::kExclusive);
  v.number("wind_step_s", p.wind_step_s, 0, 10, Bound::kExclusive);
  v.number("noise_reference_dt_s", p.noise_reference_dt_s, 0, 10, Bound::kExclusive);
  v.number("centre_rel_dispersion_mps", p.centre_rel_dispersion_mps, 0, 1e3);
  v.number("vertical_dispersion_mps", p.vertical_dispersion_mps, 0, 1e3);
  v.number("r0_sq_m2", p.r0_sq_m2, 0, kBig, Bound::kExclusive);
  v.number("growth_rate_m2_s", p.growth_rate_m2_s, 0, kBig);
  v.number("filament_amount", p.filament_amount, 0, 1e30, Bound::kExclusive);
  v.number("cutoff_sigmas", p.cutoff_sigmas, 0, 100, Bound::kExclusive);
  v.integer("max_filaments", p.max_filaments, 1, 10'000'000);
}

template <typename V>
void visit(V& v, SourcePlacement& p) {
  const std::string mode =
      v.choice("mode", to_string(p.mode), {"fixed", "uniform"});
  p.mode = mode == "uniform" ? SourcePlacement::Mode::kUniform : SourcePlacement::Mode::kFixed;
  v.point("min_m", p.min_m.x, p.min_m.y);
  v.point("max_m", p.max_m.x, p.max_m.y);
  v.boolean("tell_firmware", p.tell_firmware);
}

template <typename V>
void visit(V& v, VehicleParams& p) {
  for (const VehicleParamField& f : vehicle_param_fields()) {
    const std::string key(f.name);
    v.number(key.c_str(), p.*(f.member), -kBig, kBig);
  }
}

template <typename V>
void visit(V& v, FluorometerParams& p) {
  v.number("sample_rate_hz", p.sample_rate_hz, 0, 1e4, Bound::kExclusive);
  v.number("time_constant_s", p.time_constant_s, 0, 1e3);
  v.number("noise_std", p.noise_std, 0, 1e30);
  v.number("full_scale", p.full_scale, 0, 1e30, Bound::kExclusive);
  v.number("offset_forward_m", p.offset_forward_m, -100, 100);
  v.number("offset_down_m", p.offset_down_m, -100, 100);
  v.number("dropout_probability", p.dropout_probability, 0, 1);
}

template <typename V>
void visit(V& v, DvlParams& p) {
  v.number("ping_rate_hz", p.ping_rate_hz, 0, 1e3, Bound::kExclusive);
  v.number("bottom_noise_std_mps", p.bottom_noise_std_mps, 0, 100);
  v.number("water_noise_std_mps", p.water_noise_std_mps, 0, 100);
  v.number("water_layer_range_m", p.water_layer_range_m, 0, 1e3);
  v.number("dropout_probability", p.dropout_probability, 0, 1);
}

template <typename V>
void visit(V& v, NavigationParams& p) {
  v.number("rate_hz", p.rate_hz, 0, 1e4, Bound::kExclusive);
  v.number("position_noise_std_m", p.position_noise_std_m, 0, 1e3);
  v.number("drift_random_walk_m_per_sqrt_s", p.drift_random_walk_m_per_sqrt_s, 0, 1e3);
  v.point("drift_velocity_mps", p.drift_velocity_mps.x, p.drift_velocity_mps.y);
  v.degrees("heading_noise_std_deg", p.heading_noise_std_rad, 0, 180);
  v.degrees("heading_bias_deg", p.heading_bias_rad, -180, 180);
  v.number("depth_noise_std_m", p.depth_noise_std_m, 0, 1e3);
  v.boolean("dead_reckoning", p.dead_reckoning);
  v.number("dropout_probability", p.dropout_probability, 0, 1);
}

template <typename V, typename T>
void section(V& v, const char* key, T& part) {
  auto child = v.child(key);
  visit(child, part);
  child.finish();
}

template <typename V>
void visit_top(V& v, Scenario& s) {
  v.number("dt_s", s.world.dt_s, 0, 1, Bound::kExclusive);
  v.number("plume_warmup_s", s.plume_warmup_s, 0, 3600);
  v.number("success_radius_m", s.success_radius_m, 0, 1e4, Bound::kExclusive);
  v.number("return_limit_s", s.return_limit_s, 0, 1e5, Bound::kExclusive);
  v.number("home_radius_m", s.home_radius_m, 0, 1e4, Bound::kExclusive);
  section(v, "plume", s.plume);
  section(v, "source_placement", s.source_placement);
  section(v, "vehicle", s.world.vehicle);
  section(v, "fluorometer", s.world.fluorometer);
  section(v, "dvl", s.world.dvl);
  section(v, "navigation", s.world.navigation);
}

// A struct's own validate() names its field; say which section it is in.
template <typename T>
void validate_section(const char* section_name, const T& part) {
  try {
    part.validate();
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(std::string(section_name) + ": " + e.what());
  }
}

// A told firmware's suspected source is each run's own (Scenario::for_run), whatever a file
// says. Before the firmware's own rules are checked, the told sources are checked against the
// operation area the file leaves (an error naming the placement), and the point the firmware's
// check judges becomes one of them.
FirmwareFixup told_source_fixup(const Scenario& s) {
  if (!s.source_placement.tell_firmware) return {};
  return [placement = s.source_placement, plume = s.plume](app::PayloadParams& p) {
    try {
      placement.validate_told(plume, p.mission.operation_area);
    } catch (const std::invalid_argument& e) {
      throw ScenarioError(e.what());
    }
    p.find_plume.suspected_source_m = placement.any_source(plume);
  };
}

// The vehicle starts at the firmware's home, at its survey depth: whichever file set them.
void start_at_home(Scenario& s) {
  s.world.initial_pose.position_m = s.firmware.mission.home_m;
  s.world.initial_pose.depth_m = s.firmware.mission.depth_m;
}

}  // namespace

Scenario scenario_from_json(const nlohmann::json& j) {
  Scenario s;
  JsonReader r(j, "");
  visit_top(r, s);
  JsonReader fw = r.child("firmware");
  read_firmware_params(fw, s.firmware, told_source_fixup(s));
  r.finish();
  start_at_home(s);
  validate_section("plume", s.plume);
  validate_section("vehicle", s.world.vehicle);
  validate_section("fluorometer", s.world.fluorometer);
  validate_section("dvl", s.world.dvl);
  validate_section("navigation", s.world.navigation);
  try {
    s.validate();
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(e.what());
  }
  return s;
}

nlohmann::ordered_json scenario_to_json(const Scenario& s) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  JsonWriter w(out);
  Scenario copy = s;
  visit_top(w, copy);
  out["firmware"] = firmware_params_to_json(s.firmware);
  return out;
}

Scenario load_scenario_file(const std::string& path) {
  const nlohmann::json j = parse_json_file(path);
  try {
    return scenario_from_json(j);
  } catch (const ScenarioError& e) {
    throw ScenarioError(path + ": " + e.what());
  }
}

Scenario load_scenario(const std::string& scenario_file, const std::string& params_file) {
  Scenario s = scenario_file.empty() ? Scenario{} : load_scenario_file(scenario_file);
  if (!params_file.empty()) {
    s.firmware = load_params_file(params_file, s.firmware, told_source_fixup(s));
    start_at_home(s);
    // What the params file changed must fit the rest of the scenario (its home and depth
    // move the vehicle's start): checked now, so the message names the file.
    try {
      s.validate();
    } catch (const std::invalid_argument& e) {
      throw ScenarioError(params_file + ": " + e.what());
    }
  }
  return s;
}

}  // namespace cpt::sim
