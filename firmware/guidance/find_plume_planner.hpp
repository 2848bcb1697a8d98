#pragma once
// Find-Plume: a lawn-mower search across the flow that works its way up-flow through the
// operation area, bouncing back down-flow when it reaches the up-flow edge. The lanes are
// perpendicular to the up-flow direction at the time the search starts, so every lane
// crosses a plume that lies along the flow.
#include <cstdint>

#include "firmware/guidance/geofence.hpp"
#include "hal/status.hpp"
#include "hal/vec2.hpp"

namespace cpt::guidance {

struct FindPlumeParams {
  double lane_spacing_m = 15.0;  // up-flow step between lanes; < the plume's width far down
  double edge_margin_m = 5.0;    // lanes stay this far inside the operation area
  // A search that follows a failed Reacquire (the plume was lost, not never found) starts
  // its lanes at the last detection moved this far down-flow, when restart_at_last_detection
  // is set: the plume passed there, so sweeping up-flow from just below it finds it sooner
  // than lanes from wherever the cast ended. Otherwise it starts where the vehicle is.
  bool restart_at_last_detection = false;
  double restart_downflow_m = 20.0;

  hal::Status validate() const;
};

class FindPlumePlanner {
 public:
  // kInvalidArgument for bad parameters or an area too small for the margins.
  hal::Status configure(const FindPlumeParams& params, Rect operation_area);

  // A new search from `from_m`, lanes across `upflow_rad`.
  void start(hal::Vec2 from_m, double upflow_rad);
  // The waypoint to steer to now (inside the operation area).
  hal::Vec2 current() const;
  // The current waypoint is reached: on to the next.
  void advance();
  std::uint32_t legs() const { return legs_; }

 private:
  hal::Vec2 point(double along_m, double across_m) const;

  FindPlumeParams params_{};
  Rect area_{};
  hal::Vec2 up_{1.0, 0.0};      // up-flow unit vector
  hal::Vec2 across_{0.0, 1.0};  // up-flow turned +90 deg
  double along_min_ = 0.0, along_max_ = 0.0, across_min_ = 0.0, across_max_ = 0.0;
  double along_ = 0.0;          // the current lane
  double direction_ = 1.0;      // +1 moving up-flow, -1 moving back down-flow
  bool at_far_end_ = false;     // false: heading across; true: stepping to the next lane
  bool to_max_side_ = true;     // which side of the area the current lane runs toward
  std::uint32_t legs_ = 0;
};

}  // namespace cpt::guidance
