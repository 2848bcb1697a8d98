#pragma once
// `cpt-sim campaign`: a Monte Carlo campaign of N independent missions.
//
// The command knows nothing about how a mission is flown: it gets a MissionFactory, which
// turns the --scenario and --params files ("" when not given: the built-in paper scenario
// and the default parameters) into the MissionFn that flies one run. main() registers it
// with the real closed-loop mission:
//
//   cpt::sim::add_campaign_command(app, [](const std::string& scenario, const std::string& params) {
//     return cpt::sim::campaign::MissionFn(... load once, then fly from (run_seed, run_index) ...);
//   });
//
// The factory is called once per campaign (on every MPI rank), before any run starts; it
// should throw CommandError for bad files (any other std::exception it throws is reported
// the same way: exit status 2).
#include <functional>
#include <string>

#include <CLI/CLI.hpp>

#include "host_sim/campaign/mission_fn.hpp"

namespace cpt::sim {

using MissionFactory =
    std::function<campaign::MissionFn(const std::string& scenario_file, const std::string& params_file)>;

void add_campaign_command(CLI::App& app, MissionFactory factory);

}  // namespace cpt::sim
