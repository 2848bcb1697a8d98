#pragma once
// Every cpt-sim subcommand registers itself on the top-level CLI11 app through one of these.
#include <CLI/CLI.hpp>

namespace cpt::sim {

void add_siz_command(CLI::App& app);
void add_run_command(CLI::App& app);
void add_mission_campaign_command(CLI::App& app);  // mission_campaign.cpp
void add_plume_command(CLI::App& app);
void add_vehicle_check_command(CLI::App& app);
void add_tune_command(CLI::App& app);  // tune_command.cpp
void add_params_blob_command(CLI::App& app);  // params_blob_command.cpp

}  // namespace cpt::sim
