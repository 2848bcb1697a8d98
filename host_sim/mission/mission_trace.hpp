#pragma once
// What a mission leaves behind for figures and CSV: a trace sampled at the firmware's control
// rate, the odour hits, the LCDPs. Host code: plain vectors.
#include <cstdint>
#include <vector>

#include "firmware/behaviour/behaviour.hpp"
#include "hal/vec2.hpp"

namespace cpt::sim {

struct TraceRow {
  double t_s = 0.0;                // since the vehicle left home
  hal::Vec2 position_m;            // truth
  double heading_rad = 0.0;        // truth
  hal::Vec2 believed_m;            // the firmware's navigation
  behaviour::Behaviour behaviour = behaviour::Behaviour::kIdle;
  bool detecting = false;
  double concentration = 0.0;      // as the firmware last used it (Telemetry::concentration)
  bool flow_valid = false;
  double upflow_rad = 0.0;         // the firmware's filtered up-flow direction
  hal::Vec2 true_flow_mps;         // the water at the vehicle, truth
  double command_heading_rad = 0.0;
  hal::Vec2 goal_m;                // the (geofence-clamped) point guidance steers to
  int suspected_source_passes_left = 0;  // Find-Plume's approach; 0: not approaching
};

struct MissionTrace {
  std::vector<TraceRow> rows;
  std::vector<hal::Vec2> hits;   // believed positions of the first sample of each contact
  std::vector<hal::Vec2> lcdps;
};

}  // namespace cpt::sim
