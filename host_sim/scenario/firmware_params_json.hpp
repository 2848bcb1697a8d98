#pragma once
// The firmware's parameters (cpt::app::PayloadParams) as JSON: the "firmware" section of a
// scenario, and on its own a params file (`cpt-sim run --params FILE`, the tuner's output).
#include <string>

#include <nlohmann/json.hpp>

#include "firmware/app/payload_params.hpp"
#include "host_sim/scenario/json_reader.hpp"

namespace cpt::sim {

// Reads the keys present in `reader` over `params` (keys absent keep their value), then
// checks every cross-field rule; throws ScenarioError naming the key.
void read_firmware_params(JsonReader& reader, app::PayloadParams& params);
nlohmann::ordered_json firmware_params_to_json(const app::PayloadParams& params);

// A params file: a JSON object with the firmware keys (as in a scenario's "firmware").
app::PayloadParams load_params_file(const std::string& path, const app::PayloadParams& base);

}  // namespace cpt::sim
