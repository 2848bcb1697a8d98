# Strict JSON reading and writing of parameter structs, and the firmware's params files.
add_library(cpt_scenario_json STATIC json_reader.cpp firmware_params_json.cpp)
add_library(cpt::scenario_json ALIAS cpt_scenario_json)
target_link_libraries(cpt_scenario_json PUBLIC cpt::firmware nlohmann_json::nlohmann_json)
target_include_directories(cpt_scenario_json PUBLIC ${PROJECT_SOURCE_DIR})
cpt_host_rules(cpt_scenario_json)
