#pragma once
// Every parameter of the payload application in one struct: the mission's geometry and each
// module's own parameter struct. validate() checks each part and how they fit together.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "firmware/behaviour/behaviour_params.hpp"
#include "firmware/guidance/cloverleaf_planner.hpp"
#include "firmware/guidance/find_plume_planner.hpp"
#include "firmware/guidance/geofence.hpp"
#include "firmware/guidance/waypoint_follower.hpp"
#include "firmware/sensing/chemical_detector_params.hpp"
#include "firmware/sensing/flow_estimator_params.hpp"
#include "firmware/siz/deadline_rule.hpp"
#include "firmware/siz/near_source_rule.hpp"
#include "firmware/siz/siz_params.hpp"
#include "hal/status.hpp"
#include "hal/vec2.hpp"

namespace cpt::app {

// The capacity of the payload application's LCDP queue, which is also SIZ_F's
// (PayloadApp::kLcdpCapacity is this constant). It is here, not in the application, so that
// PayloadParams::validate() knows what SizF::configure() will refuse: SIZ_F cannot wait for
// more LCDPs than the queue holds.
inline constexpr std::size_t kLcdpQueueCapacity = 128;

struct MissionParams {
  // The paper scenario: operation area [0,100] x [-50,50] m, home (110, 40) outside it. Every
  // coordinate within guidance::kMaxCoordinate_m of the origin.
  guidance::Rect operation_area{{0.0, -50.0}, {100.0, 50.0}};
  hal::Vec2 home_m{110.0, 40.0};
  double geofence_margin_m = 5.0;   // the fence is the area enlarged to contain home, + this
  double cruise_speed_mps = 2.0;    // through the water
  double depth_m = 2.0;             // the survey depth (positive down)
  double lookahead_m = 20.0;        // heading-only behaviours steer at a point this far ahead
  double navigation_max_age_s = 1.0;  // a navigation sample older than this is not used
  // ReturnHome ends only this close to home. The waypoint follower's passing rule (accept a
  // goal once the vehicle recedes from within passing_radius_m) suits search waypoints, but
  // home is where the vehicle is recovered: passing it at 11 m is not arriving.
  double home_arrival_radius_m = 6.0;
  bool auto_start = true;           // start at the first tick (the simulator; a board waits)

  hal::Status validate() const {
    const bool finite = hal::is_finite(operation_area.min_m) &&
                        hal::is_finite(operation_area.max_m) && hal::is_finite(home_m) &&
                        std::isfinite(geofence_margin_m) && std::isfinite(cruise_speed_mps) &&
                        std::isfinite(depth_m) && std::isfinite(lookahead_m) &&
                        std::isfinite(navigation_max_age_s) && std::isfinite(home_arrival_radius_m);
    if (!finite) return hal::Status::kInvalidArgument;
    if (!guidance::within_reach(operation_area.min_m) ||
        !guidance::within_reach(operation_area.max_m) || !guidance::within_reach(home_m)) {
      return hal::Status::kInvalidArgument;
    }
    if (operation_area.min_m.x >= operation_area.max_m.x ||
        operation_area.min_m.y >= operation_area.max_m.y) {
      return hal::Status::kInvalidArgument;
    }
    if (geofence_margin_m < 0.0 || cruise_speed_mps <= 0.0 || cruise_speed_mps > 5.0 ||
        depth_m < 0.0 || depth_m > 1000.0 || lookahead_m <= 0.0 || navigation_max_age_s <= 0.0 ||
        navigation_max_age_s > 60.0 || home_arrival_radius_m <= 0.0) {
      return hal::Status::kInvalidArgument;
    }
    return hal::Status::kOk;
  }
};

struct PayloadParams {
  MissionParams mission;
  sensing::ChemicalDetectorParams detector;
  sensing::FlowEstimatorParams flow;
  behaviour::BehaviourParams behaviour;
  siz::SizParams siz;
  siz::NearSourceParams near_source;
  siz::DeadlineParams deadline;
  guidance::CloverleafParams cloverleaf;
  guidance::FindPlumeParams find_plume;
  guidance::WaypointParams waypoint;

  hal::Status validate() const {
    const hal::Status parts[] = {mission.validate(),   detector.validate(),
                                 flow.validate(),      behaviour.validate(),
                                 siz.validate(),       near_source.validate(),
                                 deadline.validate(),  cloverleaf.validate(),
                                 find_plume.validate(), waypoint.validate()};
    for (const hal::Status s : parts) {
      if (!hal::ok(s)) return s;
    }
    if (!siz_fits_queue() || !search_fits_area() || !trace_threshold_fits() ||
        !near_source_threshold_fits() || !near_source_within_full_scale() ||
        !deadline_fits() || !deadline_within_full_scale() || !suspected_source_fits() ||
        !suspected_source_cast_fits()) {
      return hal::Status::kInvalidArgument;
    }
    return hal::Status::kOk;
  }

  // What the modules' configure() checks beyond their own parameters, checked here too, so
  // that a set validate() accepts is one every module accepts.
  // SIZ_F waits for n_ini LCDPs: a queue that holds fewer would never give it enough
  // (SizF::configure).
  bool siz_fits_queue() const { return siz.n_ini <= kLcdpQueueCapacity; }
  // Find-Plume's lanes lie edge_margin_m inside the operation area: something must be left
  // between the margins, across and along (FindPlumePlanner::configure).
  bool search_fits_area() const {
    const guidance::Rect& a = mission.operation_area;
    const double margin2 = 2.0 * find_plume.edge_margin_m;
    return margin2 < a.max_m.x - a.min_m.x && margin2 < a.max_m.y - a.min_m.y;
  }

  // The thresholds that must fit around the detector's (validate() and the params-file reader
  // both check them, the reader naming the key).
  // A trace is fainter than a detection: at or above the detector's threshold every trace
  // would already be a detection. 0 turns the trace focus off.
  bool trace_threshold_fits() const {
    return !(find_plume.trace_threshold > 0.0) || find_plume.trace_threshold < detector.threshold;
  }
  // A near-source sample is stronger than a detection: at or below the detector's threshold
  // the rule would declare on the first detection, wherever it came. 0 turns the rule off.
  bool near_source_threshold_fits() const {
    return !near_source.enabled() || near_source.concentration > detector.threshold;
  }
  // The detector refuses a reading above its full scale, so a rule that waits for a reading
  // strictly above full_scale or at it would never fire: a switched-on rule that is silently
  // off. (The detector's own threshold is held below full_scale by full_scale_fits().)
  bool near_source_within_full_scale() const {
    return !near_source.enabled() || near_source.concentration < detector.full_scale;
  }
  bool deadline_within_full_scale() const {
    return !deadline.enabled() || deadline.min_concentration < detector.full_scale;
  }
  // The deadline rule declares lead_s before T_max, so within the mission: a lead of T_max or
  // more would declare at the start.
  bool deadline_fits() const { return deadline.lead_s < behaviour.t_max_s; }
  // A search sent to a suspected source must stay in the area it was cleared to work in.
  bool suspected_source_fits() const {
    return !find_plume.go_to_suspected_source ||
           guidance::contains(mission.operation_area, find_plume.suspected_source_m);
  }
  // A leg's end nearer than the passing radius would count as reached while the vehicle is
  // still turning away from the point, so a pass would be counted without crossing it.
  bool suspected_source_cast_fits() const {
    return !find_plume.go_to_suspected_source ||
           find_plume.suspected_source_cast_m >= waypoint.passing_radius_m;
  }
};

}  // namespace cpt::app
