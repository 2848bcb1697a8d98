#pragma once
// Scenario files (JSON). Every key is optional: a file states only what differs from the
// built-in paper scenario. Unknown keys, wrong types and out-of-range values are errors that
// name the key, e.g. "vehicle.max_speed_mps: must be a number". The sections:
//
//   { "dt_s", "plume_warmup_s", "success_radius_m", "return_limit_s", "home_radius_m",
//     "plume": {...}, "vehicle": {...}, "fluorometer": {...}, "dvl": {...},
//     "navigation": {...}, "firmware": {...} }
//
// docs/scenario.md lists every key and ends with the whole default scenario as a file.
#include <string>

#include <nlohmann/json.hpp>

#include "host_sim/mission/scenario.hpp"
#include "host_sim/scenario/json_reader.hpp"

namespace cpt::sim {

// Reads `j` over the paper scenario; throws ScenarioError naming the key.
Scenario scenario_from_json(const nlohmann::json& j);
// Every key with its current value.
nlohmann::ordered_json scenario_to_json(const Scenario& s);
// A file; errors are prefixed with its path.
Scenario load_scenario_file(const std::string& path);
// What `cpt-sim run` and `campaign` fly: the scenario file (or the built-in paper scenario
// when empty), then the params file's firmware keys over it (when not empty).
Scenario load_scenario(const std::string& scenario_file, const std::string& params_file);

}  // namespace cpt::sim
