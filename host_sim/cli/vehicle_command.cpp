// `cpt-sim vehicle-check`: what the vehicle parameters give, measured on the full nonlinear
// model (turning circle, top speed, heading/speed/depth step responses), so a user who changes
// a parameter sees its effect.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <numbers>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "host_sim/cli/command_error.hpp"
#include "host_sim/cli/command_support.hpp"
#include "host_sim/cli/commands.hpp"
#include "host_sim/text/shortest_number.hpp"
#include "host_sim/vehicle/hydrodynamics.hpp"
#include "host_sim/vehicle/performance.hpp"
#include "host_sim/vehicle/vehicle_params.hpp"

namespace cpt::sim {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

struct VehicleCheckOptions {
  bool json = false;
  std::vector<std::string> sets;  // NAME=VALUE
};

VehicleParams params_from(const VehicleCheckOptions& o) {
  VehicleParams p;
  std::set<std::string> given;
  for (const std::string& s : o.sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw CommandError("--set expects NAME=VALUE, got '" + s + "'");
    }
    const std::string name = s.substr(0, eq), text = s.substr(eq + 1);
    // As a scenario file refuses a key given twice: which one the user meant is not ours to
    // guess.
    if (!given.insert(name).second) throw CommandError("--set " + name + ": given twice");
    const std::optional<double> value = parse_finite_number(text);
    if (!value) {
      throw CommandError("--set " + name + ": '" + text +
                         "' is not a plain finite number (as a params file writes one)");
    }
    try {
      set_vehicle_param(p, name, *value);
    } catch (const std::invalid_argument& e) {
      throw CommandError(std::string(e.what()) + " (see --help for the names)");
    }
  }
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    throw CommandError(e.what());
  }
  return p;
}

struct NamedStep {
  std::string name;
  std::string unit;
  double scale;  // to the printed unit
  StepResponse response;
};

// "12.34 s", or `otherwise` for a time the run did not reach (NaN).
std::string seconds_or(double t_s, const char* otherwise) {
  if (std::isnan(t_s)) return otherwise;
  char text[32];
  std::snprintf(text, sizeof text, "%.2f s", t_s);
  return text;
}

// A time the run did not reach (NaN) is null in the JSON, as nlohmann writes a NaN anyway,
// but said so here rather than left to the library.
nlohmann::ordered_json seconds_or_null(double t_s) {
  return std::isnan(t_s) ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(t_s);
}

nlohmann::ordered_json step_json(const NamedStep& s) {
  nlohmann::ordered_json j;
  j["unit"] = s.unit;
  j["initial"] = s.response.initial * s.scale;
  j["target"] = s.response.target * s.scale;
  j["rise_time_s"] = seconds_or_null(s.response.rise_time_s);
  j["overshoot"] = s.response.overshoot * s.scale;
  j["overshoot_pct"] = s.response.overshoot_pct;
  j["settling_time_s"] = seconds_or_null(s.response.settling_time_s);
  j["settling_band"] = s.response.settling_band * s.scale;
  j["final_error"] = s.response.final_error * s.scale;
  return j;
}

nlohmann::ordered_json turn_json(const TurnMeasurement& t) {
  nlohmann::ordered_json j;
  j["rudder_deg"] = t.rudder_rad * kRadToDeg;
  j["radius_m"] = t.radius_m;
  j["fit_rms_m"] = t.fit_rms_m;
  j["surge_mps"] = t.surge_mps;
  j["sway_mps"] = t.sway_mps;
  j["yaw_rate_deg_s"] = t.yaw_rate_rad_s * kRadToDeg;
  j["drift_angle_deg"] = t.drift_angle_rad * kRadToDeg;
  j["period_s"] = t.period_s;
  return j;
}

