#include "host_sim/cli/lcdp_csv.hpp"

#include <charconv>
#include <cmath>
#include <sstream>
#include <string_view>
#include <system_error>

#include "firmware/guidance/geofence.hpp"
#include "host_sim/cli/command_error.hpp"
#include "host_sim/scenario/json_reader.hpp"
#include "host_sim/text/shortest_number.hpp"

namespace cpt::sim {
namespace {

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

[[noreturn]] void fail(const std::string& path, std::size_t line, const std::string& what) {
  throw CommandError(path + ":" + std::to_string(line) + ": " + what);
}

double parse_number(std::string_view field, const std::string& path, std::size_t line,
                    const char* name) {
  field = trim(field);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (field.empty() || ec != std::errc{} || end != field.data() + field.size()) {
    fail(path, line, std::string("malformed ") + name + " '" + std::string(field) + "'");
  }
  if (!std::isfinite(value)) {
    fail(path, line, std::string(name) + " is not a finite number");
  }
  // The vehicle refuses a navigation fix farther out, so it never records such an LCDP, and
  // SIZ_F's spreads of points 1e308 m apart overflow.
  if (std::abs(value) > guidance::kMaxCoordinate_m) {
    fail(path, line, std::string(name) + " " + shortest_number(value) + " is beyond " +
                         shortest_number(guidance::kMaxCoordinate_m) +
                         " m, farther out than the vehicle takes a navigation fix");
  }
  return value;
}

}  // namespace

std::vector<hal::Vec2> read_lcdp_csv(const std::string& path, std::size_t max_points) {
  std::istringstream in(read_whole_file(path));  // its errors name the path ("is a directory")

  std::string text;
  std::size_t line_no = 0;
  if (!std::getline(in, text)) fail(path, 1, "empty file: expected the header 'x,y'");
  ++line_no;
  if (trim(text) != "x,y") fail(path, line_no, "expected the header 'x,y'");

  std::vector<hal::Vec2> points;
  while (std::getline(in, text)) {
    ++line_no;
    const std::string_view row = trim(text);
    if (row.empty()) continue;  // blank lines carry nothing
    const auto comma = row.find(',');
    if (comma == std::string_view::npos || row.find(',', comma + 1) != std::string_view::npos) {
      fail(path, line_no, "expected two fields 'x,y'");
    }
    if (points.size() == max_points) {
      fail(path, line_no,
           "more than " + std::to_string(max_points) + " LCDPs: the firmware queue holds no more");
    }
    points.push_back({parse_number(row.substr(0, comma), path, line_no, "x"),
                      parse_number(row.substr(comma + 1), path, line_no, "y")});
  }
  if (in.bad()) fail(path, line_no, "read error");
  return points;
}

}  // namespace cpt::sim
