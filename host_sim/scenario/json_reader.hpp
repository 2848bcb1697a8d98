#pragma once
// Strict reading of a JSON object into parameter structs: every key is optional (the struct's
// default stands), but a key that is present must have the right type and lie in its range,
// and a key nobody reads is an error. Every error names the full key path, for example
// "firmware.siz.eps_f_m: must be in (0, 1000], got -1".
#include <cstddef>
#include <cstdint>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "firmware/config/key_units.hpp"

namespace cpt::sim {

struct ScenarioError : std::runtime_error {
  explicit ScenarioError(const std::string& what) : std::runtime_error(what) {}
};

// read_whole_file()'s refusal of a file larger than it may be.
struct InputTooLarge : ScenarioError {
  explicit InputTooLarge(const std::string& what) : ScenarioError(what) {}
};

using config::Bound;

// The most an input file read whole may hold, 64 MiB: a scenario, params or LCDP file is a few
// kilobytes, and /dev/zero or a stray log given by mistake must not fill the memory first.
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{64} << 20;

// The whole content of file `path`, byte for byte; ScenarioError "PATH: is a directory" /
// "PATH: cannot open file" / "PATH: cannot read file", or InputTooLarge "PATH: more than MAX
// bytes" (read no further than one byte past `max_bytes`).
std::string read_whole_file(const std::string& path, std::size_t max_bytes = kMaxInputFileBytes);
// The JSON in file `path`; read_whole_file()'s errors, or "PATH: not valid JSON: ...".
// A key given twice in one object is refused ("PATH: siz.n_min: given twice"), and so is a
// number beyond a double's range, naming its key ("PATH: siz.eps_f_m: out of range, beyond a
// double (...)"; "not valid JSON" for one that is no key's value).
nlohmann::json parse_json_file(const std::string& path);
// The same for `text`, named `name` in messages.
nlohmann::json parse_json_text(std::string_view text, const std::string& name);

class JsonReader {
 public:
  // `object` must be a JSON object; `path` is its key path ("" for the root).
  JsonReader(const nlohmann::json& object, std::string path);

  bool has(const char* key) const;

  // A number in [lo, hi] (or (lo, hi] with lo_bound = kExclusive).
  void number(const char* key, double& out, double lo, double hi,
              Bound lo_bound = Bound::kInclusive);
  // An angle given in degrees under `key`, stored in radians, degrees within [lo, hi].
  void degrees(const char* key, double& out_rad, double lo_deg, double hi_deg);
  // Seconds in [lo, hi] stored as microseconds.
  void seconds_as_us(const char* key, std::uint64_t& out_us, double lo_s, double hi_s);
  void boolean(const char* key, bool& out);
  template <typename Int>
  void integer(const char* key, Int& out, long long lo, long long hi) {
    long long v = static_cast<long long>(out);
    integer_impl(key, v, lo, hi);
    out = static_cast<Int>(v);
  }
  // A [x, y] pair of finite numbers, each of magnitude <= max_abs.
  void point(const char* key, double& x, double& y,
             double max_abs = std::numeric_limits<double>::infinity());
  // One of `choices` (a string).
  std::string choice(const char* key, const std::string& current,
                     std::initializer_list<const char*> choices);

  // The sub-object under `key`: a reader of it (an empty object when absent).
  JsonReader child(const char* key);

  // Throws for every key present but never read.
  void finish() const;

  // Throws a ScenarioError about `key` (or about this object when key is empty).
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  std::string path_of(const std::string& key) const;

 private:
  const nlohmann::json& at(const char* key);
  void integer_impl(const char* key, long long& out, long long lo, long long hi);

  static const nlohmann::json& empty_object();
  const nlohmann::json& object_;
  std::string path_;
  std::set<std::string> read_;
};

}  // namespace cpt::sim
