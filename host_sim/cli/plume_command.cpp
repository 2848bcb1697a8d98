// `cpt-sim plume`: the filament plume model alone (issue 3). Runs the paper scenario for a
// number of simulated seconds and reports what a sensor would have met: a summary on stdout
// (text, or one JSON object with --json), optionally one CSV row per step with the
// concentration at each probe, and an SVG picture of the final state.
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "firmware/guidance/geofence.hpp"
#include "host_sim/cli/command_error.hpp"
#include "host_sim/cli/command_support.hpp"
#include "host_sim/cli/commands.hpp"
#include "host_sim/cli/staged_output.hpp"
#include "host_sim/mission/scenario_json.hpp"
#include "host_sim/plume/plume_model.hpp"
#include "host_sim/plume/plume_svg.hpp"
#include "host_sim/text/shortest_number.hpp"

namespace cpt::sim {
namespace {

struct PlumeOptions {
  double seconds = 120.0;
  std::string seed = "1";  // as given: parse_u64 refuses what CLI11 would bend
  double dt_s = 0.01;
  std::string meander = "large";
  std::string release = "regular";
  std::vector<std::string> probes;
  double threshold = 1.0e8;  // molecules per m^3 (= 100 per cm^3)
  double tide_deg_per_s = 0.0;
  double vertical_dispersion_mps = 0.0;
  double source_depth_m = 0.0;
  std::string svg;
  std::string csv;
  bool json = false;
};

struct Probe {
  double x_m = 0.0;
  double y_m = 0.0;
  double z_m = 0.0;
  std::uint64_t above = 0;
};

// Welford's running mean and variance.
struct Running {
  std::uint64_t n = 0;
  double mean = 0.0;
  double m2 = 0.0;
  void add(double v) {
    ++n;
    const double d = v - mean;
    mean += d / static_cast<double>(n);
    m2 += d * (v - mean);
  }
  double std() const { return n > 1 ? std::sqrt(m2 / static_cast<double>(n - 1)) : 0.0; }
};

// The current at the area's centre over the run: its components, and its heading relative to
// the mean flow's direction.
struct CentreWind {
  double x_m = 0.0;
  double y_m = 0.0;
  Running u;
  Running v;
  Running heading_deg;
};

double parse_number(const std::string& text, const std::string& what) {
  const std::optional<double> v = parse_finite_number(text);
  if (!v) {
    throw CommandError(what + ": '" + text +
                       "' is not a plain finite number (as a params file writes one)");
  }
  return *v;
}

Probe parse_probe(const std::string& text, double default_z) {
  std::vector<std::string> parts;
  std::stringstream ss(text);
  std::string part;
  while (std::getline(ss, part, ',')) parts.push_back(part);
  if (!text.empty() && text.back() == ',') parts.push_back("");
  if (parts.size() != 2 && parts.size() != 3) {
    throw CommandError("--probe '" + text + "': expected X,Y or X,Y,Z (metres)");
  }
  Probe p;
  p.x_m = parse_number(parts[0], "--probe " + text);
  p.y_m = parse_number(parts[1], "--probe " + text);
  p.z_m = parts.size() == 3 ? parse_number(parts[2], "--probe " + text) : default_z;
  if (p.z_m < 0.0) throw CommandError("--probe '" + text + "': depth Z must be >= 0");
  // The scenario's own bounds on a point and a depth: the model keeps its filaments' positions
  // as floats, and a probe at 1e308 m would not fit one.
  if (!guidance::within_reach({p.x_m, p.y_m}) || p.z_m > 1e4) {
    throw CommandError("--probe '" + text + "': X and Y must be within 1e6 m, Z at most 1e4 m");
  }
  return p;
}

PlumeParams to_params(const PlumeOptions& o) {
  PlumeParams p;
  if (o.meander == "small") {
    p.meander = meander_params(Meander::kSmall);
  } else if (o.meander == "large") {
    p.meander = meander_params(Meander::kLarge);
  } else {
    throw CommandError("--meander must be 'small' or 'large', not '" + o.meander + "'");
  }
  if (o.release == "regular") {
    p.release_mode = ReleaseMode::kRegular;
  } else if (o.release == "poisson") {
    p.release_mode = ReleaseMode::kPoisson;
  } else {
    throw CommandError("--release must be 'regular' or 'poisson', not '" + o.release + "'");
  }
  // The numbers are read as a scenario file's plume keys, so that their ranges are the
  // scenario reader's (docs/scenario.md), not a second copy: the model's own validate() only
  // asks for finite and >= 0, and a dispersion of 1e300 would overflow its float positions.
  constexpr OptionKey kOptionKeys[] = {
      {"--tide-deg-per-s", "plume.tide_rotation_deg_per_s"},
      {"--vertical-dispersion", "plume.vertical_dispersion_mps"},
      {"--source-depth", "plume.source_depth_m"},
  };
  const nlohmann::json file = {{"plume",
                                {{"tide_rotation_deg_per_s", o.tide_deg_per_s},
                                 {"vertical_dispersion_mps", o.vertical_dispersion_mps},
                                 {"source_depth_m", o.source_depth_m}}}};
  try {
    const PlumeParams read = scenario_from_json(file).plume;
    p.tide_rotation_rad_s = read.tide_rotation_rad_s;
    p.vertical_dispersion_mps = read.vertical_dispersion_mps;
    p.source_depth_m = read.source_depth_m;
    p.validate();
  } catch (const ScenarioError& e) {
    throw CommandError(in_option_names(e.what(), kOptionKeys));
  } catch (const std::invalid_argument& e) {
    throw CommandError(e.what());
  }
  return p;
}

void check_run_options(const PlumeOptions& o) {
  if (!std::isfinite(o.seconds) || !(o.seconds > 0.0) || o.seconds > 1.0e6) {
    throw CommandError("--seconds must be a finite number in (0, 1e6]");
  }
  if (!std::isfinite(o.dt_s) || !(o.dt_s > 0.0) || o.dt_s > 1.0) {
    throw CommandError("--dt must be a finite number in (0, 1] s");
  }
  const double steps = o.seconds / o.dt_s;
  if (steps > 1.0e9) throw CommandError("--seconds / --dt exceeds 1e9 steps");
  // The model advances whole steps: a time that is not one would be run as another.
  if (steps < 0.5 || std::abs(steps - std::round(steps)) > 1e-6) {
    throw CommandError("--seconds must be a whole number of --dt steps (" +
                       shortest_number(o.seconds) + " s is " + shortest_number(steps) +
                       " steps of " + shortest_number(o.dt_s) + " s)");
  }
  if (!std::isfinite(o.threshold) || o.threshold < 0.0) {
    throw CommandError("--threshold must be a finite number >= 0");
  }
}

std::string probe_label(const Probe& p) {
  std::ostringstream s;
  s << p.x_m << ',' << p.y_m;
  return s.str();
}

// The final state, with the probes and home marked.
void write_picture(std::ostream& out, const PlumeOptions& o, std::uint64_t seed,
                   const PlumeModel& plume, const std::vector<Probe>& probes) {
  SvgOptions so;
  for (std::size_t k = 0; k < probes.size(); ++k) {
    so.probes.push_back({{probes[k].x_m, probes[k].y_m}, "probe " + std::to_string(k + 1)});
  }
  so.home = SvgMarker{{110.0, 40.0}, "home"};
  std::ostringstream title;
  title << "Filament plume (Farrell et al. 2002), " << o.meander << " meander, seed " << seed
        << ", t = " << plume.time_s() << " s, " << plume.filaments().size()
        << " filaments; discs: 2R, arrows: 2 s of current";
  so.title = title.str();
  write_plume_svg(out, plume, so);
}

void print_json_summary(const PlumeOptions& o, std::uint64_t seed, const PlumeModel& plume,
                        const CentreWind& wind, const std::vector<Probe>& probes) {
  const auto n = static_cast<double>(wind.u.n);
  nlohmann::ordered_json out;
  out["seed"] = seed;
  out["seconds"] = plume.time_s();
  out["dt"] = o.dt_s;
  out["meander"] = o.meander;
  out["filaments"] = plume.filaments().size();
  out["released"] = plume.filaments().released();
  out["removed"] = plume.filaments().removed();
  out["dropped"] = plume.filaments().dropped_releases();
  out["center"] = {wind.x_m, wind.y_m};
  out["center_u_mean"] = wind.u.mean;
  out["center_v_mean"] = wind.v.mean;
  out["center_u_std"] = wind.u.std();
  out["center_v_std"] = wind.v.std();
  out["center_heading_std_deg"] = wind.heading_deg.std();
  out["threshold"] = o.threshold;
  auto list = nlohmann::ordered_json::array();
  for (const Probe& p : probes) {
    nlohmann::ordered_json j;
    j["x"] = p.x_m;
    j["y"] = p.y_m;
    j["z"] = p.z_m;
    j["fraction_above"] = static_cast<double>(p.above) / n;
    list.push_back(j);
  }
  out["probes"] = list;
  out["wind_solver_steps"] = plume.wind().solver_steps();
  out["wind_solver_substeps"] = plume.wind().solver_substeps();
  std::cout << out.dump() << '\n';
}

void print_text_summary(const PlumeOptions& o, std::uint64_t seed, const PlumeModel& plume,
                        const CentreWind& wind, const std::vector<Probe>& probes) {
  const auto n = static_cast<double>(wind.u.n);
  std::cout << "plume: " << o.meander << " meander, seed " << seed << ", t = " << plume.time_s()
            << " s, dt = " << o.dt_s << " s\n"
            << "filaments: " << plume.filaments().size() << " alive, "
            << plume.filaments().released() << " released, " << plume.filaments().removed()
            << " removed, " << plume.filaments().dropped_releases() << " dropped\n"
            << "wind at the area's centre (" << wind.x_m << ", " << wind.y_m << "): u mean "
            << wind.u.mean << " m/s, u std " << wind.u.std() << " m/s, v mean " << wind.v.mean
            << " m/s, v std " << wind.v.std() << " m/s, heading std " << wind.heading_deg.std()
            << " deg\n";
  for (std::size_t k = 0; k < probes.size(); ++k) {
    std::cout << "probe " << k + 1 << " (" << probe_label(probes[k]) << ", z " << probes[k].z_m
              << "): above " << o.threshold << " for "
              << 100.0 * static_cast<double>(probes[k].above) / n << " % of the time\n";
  }
}

void run_plume(const PlumeOptions& o) {
  const std::uint64_t seed = parse_u64(o.seed, "--seed");
  check_run_options(o);
  const PlumeParams params = to_params(o);
  try {
    params.validate_step(o.dt_s);
  } catch (const std::invalid_argument& e) {
    throw CommandError(std::string("--dt: ") + e.what());
  }
  std::vector<Probe> probes;
  for (const auto& text : o.probes) probes.push_back(parse_probe(text, params.source_depth_m));

  // Opened now, so that a path that cannot be written fails before the run; each replaces
  // its file only once complete, after the summary is printed.
  std::unique_ptr<StagedOutput> csv, svg;
  if (!o.csv.empty()) {
    csv = std::make_unique<StagedOutput>(o.csv, "--csv");
    csv->stream().precision(9);
    csv->stream() << "t_s";
    for (std::size_t k = 0; k < probes.size(); ++k) csv->stream() << ",c" << k + 1;
    csv->stream() << '\n';
  }
  if (!o.svg.empty()) svg = std::make_unique<StagedOutput>(o.svg, "--svg");

  PlumeModel plume(params, seed);
  const auto steps = static_cast<std::uint64_t>(std::llround(o.seconds / o.dt_s));
  CentreWind wind;
  wind.x_m = 0.5 * (params.area_x_min_m + params.area_x_max_m);
  wind.y_m = 0.5 * (params.area_y_min_m + params.area_y_max_m);
  for (std::uint64_t s = 0; s < steps; ++s) {  // at least one: check_run_options
    plume.advance(o.dt_s);
    const hal::Vec2 w = plume.flow().velocity_at(wind.x_m, wind.y_m);
    const hal::Vec2 mean = plume.mean_flow();
    wind.u.add(w.x);
    wind.v.add(w.y);
    // Heading relative to the current mean flow's direction, wrapped to (-180, 180].
    double rel = std::atan2(w.y, w.x) - std::atan2(mean.y, mean.x);
    rel = std::remainder(rel, 2.0 * std::numbers::pi);
    wind.heading_deg.add(rel * 180.0 / std::numbers::pi);
    if (csv) csv->stream() << plume.time_s();
    for (Probe& p : probes) {
      const double c = plume.chemistry().concentration_at(p.x_m, p.y_m, p.z_m);
      if (c > o.threshold) ++p.above;
      if (csv) csv->stream() << ',' << c;
    }
    if (csv) csv->stream() << '\n';
  }

  if (svg) write_picture(svg->stream(), o, seed, plume, probes);

  if (o.json) {
    print_json_summary(o, seed, plume, wind, probes);
  } else {
    print_text_summary(o, seed, plume, wind, probes);
  }
  std::cout.flush();
  // After the summary, which a file that cannot be written now (a full disk) must not cost.
  commit_together({csv.get(), svg.get()}, "the summary above is the plume's");
}

}  // namespace

void add_plume_command(CLI::App& app) {
  auto o = std::make_shared<PlumeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "plume",
      "Run the filament plume model (Farrell et al. 2002) of the paper scenario alone.\n"
      "Area [0,100] x [-50,50] m, source (10, 0), 5 filaments/s, mean flow 1 m/s toward +x.\n"
      "Prints a summary (filament count, wind statistics at the area's centre, per-probe\n"
      "fraction of time above --threshold); --json prints it as one JSON object with the keys\n"
      "filaments, center_u_mean, center_u_std, center_v_std, center_heading_std_deg, probes.\n"
      "Bad arguments print a reason on stderr and exit with status 2.");
  cmd->add_option("--seconds", o->seconds,
                  "simulated time, s: a whole number of --dt steps, (0, 1e6]")
      ->capture_default_str();
  cmd->add_option("--seed", o->seed,
                  "run seed, an unsigned 64-bit integer (the same seed gives the same run)")
      ->capture_default_str();
  cmd->add_option("--dt", o->dt_s, "time step, s, in (0, 1]")->capture_default_str();
  cmd->add_option("--meander", o->meander, "small | large (Farrell 2002's two settings)")
      ->capture_default_str();
  cmd->add_option("--release", o->release, "regular | poisson filament releases")
      ->capture_default_str();
  cmd->add_option("--probe", o->probes,
                  "X,Y[,Z]: a point where the concentration is sampled every step (repeatable;"
                  " Z = depth, default the source depth; |X|, |Y| <= 1e6 m, Z in [0, 1e4] m)");
  cmd->add_option("--threshold", o->threshold,
                  "detection threshold for fraction_above, molecules/m^3")
      ->capture_default_str();
  cmd->add_option("--tide-deg-per-s", o->tide_deg_per_s,
                  "rotation rate of the mean flow's direction (tides), deg/s, [-10, 10]")
      ->capture_default_str();
  cmd->add_option("--vertical-dispersion", o->vertical_dispersion_mps,
                  "vertical dispersion, published-step m/s (0: 2-D plume), [0, 1000]")
      ->capture_default_str();
  cmd->add_option("--source-depth", o->source_depth_m, "source depth, m, [0, 1e4]")
      ->capture_default_str();
  cmd->add_option("--svg", o->svg, "write a picture of the final state to this file");
  cmd->add_option("--csv", o->csv, "write t_s and the concentration at each probe, per step");
  cmd->add_flag("--json", o->json, "print the summary as one JSON object");
  cmd->callback([o, cmd] {
    refuse_empty_file_names(*cmd, {"--svg", "--csv"});
    refuse_dash_file_names(*cmd, {"--svg", "--csv"});
    refuse_same_file({"--svg", o->svg}, {{"--csv", o->csv}});
    run_plume(*o);
  });
}

}  // namespace cpt::sim
