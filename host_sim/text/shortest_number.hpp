#pragma once
// A double as the shortest text that reads back as the same double (std::to_chars): what the
// CSV files, the tuner's messages and the params-file errors print, so that no digit a reader
// needs is lost (1000.0001 is not shown as 1000) and none is invented (0.1 is not shown as
// 0.10000000000000001).
#include <charconv>
#include <string>

namespace cpt::sim {

inline std::string shortest_number(double v) {
  char buf[32];  // the longest double, -1.2345678901234567e-308, is 24 characters
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace cpt::sim
