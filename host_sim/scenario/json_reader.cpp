#include "host_sim/scenario/json_reader.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <set>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "host_sim/text/shortest_number.hpp"

namespace cpt::sim {

namespace {

// Where the parse is: the containers open and, for each object, its current key; so that a
// number nlohmann refuses as too large for a double is reported with its key, as the board's
// reader reports it. Shared by the copies nlohmann makes of the callback below.
struct ParsePosition {
  std::vector<bool> is_object;     // the open containers, outermost first
  std::vector<std::string> key;    // the current key of each (empty: an array, or none yet)

  // "siz.eps_f_m": the keys of the open objects that have one ("" at the root).
  std::string path() const {
    std::string out;
    for (std::size_t i = 0; i < is_object.size(); ++i) {
      if (is_object[i] && !key[i].empty()) out += (out.empty() ? "" : ".") + key[i];
    }
    return out;
  }
};

// nlohmann keeps the last of two equal keys; a file that gives a key twice is refused instead
// (as the board's reader refuses it), since one of the two values would be lost silently.
class DuplicateKeyCheck {
 public:
  DuplicateKeyCheck(std::string name, ParsePosition& position)
      : name_(std::move(name)), position_(&position) {}

  bool operator()(int depth, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    using Event = nlohmann::json::parse_event_t;
    const auto level = static_cast<std::size_t>(depth);
    ParsePosition& at = *position_;
    if (event == Event::object_start || event == Event::array_start) {
      at.is_object.resize(level);
      at.key.resize(level);
      at.is_object.push_back(event == Event::object_start);
      at.key.emplace_back();
      keys_.resize(level + 1);
      keys_[level].clear();
    } else if (event == Event::object_end || event == Event::array_end) {
      at.is_object.resize(level);
      at.key.resize(level);
    } else if (event == Event::key && level >= 1 && level <= at.key.size()) {
      const std::string& key = parsed.get_ref<const std::string&>();
      at.key[level - 1] = key;
      if (!keys_[level - 1].insert(key).second) {
        throw ScenarioError(name_ + ": " + at.path() + ": given twice");
      }
    }
    return true;
  }

