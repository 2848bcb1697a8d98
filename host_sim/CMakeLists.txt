# The host simulator: simulated HAL back ends, physics, campaigns, tuning and the cpt-sim CLI.
find_package(CLI11 REQUIRED CONFIG)
find_package(nlohmann_json 3.10 REQUIRED CONFIG)

add_subdirectory(cli)
