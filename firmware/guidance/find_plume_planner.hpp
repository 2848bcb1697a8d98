#pragma once
// Find-Plume: a lawn-mower search across the flow that works its way up-flow through the
// operation area, bouncing back down-flow when it reaches the up-flow edge. The lanes are
// perpendicular to the up-flow direction at the time the search starts (or to the area's
// axis nearest to it), so every lane crosses a plume that lies along the flow.
//
// Faint traces focus the search. Far down-flow the plume is old and diluted: too faint for
// a detection (the detector's threshold keeps detections, and so LCDPs, to the young plume
// near the source) but still a sign that the source lies up-flow. A trace narrows the lanes
// to a band across the flow centred on it and restarts the climb up-flow from it; each lane
// flown without a new trace widens the band again, as a moth's cast widens when it loses
// the odour. The search then follows the old plume up to the young one instead of sweeping
// the whole width of the area lane after lane.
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
  // Lanes square to the operation area: the up-flow direction at the start is rounded to the
  // nearest of the area's four axis directions, so the lanes are the rectangle's own and
  // sweep it edge to edge. Lanes at 40 deg to a rectangle leave two of its corners unswept,
  // and in a meandering flow the up-flow direction at the start is often that far off.
  bool square_to_area = false;
  // A sample above trace_threshold (in the detector's units; below its threshold) is a
  // trace; 0 turns the focus off. The band is +-focus_half_width_m across the flow around
  // the newest trace and widens by focus_widen_m on each side per lane without one.
  double trace_threshold = 0.0;
  double focus_half_width_m = 20.0;
  double focus_widen_m = 10.0;
  // Which value the trace test reads when the detector undoes the sensor's lag
  // (ChemicalDetectorParams::response_time_s > 0): false, the compensated estimate, as every
  // other threshold does; true, the sensor's own reading. The old plume's filaments are wide,
  // so the lag lowers them little, and it averages the reading noise that the compensation
  // multiplies (about 7-fold at 10 Hz and 0.5 s), which near the trace threshold turns into
  // false traces that pull the search around. The same value either way when the lag is not
  // undone.
  bool trace_on_sensor_reading = false;
  // A suspected source (an outfall, a vent a survey charted): with go_to_suspected_source
  // set, the mission's first search (every search, also one after a failed Reacquire,
  // whatever restart_at_last_detection says, with suspected_source_every_search: right for a
  // trusted position, costly for a wrong one) flies straight to suspected_source_m, which
  // must lie in the operation area; that is the first pass. Then it flies legs across the
  // flow through it, from an end suspected_source_cast_m to one side (the roomier one first)
  // to an end as far to the other, each leg a further pass (the young plume is
  // intermittent, so one pass often meets nothing), until it has passed through it
  // suspected_source_passes times. Then the lanes start from it. The point and the legs'
  // ends are kept inside the lanes' area (edge_margin_m inside the operation area): the
  // point is clamped into it, and an end that would leave it is brought in along its leg,
  // which so still crosses the point. With suspected_source_downflow_m the point flown is
  // that far down-flow of suspected_source_m (against the up-flow direction the search starts
  // with: the flow estimate's, or before the first estimate the firmware's fallback, the
  // vehicle's heading): a source's plume begins at it, so legs across the source itself meet only the
  // filaments just released there, and legs a few metres down-flow cross the young plume.
  // Traces on the way are counted but do not divert it;
  // a detection ends the search as always. It is also how the simulator measures what a
  // search that knew the source would cost (README, "What limits it").
  bool go_to_suspected_source = false;
  hal::Vec2 suspected_source_m{0.0, 0.0};  // within kMaxCoordinate_m (geofence.hpp)
  std::uint8_t suspected_source_passes = 3;
  double suspected_source_cast_m = 20.0;
  double suspected_source_downflow_m = 0.0;  // 0: through the point itself
  bool suspected_source_every_search = false;
  static constexpr std::uint8_t kMaxSuspectedSourcePasses = 100;

  // kInvalidArgument for a bad value; whether the suspected source lies in the operation area
  // is FindPlumePlanner::configure's check (it knows the area).
  hal::Status validate() const;
};

