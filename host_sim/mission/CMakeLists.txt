# The closed-loop mission: scenario, the run loop (firmware on the simulated HAL against the
# plume), its trace, CSV and figure.
find_package(fmt REQUIRED CONFIG)
add_library(cpt_mission STATIC
  scenario.cpp
  source_placement.cpp
  scenario_json.cpp
  mission_runner.cpp
  mission_csv.cpp
  mission_svg.cpp
)
add_library(cpt::mission ALIAS cpt_mission)
target_link_libraries(cpt_mission PUBLIC cpt::firmware cpt::plume cpt::sim_hal cpt::scenario_json
  PRIVATE fmt::fmt)
target_include_directories(cpt_mission PUBLIC ${PROJECT_SOURCE_DIR})
cpt_host_rules(cpt_mission)
