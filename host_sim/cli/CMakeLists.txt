# cpt-sim: one executable, one source file per subcommand.
find_package(fmt REQUIRED CONFIG)
add_executable(cpt-sim
  main.cpp
  lcdp_csv.cpp
  siz_command.cpp
  run_command.cpp
  mission_campaign.cpp
  plume_command.cpp
  vehicle_command.cpp
  tune_command.cpp
  params_blob_command.cpp
)
target_link_libraries(cpt-sim PRIVATE cpt::firmware cpt::mission CLI11::CLI11 nlohmann_json::nlohmann_json
  fmt::fmt)
target_link_libraries(cpt-sim PRIVATE cpt::plume cpt::campaign_cli)
target_link_libraries(cpt-sim PRIVATE cpt::vehicle)
target_link_libraries(cpt-sim PRIVATE cpt::tuning)
cpt_host_rules(cpt-sim)