 private:
  std::string name_;
  ParsePosition* position_;                  // also the path a duplicate's message names
  std::vector<std::set<std::string>> keys_;  // the keys seen so far in each open object
};

}  // namespace

std::string read_whole_file(const std::string& path, std::size_t max_bytes) {
  // An ifstream opens a directory on Linux, and libstdc++'s first read of it then throws
  // ios_base::failure ("basic_filebuf::underflow ...: Is a directory"), naming no file.
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw ScenarioError(path + ": is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path + ": cannot open file");
  std::string text;
  std::array<char, 65536> chunk{};
  try {
    while (text.size() <= max_bytes) {
      in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
      const auto got = static_cast<std::size_t>(in.gcount());
      if (got == 0) break;
      text.append(chunk.data(), std::min(got, max_bytes + 1 - text.size()));
    }
  } catch (const std::ios_base::failure&) {  // the same throw for any other read error
    throw ScenarioError(path + ": cannot read file");
  }
  if (in.bad()) throw ScenarioError(path + ": cannot read file");
  if (text.size() > max_bytes) {
    throw InputTooLarge(path + ": more than " + std::to_string(max_bytes) + " bytes");
  }
  return text;
}

nlohmann::json parse_json_file(const std::string& path) {
  return parse_json_text(read_whole_file(path), path);
}

nlohmann::json parse_json_text(std::string_view text, const std::string& name) {
  // nlohmann ends its input at a NUL byte, so "{}" and then a NUL and anything at all would
  // read as "{}". JSON allows no NUL byte anywhere, and the board's reader refuses it.
  if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos) {
    throw ScenarioError(name + ": not valid JSON: a NUL byte at byte " + std::to_string(nul));
  }
  ParsePosition position;
  try {
    return nlohmann::json::parse(text, DuplicateKeyCheck(name, position));
  } catch (const nlohmann::json::out_of_range& e) {
    // A number beyond a double (406) is the value of a key: name it.
    const std::string path = position.path();
    if (e.id != 406 || path.empty()) throw ScenarioError(name + ": not valid JSON: " + e.what());
    throw ScenarioError(name + ": " + path + ": out of range, beyond a double (" + e.what() +
                        ")");
  } catch (const nlohmann::json::exception& e) {  // a parse error
    throw ScenarioError(name + ": not valid JSON: " + e.what());
  }
}

JsonReader::JsonReader(const nlohmann::json& object, std::string path)
    : object_(object), path_(std::move(path)) {
  if (!object_.is_object()) {
    throw ScenarioError((path_.empty() ? std::string("scenario") : path_) +
                        ": must be a JSON object");
  }
}

const nlohmann::json& JsonReader::empty_object() {
  static const nlohmann::json empty = nlohmann::json::object();
  return empty;
}

std::string JsonReader::path_of(const std::string& key) const {
  if (key.empty()) return path_.empty() ? "scenario" : path_;
  return path_.empty() ? key : path_ + "." + key;
}

void JsonReader::fail(const std::string& key, const std::string& what) const {
  throw ScenarioError(path_of(key) + ": " + what);
}

bool JsonReader::has(const char* key) const { return object_.contains(key); }

const nlohmann::json& JsonReader::at(const char* key) {
  read_.insert(key);
  return object_.at(key);
}

void JsonReader::number(const char* key, double& out, double lo, double hi, Bound lo_bound) {
  if (!has(key)) return;
  const auto& v = at(key);
  if (!v.is_number()) fail(key, "must be a number");
  const double x = v.get<double>();
  const bool low_ok = lo_bound == Bound::kInclusive ? x >= lo : x > lo;
  if (!std::isfinite(x) || !low_ok || x > hi) {
    // Every digit of the value: 1000.0001 shown as "1000" would contradict the bound it broke.
    fail(key, "must be in " + std::string(lo_bound == Bound::kInclusive ? "[" : "(") +
                  shortest_number(lo) + ", " + shortest_number(hi) + "], got " +
                  shortest_number(x));
  }
  out = x;
}

void JsonReader::degrees(const char* key, double& out_rad, double lo_deg, double hi_deg) {
  if (!has(key)) return;
  double deg = config::rad_to_degrees(out_rad);
  number(key, deg, lo_deg, hi_deg);
  out_rad = config::degrees_to_rad(deg);
}

void JsonReader::seconds_as_us(const char* key, std::uint64_t& out_us, double lo_s, double hi_s) {
  double s = config::us_to_seconds(out_us);
  if (!has(key)) return;
  number(key, s, lo_s, hi_s);
  out_us = config::seconds_to_us(s);
}

void JsonReader::boolean(const char* key, bool& out) {
  if (!has(key)) return;
  const auto& v = at(key);
  if (!v.is_boolean()) fail(key, "must be true or false");
  out = v.get<bool>();
}

void JsonReader::integer_impl(const char* key, long long& out, long long lo, long long hi) {
  if (!has(key)) return;
  const auto& v = at(key);
  if (!v.is_number_integer()) fail(key, "must be an integer");
  const long long x = v.get<long long>();
  if (x < lo || x > hi) {
    fail(key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                  std::to_string(x));
  }
  out = x;
}

void JsonReader::point(const char* key, double& x, double& y, double max_abs) {
  if (!has(key)) return;
  const auto& v = at(key);
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) {
    fail(key, "must be [x, y]");
  }
  const double a = v[0].get<double>();
  const double b = v[1].get<double>();
  if (!std::isfinite(a) || !std::isfinite(b)) fail(key, "must be finite");
  if (!(std::abs(a) <= max_abs) || !(std::abs(b) <= max_abs)) {
    fail(key, "must be in [" + shortest_number(-max_abs) + ", " + shortest_number(max_abs) +
                  "] on both axes, got [" + shortest_number(a) + ", " + shortest_number(b) + "]");
  }
  x = a;
  y = b;
}

std::string JsonReader::choice(const char* key, const std::string& current,
                               std::initializer_list<const char*> choices) {
  if (!has(key)) return current;
  const auto& v = at(key);
  std::string list;
  for (const char* c : choices) list += (list.empty() ? "" : ", ") + std::string(c);
  if (!v.is_string()) fail(key, "must be one of: " + list);
  const std::string s = v.get<std::string>();
  for (const char* c : choices) {
    if (s == c) return s;
  }
  fail(key, "must be one of: " + list + "; got '" + s + "'");
}

JsonReader JsonReader::child(const char* key) {
  if (!has(key)) return JsonReader(empty_object(), path_of(key));
  const auto& v = at(key);
  if (!v.is_object()) fail(key, "must be a JSON object");
  return JsonReader(v, path_of(key));
}

void JsonReader::finish() const {
  for (const auto& [key, value] : object_.items()) {
    if (read_.count(key) == 0) fail(key, "unknown key");
  }
}

}  // namespace cpt::sim
