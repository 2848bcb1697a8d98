// cpt-sim: the host simulator's command line. Each subcommand lives in its own file and
// registers itself in commands.hpp; run_command_line() turns errors into exit statuses.
#include "host_sim/cli/command_line.hpp"
#include "host_sim/cli/commands.hpp"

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

  return cpt::sim::run_command_line(app, argc, argv, "cpt-sim");
}
