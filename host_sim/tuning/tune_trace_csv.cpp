#include "host_sim/tuning/tune_trace_csv.hpp"

#include <optional>

#include "host_sim/text/shortest_number.hpp"

namespace cpt::sim::tuning {
namespace {

std::string number(const std::optional<double>& v) {
  return v ? shortest_number(*v) : std::string();
}

}  // namespace

std::string trace_csv_header(const std::vector<TunedParameter>& params) {
  std::string h = "eval";
  for (const TunedParameter& p : params) h += std::string(",") + p.name();
  return h + ",valid,cached,successes,success_rate,mean_time_s,mean_error_m,objective,best_so_far";
}

std::string trace_csv_row(const TraceRow& row) {
  const EvalResult& r = row.result;
  std::string line = std::to_string(row.eval);
  for (double v : row.values) line += "," + number(v);
  line += r.valid ? ",1" : ",0";
  line += row.cached ? ",1," : ",0,";
  if (r.valid) line += std::to_string(r.successes);
  line += "," + number(r.success_rate) + "," + number(r.mean_time_s) + "," + number(r.mean_error_m);
  return line + "," + number(r.objective) + "," + number(row.best_so_far);
}

TraceCsvWriter::TraceCsvWriter(std::ostream& out, const std::vector<TunedParameter>& params)
    : out_(out) {
  out_ << trace_csv_header(params) << '\n' << std::flush;
}

void TraceCsvWriter::write(const TraceRow& row) { out_ << trace_csv_row(row) << '\n' << std::flush; }

}  // namespace cpt::sim::tuning
