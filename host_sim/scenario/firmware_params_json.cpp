#include "host_sim/scenario/firmware_params_json.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <utility>

#include "firmware/app/payload_app.hpp"
#include "firmware/config/params_keys.hpp"

#include "host_sim/scenario/json_writer.hpp"

namespace cpt::sim {
namespace {

using config::visit_all;

// The rules that tie keys together (config::kCrossFieldRules), each naming its key.
void check_cross_field(const JsonReader& r, const app::PayloadParams& p) {
  if (const config::CrossFieldRule* broken = config::first_broken_rule(p)) {
    r.fail(broken->key, broken->message);
  }
}

// Finds one numeric key in the visit functions and describes, reads or writes it: the third
// visitor next to JsonReader and JsonWriter, with their conversions (degrees, seconds).
class NumericKeyVisitor {
 public:
  enum class Op { kDescribe, kGet, kSet };
  struct Search {
    std::string_view key;  // "section.key"
    Op op;
    double value = 0.0;    // kGet: the value found; kSet: the value to write
    std::optional<NumericParamKey> found;
  };

  NumericKeyVisitor(Search& search, std::string prefix)
      : search_(search), prefix_(std::move(prefix)) {}

  void number(const char* key, double& v, double lo, double hi,
              Bound lo_bound = Bound::kInclusive) {
    if (!matches(key, lo, hi, lo_bound == Bound::kExclusive, false)) return;
    if (search_.op == Op::kGet) search_.value = v;
    if (search_.op == Op::kSet) v = search_.value;
  }
  void degrees(const char* key, double& rad, double lo, double hi) {
    if (!matches(key, lo, hi, false, false)) return;
    if (search_.op == Op::kGet) search_.value = config::rad_to_degrees(rad);
    if (search_.op == Op::kSet) rad = config::degrees_to_rad(search_.value);
  }
  void seconds_as_us(const char* key, std::uint64_t& us, double lo, double hi) {
    if (!matches(key, lo, hi, false, false)) return;
    if (search_.op == Op::kGet) search_.value = config::us_to_seconds(us);
    if (search_.op == Op::kSet) {
      us = config::seconds_to_us(std::clamp(search_.value, lo, hi));
    }
  }
  template <typename Int>
  void integer(const char* key, Int& v, long long lo, long long hi) {
    const auto lo_d = static_cast<double>(lo);
    const auto hi_d = static_cast<double>(hi);
    if (!matches(key, lo_d, hi_d, false, true)) return;
    if (search_.op == Op::kGet) search_.value = static_cast<double>(v);
    if (search_.op == Op::kSet) {
      v = static_cast<Int>(std::clamp(std::round(search_.value), lo_d, hi_d));
    }
  }
  void boolean(const char*, bool&) {}
  void point(const char*, double&, double&, double) {}
  NumericKeyVisitor child(const char* key) { return {search_, prefix_ + key + "."}; }
  void finish() const {}

 private:
  bool matches(const char* key, double lo, double hi, bool lo_exclusive, bool integer) {
    if (search_.found || prefix_ + key != search_.key) return false;
    search_.found = NumericParamKey{lo, hi, lo_exclusive, integer};
    return true;
  }

  Search& search_;
  std::string prefix_;
};

NumericKeyVisitor::Search find_numeric(app::PayloadParams& params, std::string_view key,
                                       NumericKeyVisitor::Op op, double value) {
  NumericKeyVisitor::Search search{key, op, value, std::nullopt};
  NumericKeyVisitor v(search, "");
  visit_all(v, params);
  if (op != NumericKeyVisitor::Op::kDescribe && !search.found) {
    throw ScenarioError(std::string(key) + ": not a numeric firmware parameter");
  }
  return search;
}

}  // namespace

std::optional<NumericParamKey> numeric_param_key(std::string_view key) {
  app::PayloadParams scratch;
  return find_numeric(scratch, key, NumericKeyVisitor::Op::kDescribe, 0.0).found;
}

double numeric_param_value(const app::PayloadParams& params, std::string_view key) {
  app::PayloadParams copy = params;
  return find_numeric(copy, key, NumericKeyVisitor::Op::kGet, 0.0).value;
}

void set_numeric_param(app::PayloadParams& params, std::string_view key, double value) {
  if (!std::isfinite(value)) {
    throw ScenarioError(std::string(key) + ": a value must be a finite number");
  }
  (void)find_numeric(params, key, NumericKeyVisitor::Op::kSet, value);
}

void read_firmware_params(JsonReader& reader, app::PayloadParams& params,
                          const FirmwareFixup& fixup) {
  app::PayloadParams p = params;
  visit_all(reader, p);
  reader.finish();
  if (fixup) fixup(p);
  check_cross_field(reader, p);
  params = p;
}

nlohmann::ordered_json firmware_params_to_json(const app::PayloadParams& params) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  JsonWriter w(out);
  app::PayloadParams copy = params;
  visit_all(w, copy);
  return out;
}

namespace {

// The params file `j` (named `name` in messages) read over `base`.
app::PayloadParams params_from_json(const nlohmann::json& j, const std::string& name,
                                    const app::PayloadParams& base,
                                    const FirmwareFixup& fixup = {}) {
  try {
    JsonReader r(j, "");
    app::PayloadParams p = base;
    read_firmware_params(r, p, fixup);
    return p;
  } catch (const ScenarioError& e) {
    throw ScenarioError(name + ": " + e.what());
  }
}

}  // namespace

app::PayloadParams load_params_file(const std::string& path, const app::PayloadParams& base,
                                    const FirmwareFixup& fixup) {
  return params_from_json(parse_json_file(path), path, base, fixup);
}

app::PayloadParams load_params_text(std::string_view text, const std::string& name,
                                    const app::PayloadParams& base) {
  return params_from_json(parse_json_text(text, name), name, base);
}

}  // namespace cpt::sim
