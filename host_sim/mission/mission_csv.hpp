#pragma once
#include <ostream>

#include "host_sim/mission/mission_trace.hpp"

namespace cpt::sim {

// One row per control step: time, true and believed pose, behaviour, detection, the
// firmware's flow estimate and the true flow, the command and the guidance goal.
void write_trace_csv(std::ostream& out, const MissionTrace& trace);

}  // namespace cpt::sim
