#pragma once
// The per-run CSV of a campaign: a header line, then one line per completed run in index
// order. Columns:
//   index, seed, outcome, declared, source_x_m, source_y_m, error_m, identification_time_s,
//   lcdps, distance_m, home_reached, mission_time_s, declared_by, true_source_x_m,
//   true_source_y_m
// outcome is success | declared_wrong | over_time | aborted; declared and home_reached are
// 0 or 1; source, error and identification time are empty when nothing was declared. Numbers
// are written in the shortest form that reads back to the same double. The true source is
// the run's own (the same in every row unless the scenario draws it per run).
#include <ostream>
#include <string>

#include "host_sim/campaign/campaign_runner.hpp"

namespace cpt::sim::campaign {

inline constexpr const char* kRunCsvHeader =
    "index,seed,outcome,declared,source_x_m,source_y_m,error_m,identification_time_s,lcdps,"
    "distance_m,home_reached,mission_time_s,declared_by,true_source_x_m,true_source_y_m";

void write_runs_csv(std::ostream& out, const CampaignRuns& runs);

// Writes the CSV to `path`; throws std::runtime_error naming the file if it cannot.
void write_runs_csv(const std::string& path, const CampaignRuns& runs);

}  // namespace cpt::sim::campaign