void run_vehicle_check(const VehicleCheckOptions& options) {
  const VehicleParams p = params_from(options);
  const DerivedVehicle d = derive_vehicle(p);
  const TurnMeasurement port = measure_turn(p, 1.0);
  const TurnMeasurement stbd = measure_turn(p, -1.0);
  const double top = measure_top_speed_mps(p);
  const double u0 = p.cruise_speed_mps;
  std::vector<NamedStep> steps = {
      {"heading_10deg", "deg", kRadToDeg, measure_heading_step(p, 10.0 / kRadToDeg)},
      {"heading_90deg", "deg", kRadToDeg, measure_heading_step(p, 90.0 / kRadToDeg)},
  };
  // A step of nothing has no rise or settling time: left out, and said so below.
  std::vector<std::string> skipped;
  if (p.max_speed_mps > u0) {
    steps.push_back(
        {"speed_cruise_to_max", "m/s", 1.0, measure_speed_step(p, u0, p.max_speed_mps)});
  } else {
    skipped.push_back("speed_cruise_to_max (max_speed_mps is the cruise speed)");
  }
  steps.push_back({"speed_cruise_to_half", "m/s", 1.0, measure_speed_step(p, u0, 0.5 * u0)});
  steps.push_back({"speed_rest_to_cruise", "m/s", 1.0, measure_speed_step(p, 0.0, u0)});
  // 10 m, or the deepest the depth autopilot holds: the step it flies is the one measured.
  const double depth_m = std::min(10.0, p.max_depth_m);
  steps.push_back({"depth_0_to_" + shortest_number(depth_m) + "m", "m", 1.0,
                   measure_depth_step(p, depth_m)});

  if (options.json) {
    nlohmann::ordered_json out;
    nlohmann::ordered_json params;
    for (const auto& f : vehicle_param_fields()) params[std::string(f.name)] = p.*(f.member);
    out["params"] = params;
    nlohmann::ordered_json derived;
    derived["max_rudder_deg"] = d.max_rudder_rad * kRadToDeg;
    derived["max_thrust_n"] = d.max_thrust_n;
    derived["cruise_thrust_n"] = d.cruise_thrust_n;
    derived["open_loop_pole_max_per_s"] = d.open_loop_pole_max_per_s;
    derived["zero_rudder_spiral_radius_m"] = std::isfinite(d.zero_rudder_spiral_radius_m)
                                                 ? nlohmann::ordered_json(d.zero_rudder_spiral_radius_m)
                                                 : nlohmann::ordered_json(nullptr);
    derived["heading_kp"] = d.heading_kp;
    derived["heading_kd_s"] = d.heading_kd;
    derived["heading_real_pole_per_s"] = d.heading_real_pole_per_s;
    derived["speed_kp_n_per_mps"] = d.speed_kp;
    derived["speed_ki_n_per_m"] = d.speed_ki;
    out["derived"] = derived;
    out["turn"] = {{"port", turn_json(port)}, {"starboard", turn_json(stbd)}};
    out["top_speed_mps"] = top;
    nlohmann::ordered_json js;
    for (const auto& s : steps) js[s.name] = step_json(s);
    out["steps"] = js;
    out["steps_skipped"] = skipped;
    std::cout << out.dump(2) << '\n';
    return;
  }

  std::printf("cpt-sim vehicle-check: 3-DOF REMUS-class model, %zu parameter(s) changed\n\n",
              options.sets.size());
  std::printf("derived from the parameters\n");
  std::printf("  rudder limit           %.2f deg (stall %.1f deg), rate %.1f deg/s\n",
              d.max_rudder_rad * kRadToDeg, p.rudder_stall_rad * kRadToDeg,
              p.rudder_rate_rad_s * kRadToDeg);
  std::printf("  thrust limit           %.2f N (cruise trim %.2f N)\n", d.max_thrust_n,
              d.cruise_thrust_n);
  if (d.open_loop_pole_max_per_s > 0.0) {
    std::printf("  open-loop yaw          unstable, pole %+.3f 1/s; rudder amidships spirals at "
                "R = %.2f m\n",
                d.open_loop_pole_max_per_s, d.zero_rudder_spiral_radius_m);
  } else {
    std::printf("  open-loop yaw          stable, slowest pole %+.3f 1/s\n",
                d.open_loop_pole_max_per_s);
  }
  std::printf("  heading autopilot      kp %.3f, kd %.3f s, poles wn %.2f rad/s zeta %.2f and "
              "%.2f 1/s\n",
              d.heading_kp, d.heading_kd, p.heading_natural_frequency_rad_s,
              p.heading_damping_ratio, d.heading_real_pole_per_s);
  std::printf("  speed autopilot        kp %.2f N/(m/s), ki %.2f N/m (closed loop tau %.1f s)\n\n",
              d.speed_kp, d.speed_ki, p.speed_time_constant_s);
  std::printf("measured on the nonlinear model (no current, dt %.2f s)\n", kPerformanceDt_s);
  std::printf("  turning radius         port %.2f m, starboard %.2f m at full rudder "
              "(parameter %.2f m)\n",
              port.radius_m, stbd.radius_m, p.min_turn_radius_m);
  std::printf("  steady turn            surge %.3f m/s, yaw rate %.2f deg/s, drift %.2f deg, "
              "period %.1f s\n",
              port.surge_mps, port.yaw_rate_rad_s * kRadToDeg, port.drift_angle_rad * kRadToDeg,
              port.period_s);
  std::printf("  top speed              %.3f m/s (parameter %.2f m/s)\n", top, p.max_speed_mps);
  std::printf("  %-34s %11s %13s %16s\n", "step responses", "rise 10-90", "overshoot",
              "settling (2 %)");
  for (const auto& s : steps) {
    std::printf("    %-32s %11s %8.3f %-4s %16s\n", s.name.c_str(),
                seconds_or(s.response.rise_time_s, "not reached").c_str(),
                s.response.overshoot * s.scale, s.unit.c_str(),
                seconds_or(s.response.settling_time_s, "not settled").c_str());
  }
  for (const std::string& what : skipped) std::printf("    skipped: %s\n", what.c_str());
}

}  // namespace

void add_vehicle_check_command(CLI::App& app) {
  auto options = std::make_shared<VehicleCheckOptions>();
  std::string names;
  for (const auto& f : vehicle_param_fields()) {
    names += (names.empty() ? "" : ", ") + std::string(f.name);
  }
  CLI::App* cmd = app.add_subcommand(
      "vehicle-check",
      "Measure what the vehicle parameters give: turning radius at full rudder, top speed and\n"
      "the heading, speed and depth step responses of the vehicle's autopilots, on the full\n"
      "nonlinear 3-DOF model with no current, each step for 60 s: a step that never reaches\n"
      "90 % has no rise time, and one still outside its 2 % band at the end has no settling\n"
      "time (\"not reached\", \"not settled\"; null in the JSON). Bad parameters exit with\n"
      "status 2.");
  cmd->add_flag("--json", options->json, "print one JSON document instead of the table");
  cmd->add_option("--set", options->sets,
                  "change a vehicle parameter, NAME=VALUE (repeatable). Names: " + names);
  cmd->callback([options] { run_vehicle_check(*options); });
}

}  // namespace cpt::sim
