#include "host_sim/campaign/run_csv.hpp"

#include <fstream>
#include <stdexcept>

#include "host_sim/text/shortest_number.hpp"

namespace cpt::sim::campaign {

void write_runs_csv(std::ostream& out, const CampaignRuns& runs) {
  if (runs.indices.size() != runs.results.size()) {
    throw std::invalid_argument("write_runs_csv: indices and results differ in size");
  }
  out << kRunCsvHeader << '\n';
  for (std::size_t k = 0; k < runs.results.size(); ++k) {
    const MissionResult& r = runs.results[k];
    out << runs.indices[k] << ',' << r.seed << ',' << to_string(r.outcome) << ','
        << (r.declared ? 1 : 0) << ',';
    if (r.declared) {
      out << shortest_number(r.source_m.x) << ',' << shortest_number(r.source_m.y) << ','
          << shortest_number(r.error_m) << ',' << shortest_number(r.identification_time_s);
    } else {
      out << ",,,";
    }
    out << ',' << r.lcdps << ',' << shortest_number(r.distance_m) << ',' << (r.home_reached ? 1 : 0)
        << ',' << shortest_number(r.mission_time_s) << ','
        << (r.declared ? app::to_string(r.declared_by) : "") << ','
        << shortest_number(r.true_source_m.x) << ',' << shortest_number(r.true_source_m.y) << '\n';
  }
}

void write_runs_csv(const std::string& path, const CampaignRuns& runs) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot open for writing");
  write_runs_csv(out, runs);
  out.flush();
  if (!out) throw std::runtime_error(path + ": write failed");
}

}  // namespace cpt::sim::campaign
