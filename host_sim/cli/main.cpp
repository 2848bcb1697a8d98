// cpt-sim: the host simulator's command line. Each subcommand lives in its own file and
// registers itself in commands.hpp; this file only turns errors into exit statuses.
#include <exception>
#include <iostream>

#include "host_sim/campaign/campaign_runner.hpp"
#include "host_sim/cli/command_error.hpp"
#include "host_sim/cli/commands.hpp"
#include "host_sim/scenario/json_reader.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "cpt-sim: host simulator for the moth-inspired chemical plume tracing AUV firmware.\n"
      "Every subcommand has its own --help."};
  app.require_subcommand(1);
  cpt::sim::add_siz_command(app);
  cpt::sim::add_run_command(app);
  cpt::sim::add_mission_campaign_command(app);
  cpt::sim::add_plume_command(app);
  cpt::sim::add_vehicle_check_command(app);
  cpt::sim::add_tune_command(app);
  cpt::sim::add_params_blob_command(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help and friends
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    (void)app.exit(e);  // prints the reason and a pointer to --help on stderr
    return cpt::sim::kExitBadInput;
  } catch (const cpt::sim::CommandInterrupted&) {  // the partial result is out
    return cpt::sim::kExitInterrupted;
  } catch (const cpt::sim::CommandError& e) {
    std::cerr << "cpt-sim: error: " << e.what() << '\n';
    return cpt::sim::kExitBadInput;
  } catch (const cpt::sim::ScenarioError& e) {  // a scenario or params file
    std::cerr << "cpt-sim: error: " << e.what() << '\n';
    return cpt::sim::kExitBadInput;
  } catch (const std::invalid_argument& e) {  // a parameter struct's validate()
    std::cerr << "cpt-sim: error: " << e.what() << '\n';
    return cpt::sim::kExitBadInput;
  } catch (const cpt::sim::campaign::MissionError& e) {  // a campaign's run
    std::cerr << "cpt-sim: " << (e.bad_input() ? "error: " : "internal error: ") << e.what()
              << '\n';
    return e.bad_input() ? cpt::sim::kExitBadInput : 1;
  } catch (const std::exception& e) {
    std::cerr << "cpt-sim: internal error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
