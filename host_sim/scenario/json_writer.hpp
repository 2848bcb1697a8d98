#pragma once
// The mirror of JsonReader: the same calls write the current values into a JSON object, so
// one visit function per parameter struct (see *_json.hpp) both reads and writes it and the
// two can never disagree about a key's name or unit.
#include <cstdint>
#include <numbers>
#include <string>

#include <nlohmann/json.hpp>

#include "host_sim/scenario/json_reader.hpp"

namespace cpt::sim {

class JsonWriter {
 public:
  explicit JsonWriter(nlohmann::ordered_json& object) : object_(object) {
    if (!object_.is_object()) object_ = nlohmann::ordered_json::object();
  }

  void number(const char* key, double& v, double, double, Bound = Bound::kInclusive) {
    object_[key] = v;
  }
  void degrees(const char* key, double& rad, double, double) {
    object_[key] = config::rad_to_degrees(rad);
  }
  void seconds_as_us(const char* key, std::uint64_t& us, double, double) {
    object_[key] = config::us_to_seconds(us);
  }
  void boolean(const char* key, bool& v) { object_[key] = v; }
  template <typename Int>
  void integer(const char* key, Int& v, long long, long long) {
    object_[key] = static_cast<long long>(v);
  }
  void point(const char* key, double& x, double& y, double = 0.0) { object_[key] = {x, y}; }
  std::string choice(const char* key, const std::string& current,
                     std::initializer_list<const char*>) {
    object_[key] = current;
    return current;
  }
  JsonWriter child(const char* key) {
    object_[key] = nlohmann::ordered_json::object();
    return JsonWriter(object_[key]);
  }
  void finish() const {}
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw ScenarioError(key + ": " + what);
  }

 private:
  nlohmann::ordered_json& object_;
};

}  // namespace cpt::sim
