// `cpt-sim run`: one closed-loop mission of the firmware against the simulated plume and
// vehicle, from home to a declared source and back home.
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "host_sim/cli/command_error.hpp"
#include "host_sim/cli/command_support.hpp"
#include "host_sim/cli/commands.hpp"
#include "host_sim/cli/staged_output.hpp"
#include "host_sim/mission/mission_csv.hpp"
#include "host_sim/mission/mission_runner.hpp"
#include "host_sim/mission/mission_svg.hpp"
#include "host_sim/mission/scenario_json.hpp"

namespace cpt::sim {
namespace {

struct RunOptions {
  std::string seed = "1";
  std::string scenario_file;
  std::string params_file;
  std::string svg_file;
  std::string csv_file;
  bool json = false;
};

nlohmann::ordered_json to_json(const MissionResult& r) {
  nlohmann::ordered_json j;
  j["seed"] = r.seed;
  j["outcome"] = to_string(r.outcome);
  j["source"] = r.declared ? nlohmann::ordered_json::array({r.source_m.x, r.source_m.y})
                           : nlohmann::ordered_json(nullptr);
  j["declared_by"] = r.declared ? nlohmann::ordered_json(app::to_string(r.declared_by))
                                : nlohmann::ordered_json(nullptr);
  j["error_m"] = r.declared ? nlohmann::ordered_json(r.error_m) : nlohmann::ordered_json(nullptr);
  j["identification_time_s"] = r.declared ? nlohmann::ordered_json(r.identification_time_s)
                                          : nlohmann::ordered_json(nullptr);
  j["true_source"] = nlohmann::ordered_json::array({r.true_source_m.x, r.true_source_m.y});
  j["lcdps"] = r.lcdps;
  j["distance_m"] = r.distance_m;
  j["home_reached"] = r.home_reached;
  j["mission_time_s"] = r.mission_time_s;
  return j;
}

void print_text(const MissionResult& r) {
  std::cout << std::fixed << std::setprecision(2);
  std::cout << "outcome:             " << to_string(r.outcome) << '\n';
  if (r.declared) {
    std::cout << "declared source:     (" << r.source_m.x << ", " << r.source_m.y << ") m, by "
              << app::to_string(r.declared_by) << "\n";
  } else {
    std::cout << "declared source:     none\n";
  }
  std::cout << "true source:         (" << r.true_source_m.x << ", " << r.true_source_m.y
            << ") m\n";
  if (r.declared) {
    std::cout << "error:               " << r.error_m << " m\n"
              << "identification time: " << r.identification_time_s << " s\n";
  }
  std::cout << "LCDPs:               " << r.lcdps << '\n'
            << "distance travelled:  " << r.distance_m << " m\n"
            << "home reached:        " << (r.home_reached ? "yes" : "no") << '\n'
            << "mission time:        " << r.mission_time_s << " s\n";
}

void run(const RunOptions& o) {
  const std::uint64_t seed = parse_u64(o.seed, "--seed");
  refuse_same_file({"--svg", o.svg_file}, {{"--csv", o.csv_file},
                                           {"--scenario", o.scenario_file},
                                           {"--params", o.params_file}});
  refuse_same_file({"--csv", o.csv_file},
                   {{"--scenario", o.scenario_file}, {"--params", o.params_file}});
  // The run's own scenario: its source drawn, when the scenario draws one per run.
  const Scenario scenario = load_scenario(o.scenario_file, o.params_file).for_run(seed);
  MissionTrace trace;
  MissionOptions options;
  const bool want_trace = !o.svg_file.empty() || !o.csv_file.empty();
  if (want_trace) options.trace = &trace;
  // Opened now, so that a path that cannot be written fails before the mission flies; each
  // replaces its file only once complete, so a mission that fails leaves earlier files as
  // they were.
  std::unique_ptr<StagedOutput> svg, csv;
  if (!o.svg_file.empty()) svg = std::make_unique<StagedOutput>(o.svg_file, "--svg");
  if (!o.csv_file.empty()) csv = std::make_unique<StagedOutput>(o.csv_file, "--csv");
  options.at_end = [&](const PlumeModel& plume, const MissionResult& r) {
    if (svg) write_mission_svg(svg->stream(), scenario, plume, trace, r);
  };
  const MissionResult result = run_mission(scenario, seed, options);
  if (o.json) {
    std::cout << to_json(result).dump() << '\n';
  } else {
    print_text(result);
  }
  std::cout.flush();
  // After the result, which a file that cannot be written now (a full disk) must not cost.
  if (csv) write_trace_csv(csv->stream(), trace);
  commit_together({svg.get(), csv.get()}, "the result above is the run's");
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand(
      "run",
      "Run one closed-loop mission: the firmware's payload application on the simulated HAL,\n"
      "against the filament plume and the vehicle model, from home to a declared source and\n"
      "back home. Without --scenario it runs the built-in paper scenario.");
  cmd->add_option("--seed", o->seed,
                  "the run's seed, an unsigned 64-bit integer: it determines plume, noise, "
                  "everything")
      ->type_name("S")
      ->capture_default_str();
  cmd->add_option("--scenario", o->scenario_file, "scenario JSON file (see docs/scenario.md)");
  cmd->add_option("--params", o->params_file,
                  "firmware params JSON file (the keys of a scenario's \"firmware\" section), "
                  "applied over the scenario's");
  cmd->add_option("--svg", o->svg_file, "write the mission figure (SVG) here");
  cmd->add_option("--csv", o->csv_file, "write the trace (one row per control step) here");
  cmd->add_flag("--json", o->json,
                "print the outcome as one JSON object: seed, outcome, source, declared_by, "
                "error_m, identification_time_s, true_source, lcdps, distance_m, "
                "home_reached, mission_time_s");
  cmd->callback([o, cmd] {
    refuse_empty_file_names(*cmd, {"--scenario", "--params", "--svg", "--csv"});
    refuse_dash_file_names(*cmd, {"--svg", "--csv"});
    run(*o);
  });
}

}  // namespace cpt::sim
