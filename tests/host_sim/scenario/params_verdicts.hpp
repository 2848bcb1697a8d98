#pragma once
// The verdicts of the two readers of a params file, in one form to compare: the simulator's
// (host_sim/scenario, nlohmann) and the board's (firmware/config, no heap). Used by the
// agreement test and its fuzz target (tests/fuzz/params_readers_agree_fuzz.cpp).
#include <string>

#include "firmware/app/payload_params.hpp"
#include "firmware/config/params_text_reader.hpp"
#include "host_sim/scenario/firmware_params_json.hpp"
#include "host_sim/scenario/json_reader.hpp"

namespace cpt::test {

struct ParamsVerdict {
  bool ok = false;
  std::string params;  // the parameters read, as a full params file
  std::string key;     // the key refused ("" for the file as a whole)
};

inline std::string params_dump(const app::PayloadParams& p) {
  return sim::firmware_params_to_json(p).dump();
}

inline ParamsVerdict host_verdict(const std::string& text) {
  try {
    return {true, params_dump(sim::load_params_text(text, "f", app::PayloadParams{})), ""};
  } catch (const sim::ScenarioError& e) {
    // "f: not valid JSON: ...", "f: siz.n_min: given twice", "f: siz.eps_f_m: must be ..."
    std::string what = e.what();
    if (what.starts_with("f: ")) what.erase(0, 3);
    const std::string key = what.substr(0, what.find(": "));
    return {false, "", key == "not valid JSON" || key == "scenario" ? "" : key};
  }
}

inline ParamsVerdict board_verdict(const std::string& text) {
  static config::ParamsTextReader reader;
  app::PayloadParams p;
  const config::ParamsReadResult r = reader.read(text, p);
  if (!r.ok()) return {false, "", std::string(r.key.view())};
  return {true, params_dump(p), ""};
}

}  // namespace cpt::test
