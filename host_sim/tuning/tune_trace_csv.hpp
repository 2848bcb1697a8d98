#pragma once
// The tuner's trace as CSV: one row per objective call, in call order.
//
//   eval,<one column per tuned parameter, named by its key>,valid,cached,successes,
//   success_rate,mean_time_s,mean_error_m,objective,best_so_far
//
// Parameter values are the applied ones (integers rounded, the threshold in its own units,
// not log10). valid and cached are 1 or 0. An invalid candidate (not flown) has empty
// successes, success_rate, mean_time_s and mean_error_m; a statistic over an empty set (no
// success, no declaration) is empty too. Numbers are written in their shortest round-trip
// form, so the same trace is the same text.
#include <ostream>
#include <string>
#include <vector>

#include "host_sim/tuning/tunable_parameter.hpp"
#include "host_sim/tuning/tuner.hpp"

namespace cpt::sim::tuning {

std::string trace_csv_header(const std::vector<TunedParameter>& params);
std::string trace_csv_row(const TraceRow& row);

// Writes the header at construction and one flushed line per row, so a trace being written
// can be followed (and survives a killed run).
class TraceCsvWriter {
 public:
  TraceCsvWriter(std::ostream& out, const std::vector<TunedParameter>& params);
  void write(const TraceRow& row);

 private:
  std::ostream& out_;
};

}  // namespace cpt::sim::tuning
