#include "host_sim/mission/mission_csv.hpp"

#include <numbers>

#include <fmt/format.h>
#include <fmt/ostream.h>

namespace cpt::sim {

void write_trace_csv(std::ostream& out, const MissionTrace& trace) {
  constexpr double kDeg = 180.0 / std::numbers::pi;
  out << "time_s,x_m,y_m,heading_deg,believed_x_m,believed_y_m,behaviour,detecting,"
         "concentration,flow_valid,upflow_deg,true_flow_u_mps,true_flow_v_mps,"
         "command_heading_deg,goal_x_m,goal_y_m,suspected_source_passes_left\n";
  for (const TraceRow& r : trace.rows) {
    fmt::print(out, "{:.2f},{:.3f},{:.3f},{:.2f},{:.3f},{:.3f},{},{},{:.6g},{},{:.2f},{:.4f},{:.4f},"
                    "{:.2f},{:.3f},{:.3f},{}\n",
               r.t_s, r.position_m.x, r.position_m.y, r.heading_rad * kDeg, r.believed_m.x,
               r.believed_m.y, behaviour::to_string(r.behaviour), r.detecting ? 1 : 0,
               r.concentration, r.flow_valid ? 1 : 0, r.upflow_rad * kDeg, r.true_flow_mps.x,
               r.true_flow_mps.y, r.command_heading_rad * kDeg, r.goal_m.x, r.goal_m.y,
               r.suspected_source_passes_left);
  }
}

}  // namespace cpt::sim
