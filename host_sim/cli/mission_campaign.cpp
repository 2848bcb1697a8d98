// `cpt-sim campaign` flying the real closed-loop mission: the campaign engine
// (host_sim/campaign) gets a factory that loads the scenario once and flies run_mission.
#include <memory>

#include "host_sim/cli/campaign_command.hpp"
#include "host_sim/cli/commands.hpp"
#include "host_sim/mission/mission_runner.hpp"
#include "host_sim/mission/scenario_json.hpp"

namespace cpt::sim {

void add_mission_campaign_command(CLI::App& app) {
  add_campaign_command(app, [](const std::string& scenario_file, const std::string& params_file) {
    auto scenario = std::make_shared<const Scenario>(load_scenario(scenario_file, params_file));
    return campaign::MissionFn(
        [scenario](std::uint64_t seed, std::size_t) { return run_mission(*scenario, seed); });
  });
}

}  // namespace cpt::sim
