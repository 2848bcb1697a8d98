#pragma once
// The firmware's parameters (cpt::app::PayloadParams) as JSON: the "firmware" section of a
// scenario, and on its own a params file (`cpt-sim run --params FILE`, the tuner's output).
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "firmware/app/payload_params.hpp"
#include "host_sim/scenario/json_reader.hpp"

namespace cpt::sim {

// What a caller does to the parameters after their keys are read and before the cross-field
// rules are checked (a scenario sets what it decides itself; it may throw ScenarioError).
using FirmwareFixup = std::function<void(app::PayloadParams&)>;

// Reads the keys present in `reader` over `params` (keys absent keep their value), applies
// `fixup` if given, then checks every cross-field rule; throws ScenarioError naming the key.
void read_firmware_params(JsonReader& reader, app::PayloadParams& params,
                          const FirmwareFixup& fixup = {});
nlohmann::ordered_json firmware_params_to_json(const app::PayloadParams& params);

// One numeric key of a params file ("siz.eps_f_m"), as read_firmware_params checks it: a
// value in [lo, hi] (lo itself refused when lo_exclusive), in the file's units (degrees,
// seconds), a whole number when `integer`. This is how the tuner learns what it may search,
// so that the params file's visit functions stay the one map from keys to fields.
struct NumericParamKey {
  double lo = 0.0;
  double hi = 0.0;
  bool lo_exclusive = false;
  bool integer = false;
};
// nullopt unless `key` is a numeric key (not a boolean, a point, a section or unknown).
std::optional<NumericParamKey> numeric_param_key(std::string_view key);
// The value of numeric key `key` in the file's units; ScenarioError for any other key.
double numeric_param_value(const app::PayloadParams& params, std::string_view key);
// Sets numeric key `key` to `value`, in the file's units, with the reader's conversions
// (degrees to radians, seconds to microseconds). Unlike a file, which must hold a whole
// number for an integer key, an integer is rounded to the nearest (halves away from zero);
// integers and microseconds are held inside the key's range, so they cannot wrap round their
// field's type. Nothing else is checked (the caller runs PayloadParams::validate());
// ScenarioError for a key that is not numeric or a value that is not finite.
void set_numeric_param(app::PayloadParams& params, std::string_view key, double value);

// A params file: a JSON object with the firmware keys (as in a scenario's "firmware").
app::PayloadParams load_params_file(const std::string& path, const app::PayloadParams& base,
                                    const FirmwareFixup& fixup = {});
// The same for a params file's text, named `name` in messages.
app::PayloadParams load_params_text(std::string_view text, const std::string& name,
                                    const app::PayloadParams& base);

}  // namespace cpt::sim
