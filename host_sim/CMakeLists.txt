# The host simulator: simulated HAL back ends, physics, campaigns, tuning and the cpt-sim CLI.
find_package(CLI11 REQUIRED CONFIG)
find_package(nlohmann_json 3.10 REQUIRED CONFIG)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# Interfaces shared by the physics modules (environment.hpp) and the random streams.
add_library(cpt_sim_core INTERFACE)
add_library(cpt::sim_core ALIAS cpt_sim_core)
target_include_directories(cpt_sim_core INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(cpt_sim_core INTERFACE cpt::hal)

# Physics modules register here, one line each (keep the order: cli last).
add_subdirectory(plume)
add_subdirectory(vehicle)
add_subdirectory(sensors)
add_subdirectory(sim_hal)
add_subdirectory(scenario)
add_subdirectory(mission)
add_subdirectory(campaign)
add_subdirectory(tuning)
add_subdirectory(cli)