class FindPlumePlanner {
 public:
  // kInvalidArgument for bad parameters, an area too small for the margins or one with a
  // corner beyond kMaxCoordinate_m.
  hal::Status configure(const FindPlumeParams& params, Rect operation_area);

  // A new search from `from_m`, lanes across `upflow_rad`; with go_to_suspected_source, the
  // lanes start at the suspected source once the vehicle has flown there.
  void start(hal::Vec2 from_m, double upflow_rad);
  // The waypoint to steer to now (inside the operation area).
  hal::Vec2 current() const;
  // The current waypoint is reached: on to the next.
  void advance();
  // A trace at `trace_m`: narrow the lanes around it and climb up-flow from there (on the
  // way to a suspected source: only counted). A non-finite position changes nothing and is
  // counted (traces_rejected_non_finite()).
  void focus(hal::Vec2 trace_m);
  std::uint32_t legs() const { return legs_; }
  std::uint32_t traces() const { return traces_; }
  std::uint32_t traces_rejected_non_finite() const { return traces_rejected_non_finite_; }
  bool focused() const { return focused_; }
  // This search still has passes through the suspected source to fly (it stays set while
  // another behaviour interrupts the search; the next start() sets it afresh).
  bool approaching_suspected_source() const { return passes_left_ > 0; }
  // Passes through the suspected source this search has still to fly.
  std::uint8_t suspected_source_passes_left() const { return passes_left_; }

 private:
  hal::Vec2 point(double along_m, double across_m) const;
  // Where the current lane ends on that side: the band's edge while focused, else the area's.
  double lane_end(bool max_side) const;
  // Lays the lanes across `upflow_rad` with the first one through `from_m`.
  void lay_lanes(hal::Vec2 from_m, double upflow_rad);
  // The waypoint of the approach: the suspected source, or an end of a leg through it.
  hal::Vec2 approach_point() const;
  // One approach waypoint reached.
  void advance_approach();
  // How far from the suspected source the lanes' area reaches along `direction` (a unit
  // vector).
  double room_along(hal::Vec2 direction) const;
  // The legs' two ends, across the lanes' frame through the suspected source, each up to
  // suspected_source_cast_m out and brought in along its leg at the lanes' area's edge.
  void plan_legs();

  FindPlumeParams params_{};
  Rect area_{};
  hal::Vec2 up_{1.0, 0.0};      // up-flow unit vector
  hal::Vec2 across_{0.0, 1.0};  // up-flow turned +90 deg
  double along_min_ = 0.0, along_max_ = 0.0, across_min_ = 0.0, across_max_ = 0.0;
  double along_ = 0.0;          // the current lane
  double direction_ = 1.0;      // +1 moving up-flow, -1 moving back down-flow
  bool at_far_end_ = false;     // false: heading across; true: stepping to the next lane
  bool to_max_side_ = true;     // which side of the area the current lane runs toward
  bool focused_ = false;        // lanes limited to the band around the newest trace
  bool first_search_ = true;    // no search started since configure()
  hal::Vec2 suspect_{};         // the suspected source, clamped into the lanes' area
  hal::Vec2 first_leg_end_{};       // where odd legs end (the roomier side)
  hal::Vec2 second_leg_end_{};      // where even legs end
  std::uint8_t approach_leg_ = 0;   // 0: to the point; k >= 1: to the k-th leg end
  std::uint8_t passes_left_ = 0;    // passes through it still to fly; 0: no approach
  double focus_centre_ = 0.0;   // the band's centre (across coordinate)
  double focus_half_width_ = 0.0;
  std::uint32_t legs_ = 0;
  std::uint32_t traces_ = 0;
  std::uint32_t traces_rejected_non_finite_ = 0;
};

}  // namespace cpt::guidance
