#pragma once
// The figure of one mission (like Figures 2 and 3 of Kang et al.): the plume at the end of
// the run, the trajectory coloured by behaviour, odour hits, LCDPs, the declared and the true
// source, home, the operation area and the geofence.
#include <ostream>

#include "host_sim/mission/mission_result.hpp"
#include "host_sim/mission/mission_trace.hpp"
#include "host_sim/mission/scenario.hpp"

namespace cpt::sim {

class PlumeModel;

void write_mission_svg(std::ostream& out, const Scenario& scenario, const PlumeModel& plume,
                       const MissionTrace& trace, const MissionResult& result);

// The colour a behaviour is drawn in (shared by the legend and the track).
const char* behaviour_colour(behaviour::Behaviour b);

}  // namespace cpt::sim
