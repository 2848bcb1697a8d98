#include "firmware/app/payload_app.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "firmware/guidance/angles.hpp"
#include "firmware/guidance/current_compensation.hpp"
#include "firmware/sensing/angle.hpp"
#include "firmware/sensing/counter.hpp"
#include "hal/clock.hpp"

namespace cpt::app {
namespace {

using behaviour::Behaviour;

using hal::seconds_to_us;

sensing::ContentCheck check_navigation(const hal::NavigationSample& s) {
  if (!s.valid) return sensing::ContentCheck::kInvalid;
  if (!hal::is_finite(s.position_m) || !std::isfinite(s.heading_rad) ||
      !std::isfinite(s.depth_m)) {
    return sensing::ContentCheck::kNonFinite;
  }
  // A fix beyond the bound on every point of a mission is no position the vehicle can hold,
  // and squared distances from one (SIZ_F's) would overflow.
  if (!guidance::within_reach(s.position_m)) return sensing::ContentCheck::kOutOfRange;
  return sensing::ContentCheck::kOk;
}

// Whether a sensor read gave a sample. Nothing new (kNoData, kWouldBlock) is the normal case of
// a poll; anything else is the device's fault, counted in `errors` (the timeouts and
// freshness checks then see the sensor as silent).
bool read_succeeded(hal::Status s, std::uint32_t& errors) {
  if (hal::ok(s)) return true;
  if (s != hal::Status::kNoData && s != hal::Status::kWouldBlock) {
    sensing::saturating_increment(errors);
  }
  return false;
}

bool is_tracking(Behaviour b) { return b == Behaviour::kTrackIn || b == Behaviour::kTrackOut; }

}  // namespace

PayloadApp::PayloadApp(const PayloadHal& hal) : hal_(hal), scheduler_(kTasks, hal.clock, *this) {
  // The timing only: the table's functions are members, which an AddressSanitizer build of
  // GCC cannot compare with null at compile time (task.hpp); the table names all three.
  static_assert(sched::is_valid_task_timing<PayloadApp>(kTasks));
  static_assert(kTasks[kControlTask].period_us * 5 <= kWatchdogTimeoutMs * 1000ull,
                "the control task kicks the watchdog well within its timeout");
}

hal::Status PayloadApp::configure(const PayloadParams& params) {
  if (!hal::ok(params.validate())) return hal::Status::kInvalidArgument;
  const MissionParams& m = params.mission;
  // Configure copies of the modules and keep them only when every one accepts: a refused set
  // leaves the application exactly as it was (unconfigured, or flying the previous set).
  sensing::ChemicalDetector detector = detector_;
  sensing::FlowEstimator flow = flow_;
  siz::SizF<kLcdpCapacity> siz = siz_;
  siz::NearSourceRule near_source = near_source_;
  guidance::Geofence geofence = geofence_;
  guidance::FindPlumePlanner find_plume = find_plume_;
  guidance::CloverleafPlanner cloverleaf = cloverleaf_;
  guidance::WaypointFollower follower = follower_;
  const hal::Status steps[] = {
      detector.configure(params.detector),
      flow.configure(params.flow),
      siz.configure(params.siz),
      near_source.configure(params.near_source),
      geofence.configure(m.operation_area, m.home_m, m.geofence_margin_m),
      find_plume.configure(params.find_plume, m.operation_area),
      cloverleaf.configure(params.cloverleaf),
      follower.configure(params.waypoint),
  };
  for (const hal::Status s : steps) {
    if (!hal::ok(s)) return hal::Status::kInvalidArgument;
  }
  detector_ = detector;
  flow_ = flow;
  siz_ = siz;
  near_source_ = near_source;
  geofence_ = geofence;
  find_plume_ = find_plume;
  cloverleaf_ = cloverleaf;
  follower_ = follower;
  params_ = params;
  // Enter the search area at its point nearest home, inset like the search lanes.
  entry_point_m_ = guidance::clamp_into(
      guidance::inset(m.operation_area, params.find_plume.edge_margin_m), m.home_m);
  configured_ = true;
  if (m.auto_start) start_requested_ = true;
  arm_watchdog();
  return hal::Status::kOk;
}

void PayloadApp::arm_watchdog() {
  const hal::Status s = hal_.watchdog.arm(kWatchdogTimeoutMs);
  // A board without a watchdog reports kNotReady: nothing to arm, nothing wrong.
  if (hal::ok(s) || s == hal::Status::kNotReady) return;
  sensing::saturating_increment(telemetry_.watchdog_arm_failures);
  log(hal::LogEvent::kFault, static_cast<double>(FaultCode::kWatchdogArm),
      static_cast<double>(s));
}

// The watchdog is kicked by the control task alone, never here: a pass that runs no task (a
// clock that stepped back, which the scheduler refuses to run on) must let it bite. Such a
// stall is logged when it begins (the health task that logs the other faults does not run in
// it), so that a board without a watchdog does not stall unnoticed.
void PayloadApp::run_once(std::uint64_t now_us) {
  if (!configured_) return;
  (void)scheduler_.run_once(now_us);  // a clock fault is the scheduler's count
  const bool behind = scheduler_.clock_behind();
  if (behind && !clock_was_behind_) {
    log(hal::LogEvent::kFault, static_cast<double>(FaultCode::kClockBehind),
        static_cast<double>(scheduler_.clock_faults()));
  }
  clock_was_behind_ = behind;
}

// ---- acquisition --------------------------------------------------------------------------

void PayloadApp::acquire_task(PayloadApp& app, std::uint64_t now_us) {
  app.acquire_navigation(now_us);
  app.acquire_chemistry(now_us);
  app.acquire_flow(now_us);
}

void PayloadApp::acquire_navigation(std::uint64_t now_us) {
  hal::NavigationSample s{};
  if (!read_succeeded(hal_.navigation.latest(s), telemetry_.navigation_device_errors)) return;
  const std::uint64_t max_age = seconds_to_us(params_.mission.navigation_max_age_s);
  if (sensing::accepted(navigation_health_.vet(s.time_us, now_us, max_age, check_navigation(s)))) {
    navigation_ = s;
  }
}

void PayloadApp::acquire_chemistry(std::uint64_t now_us) {
  // Drains the sensor's queue, at most kChemicalReadsPerTick samples: what is left waits in the
  // queue for the next tick, so a burst is delayed, not lost (the queue counts what it drops).
  for (std::size_t i = 0; i < kChemicalReadsPerTick; ++i) {
    hal::ChemicalSample s{};
    if (!read_succeeded(hal_.chemical.read(s), telemetry_.chemical_device_errors)) break;
    // Vetted against the clock read after the sample left the queue: one that arrived while
    // this pass ran is stamped after the pass's time, and, read off the queue, could never be
    // offered again (navigation and DVL samples are, by latest()).
    take_chemical_sample(s, std::max(now_us, hal_.clock.now_us()));
  }
  telemetry_.chemical_overruns = hal_.chemical.overruns();
  telemetry_.chemical_repeats = detector_.health().counters().duplicates;
}

void PayloadApp::take_chemical_sample(const hal::ChemicalSample& s, std::uint64_t now_us) {
  const bool located = navigation_fresh(now_us);
  const sensing::SampleVerdict v =
      located ? detector_.update(s, now_us, navigation_.position_m) : detector_.update(s, now_us);
  // The near-source rule counts consecutive samples: a refused one (invalid, stale, above
  // full scale) breaks its run, as one it cannot locate does below.
  if (!sensing::accepted(v)) {
    near_source_.break_run();
    return;
  }
  if (detector_.newest_is_detection()) pending_detection_ = true;
  // A faint trace (too weak for a detection) focuses the search for the plume.
  const double trace = params_.find_plume.trace_threshold;
  const double trace_value = params_.find_plume.trace_on_sensor_reading
                                 ? detector_.newest_reading()
                                 : detector_.newest_concentration();
  if (machine_.behaviour == Behaviour::kFindPlume && located && trace > 0.0 &&
      trace_value > trace) {
    find_plume_.focus(navigation_.position_m);
  }
  if (!located) {
    detection_peaks_.end_run();
    near_source_.break_run();
    return;
  }
  detection_peaks_.note(detector_.newest_is_detection(),
                        {navigation_.position_m, detector_.newest_concentration(), has_upflow_,
                         upflow_rad_});
  telemetry_.detection_peaks_overwritten = detection_peaks_.overwritten();
  telemetry_.detection_peaks_rejected_non_finite = detection_peaks_.rejected_non_finite();
  check_near_source(now_us);
}

void PayloadApp::check_near_source(std::uint64_t now_us) {
  // Only while searching: the states in which the behaviour machine takes a declaration. A
  // sample outside them is one the rule does not see, so its run starts again.
  if (telemetry_.source_declared ||
      !behaviour::has_transition(machine_.behaviour, behaviour::Event::kSourceDeclared)) {
    near_source_.break_run();
    return;
  }
  // The up-flow direction of the last valid flow estimate (refreshed by the control task);
  // before the first one there is no direction to shift along.
  hal::Vec2 source{};
  const bool declared = near_source_.evaluate(detector_.newest_concentration(),
                                              navigation_.position_m, has_upflow_, upflow_rad_,
                                              source);
  telemetry_.near_source_rejected_non_finite = near_source_.rejected_non_finite();
  if (declared) declare_source(source, DeclaredBy::kNearSource, now_us);
}

void PayloadApp::declare_source(hal::Vec2 source_m, DeclaredBy rule, std::uint64_t now_us) {
  if (telemetry_.source_declared) return;
  // T_max bounds the declaration itself, not only the behaviour machine's steps: with a T_max
  // off the control grid a rule could fire after it, before the step that sees it, and the
  // report would call the source found in time.
  if (!within_t_max(now_us)) {
    sensing::saturating_increment(telemetry_.declarations_after_t_max);
    return;
  }
  telemetry_.source_declared = true;
  telemetry_.source_m = source_m;
  telemetry_.declared_at_us = now_us;
  telemetry_.declared_by = rule;
}

bool PayloadApp::within_t_max(std::uint64_t now_us) const {
  const std::uint64_t start_us = machine_.mission_start_us;
  return now_us >= start_us && now_us - start_us <= seconds_to_us(params_.behaviour.t_max_s);
}

void PayloadApp::acquire_flow(std::uint64_t now_us) {
  hal::DvlSample s{};
  if (!read_succeeded(hal_.flow.latest(s), telemetry_.dvl_device_errors)) return;
  (void)flow_.update(s, now_us);  // every verdict is counted by the estimator's health
}

// ---- control ------------------------------------------------------------------------------

void PayloadApp::control_task(PayloadApp& app, std::uint64_t now_us) {
  const bool nav_ok = app.navigation_fresh(now_us);
  app.check_deadline(now_us);  // before the inputs: its declaration is this step's
  behaviour::BehaviourInputs in;
  in.now_us = now_us;
  in.start_command = app.start_requested_;
  in.navigation_ok = nav_ok;
  in.new_detection = app.pending_detection_;
  in.goal_reached = app.goal_reached_;
  in.reacquire_done = app.machine_.behaviour == Behaviour::kReacquire && app.cloverleaf_.done();
  in.source_declared = app.telemetry_.source_declared;
  app.pending_detection_ = false;
  app.goal_reached_ = false;

  const behaviour::StepResult r = behaviour::step(app.machine_, in, app.params_.behaviour);
  if (r.changed && r.state.behaviour != app.machine_.behaviour) {
    app.log(hal::LogEvent::kBehaviourChange, static_cast<double>(app.machine_.behaviour),
            static_cast<double>(r.state.behaviour), static_cast<double>(r.event));
  }
  if (!is_tracking(app.machine_.behaviour) && is_tracking(r.state.behaviour)) {
    app.tracking_upflow_rad_ = app.last_upflow();  // held while tracking without an estimate
  }
  app.machine_ = r.state;
  if (r.event == behaviour::Event::kStart) {
    app.telemetry_.mission_started = true;
    app.telemetry_.mission_start_us = now_us;
  }
  app.handle_actions(r.actions, now_us);
  app.steer(now_us);
  if (!nav_ok) {
    sensing::saturating_increment(app.telemetry_.control_steps_without_navigation);
  }
  app.hal_.watchdog.kick();
}

double PayloadApp::current_upflow(std::uint64_t now_us) {
  const sensing::FlowEstimate f = flow_.estimate(now_us);
  telemetry_.flow = f;
  if (f.valid) {
    upflow_rad_ = f.upflow_rad;
    has_upflow_ = true;
  }
  return last_upflow();
}

void PayloadApp::handle_actions(std::uint8_t actions, std::uint64_t now_us) {
  if (actions & behaviour::kActionRecordLcdp) record_lcdp(now_us);
  if (actions & behaviour::kActionStartCloverleaf) {
    // Around the last detection if it has a position; an older one's is not where contact was
    // lost (the newest came while navigation was stale).
    const sensing::Detection& d = detector_.last_detection();
    const hal::Vec2 centre = d.has_position ? d.position_m : navigation_.position_m;
    cloverleaf_.start(centre, current_upflow(now_us) + std::numbers::pi);
  }
  if (actions & behaviour::kActionStartFindPlume) start_find_plume(now_us);
  if (actions & behaviour::kActionReportSource) {
    log(hal::LogEvent::kSourceDeclared, telemetry_.source_m.x, telemetry_.source_m.y,
        static_cast<double>(telemetry_.declared_by), static_cast<double>(lcdps_.size()));
  }
}

void PayloadApp::start_find_plume(std::uint64_t now_us) {
  const double upflow = current_upflow(now_us);
  const guidance::FindPlumeParams& fp = params_.find_plume;
  const sensing::Detection& hit = detector_.last_located_detection();
  // Only a search after lost contact has a last detection: the first one starts here.
  const hal::Vec2 from = hit.has_position && fp.restart_at_last_detection
                             ? hit.position_m - fp.restart_downflow_m * guidance::unit(upflow)
                             : navigation_.position_m;
  find_plume_.start(from, upflow);
}

void PayloadApp::record_lcdp(std::uint64_t now_us) {
  // The last detection, which has a position when navigation was fresh: an older detection's
  // place is not where the contact was lost (the newest came while navigation was stale).
  const sensing::Detection& d = detector_.last_detection();
  if (!d.has_position) {
    sensing::saturating_increment(telemetry_.lcdps_without_position);
    return;
  }
  const double upflow = current_upflow(now_us);
  const siz::PushResult pushed = lcdps_.push(d.position_m, d.time_us, upflow);
  if (pushed == siz::PushResult::kRejectedNonFinite) return;  // counted by the queue
  telemetry_.lcdps = lcdps_.recorded();
  telemetry_.lcdps_overwritten = lcdps_.overwritten();
  log(hal::LogEvent::kLcdp, d.position_m.x, d.position_m.y, upflow,
      static_cast<double>(lcdps_.recorded()));

  const siz::SizResult result = siz_.evaluate(lcdps_, siz_flow_dir(upflow));
  telemetry_.last_siz = result;
  if (!result.declared || telemetry_.source_declared) return;
  hal::Vec2 source = result.source_m;
  const siz::SizParams& sp = params_.siz;
  if (sp.anchor_radius_m > 0.0) {
    telemetry_.siz_anchored =
        siz::anchor_to_peak(detection_peaks_, sp.anchor_radius_m, sp.anchor_shift_m, source);
  }
  declare_source(source, DeclaredBy::kSizF, now_us);
}

double PayloadApp::siz_flow_dir(double upflow_rad) const {
  // Directions that cancel out give no mean axis; the current up-flow direction ranks then.
  double frame_upflow = upflow_rad;
  if (params_.siz.mean_flow_frame) {
    double mean = 0.0;
    if (hal::ok(lcdps_.mean_upflow_rad(mean))) frame_upflow = mean;
  }
  return frame_upflow - std::numbers::pi;
}

void PayloadApp::check_deadline(std::uint64_t now_us) {
  const siz::DeadlineParams& d = params_.deadline;
  // Only while searching: the states in which the behaviour machine takes a declaration
  // (never before the start, in transit or on the way home).
  if (!d.enabled() || telemetry_.source_declared ||
      !behaviour::has_transition(machine_.behaviour, behaviour::Event::kSourceDeclared)) {
    return;
  }
  // validate() keeps lead_s < t_max_s, so the difference is positive. The machine's own
  // start time, the one T_max is counted from. Due from T_max - lead_s, and at the last
  // control step within T_max at the latest: with a T_max off the control grid and a lead
  // shorter than the step, no step would fall between the two.
  const std::uint64_t due_us = seconds_to_us(params_.behaviour.t_max_s - d.lead_s);
  const std::uint64_t start_us = machine_.mission_start_us;
  if (now_us < start_us) return;
  const bool last_step = !within_t_max(now_us + kTasks[kControlTask].period_us);
  if (now_us - start_us < due_us && !last_step) return;
  // The LCDPs' own direction: the last valid estimate, not refreshed (steer() does that).
  const siz::DeadlineEstimate e =
      siz::deadline_estimate(d, siz_, lcdps_, detection_peaks_, siz_flow_dir(last_upflow()));
  if (e.basis == siz::DeadlineBasis::kNone) {
    telemetry_.deadline_basis = e.basis;
    return;
  }
  declare_source(e.source_m, DeclaredBy::kDeadline, now_us);
  // What the declaration stood on, only once it is made (declare_source refuses one after
  // T_max).
  if (telemetry_.source_declared && telemetry_.declared_by == DeclaredBy::kDeadline) {
    telemetry_.deadline_basis = e.basis;
    telemetry_.siz_anchored = e.anchored;
  }
}

hal::Vec2 PayloadApp::goal_for_behaviour(hal::Vec2 p, bool& waypoint_goal) const {
  waypoint_goal = true;
  switch (machine_.behaviour) {
    case Behaviour::kTransit: return entry_point_m_;
    case Behaviour::kFindPlume: return find_plume_.current();
    case Behaviour::kReacquire: {
      hal::Vec2 w{};
      return hal::ok(cloverleaf_.current(w)) ? w : p;
    }
    case Behaviour::kDeclareSource:
    case Behaviour::kReturnHome:
    case Behaviour::kAtHome: return params_.mission.home_m;
    case Behaviour::kTrackIn:
    case Behaviour::kTrackOut: {
      waypoint_goal = false;
      const double offset = machine_.behaviour == Behaviour::kTrackIn
                                ? params_.behaviour.beta_rad
                                : params_.behaviour.cast_rad;
      const double heading = tracking_upflow() + machine_.side * offset;
      return p + params_.mission.lookahead_m * guidance::unit(heading);
    }
    case Behaviour::kIdle:
    case Behaviour::kAbort: break;
  }
  waypoint_goal = false;
  return p;
}

void PayloadApp::steer(std::uint64_t now_us) {
  const Behaviour b = machine_.behaviour;
  (void)current_upflow(now_us);
  // Counted here, once a control step: the step's other reads of the estimate (an LCDP, a
  // cloverleaf, a search starting) are not more steps without it.
  if (!telemetry_.flow.valid) sensing::saturating_increment(telemetry_.control_steps_without_flow);
  hal::VehicleCommand cmd{};
  cmd.time_us = now_us;
  cmd.heading_rad = navigation_.heading_rad;
  cmd.depth_m = params_.mission.depth_m;
  const bool nav_ok = navigation_fresh(now_us);
  if (b == Behaviour::kIdle || b == Behaviour::kAtHome || b == Behaviour::kAbort || !nav_ok) {
    // Stopped, or no idea where we are: no speed. Abort also surfaces.
    cmd.speed_mps = 0.0;
    if (b == Behaviour::kAbort) cmd.depth_m = 0.0;
    if (!nav_ok && b != Behaviour::kAbort && b != Behaviour::kIdle && b != Behaviour::kAtHome) {
      cmd = telemetry_.command;  // hold the last set-point until navigation returns or aborts
      cmd.time_us = now_us;
    }
    send_command(cmd);
    return;
  }

  const hal::Vec2 p = navigation_.position_m;
  bool waypoint_goal = false;
  hal::Vec2 goal = geofence_.clamp(goal_for_behaviour(p, waypoint_goal));
  follower_.set_goal(goal);
  bool reached = false;
  double heading = follower_.heading(p, reached);
  if (b == Behaviour::kReturnHome) {
    // Home counts only inside its own radius; a wide pass turns back for another approach.
    reached = hal::norm(goal - p) <= params_.mission.home_arrival_radius_m;
  }
  if (waypoint_goal && reached) {
    if (b == Behaviour::kFindPlume || b == Behaviour::kReacquire) {
      if (b == Behaviour::kFindPlume) find_plume_.advance();
      if (b == Behaviour::kReacquire) cloverleaf_.advance();
      goal = geofence_.clamp(goal_for_behaviour(p, waypoint_goal));
      follower_.set_goal(goal);
      heading = follower_.heading(p, reached);
    } else {
      goal_reached_ = true;  // Transit and ReturnHome: an event for the next step
    }
  }
  telemetry_.goal_m = goal;
  telemetry_.geofence_clamps = geofence_.clamps();
  // Steer so that the track over ground, not the bow, points at the goal. With the window's
  // mean current whatever the estimate's status: a current too slow or too variable to give a
  // direction (kTooSlow, kCancelled) still sets the vehicle off its track by that mean, which
  // is then small; a window emptied of samples gives zero, no crab.
  if (has_upflow_) {
    heading = guidance::crab_heading(heading, telemetry_.flow.mean_flow_mps,
                                     params_.mission.cruise_speed_mps);
  }
  cmd.heading_rad = sensing::normalize_angle_rad(heading);
  cmd.speed_mps = params_.mission.cruise_speed_mps;
  send_command(cmd);
}

void PayloadApp::send_command(const hal::VehicleCommand& command) {
  if (!hal::ok(hal_.commands.send(command))) {
    sensing::saturating_increment(telemetry_.commands_rejected);
  }
  telemetry_.command = command;
  telemetry_.behaviour = machine_.behaviour;
  telemetry_.suspected_source_passes_left =
      machine_.behaviour == Behaviour::kFindPlume ? find_plume_.suspected_source_passes_left()
                                                  : std::uint8_t{0};
  telemetry_.over_time = machine_.over_time;
  telemetry_.navigation_ok = navigation_fresh(command.time_us);
  telemetry_.navigation = navigation_;
  telemetry_.detecting = detector_.detecting(command.time_us);
  telemetry_.concentration = detector_.newest_concentration();
  telemetry_.upflow_rad = is_tracking(machine_.behaviour) ? tracking_upflow() : last_upflow();
}

// ---- health -------------------------------------------------------------------------------

void PayloadApp::health_task(PayloadApp& app, std::uint64_t) {
  app.log(hal::LogEvent::kCounterSnapshot, app.telemetry_.lcdps,
          app.detector_.health().counters().rejected(),
          app.flow_.health().counters().rejected(),
          app.navigation_health_.counters().rejected());
  app.log_grown_fault_counters();
}

void PayloadApp::log_grown_fault_counters() {
  const Telemetry& t = telemetry_;
  const std::array<std::pair<FaultCode, std::uint32_t>, kFaultCounters> now{{
      {FaultCode::kChemicalOverruns, t.chemical_overruns},
      {FaultCode::kChemicalRepeats, t.chemical_repeats},
      {FaultCode::kChemicalDeviceErrors, t.chemical_device_errors},
      {FaultCode::kDvlDeviceErrors, t.dvl_device_errors},
      {FaultCode::kNavigationDeviceErrors, t.navigation_device_errors},
  }};
  for (std::size_t i = 0; i < kFaultCounters; ++i) {
    if (now[i].second == logged_fault_counts_[i]) continue;
    logged_fault_counts_[i] = now[i].second;
    log(hal::LogEvent::kFault, static_cast<double>(now[i].first),
        static_cast<double>(now[i].second));
  }
}

void PayloadApp::log(hal::LogEvent event, double a, double b, double c, double d) {
  hal::LogRecord r;
  r.time_us = hal_.clock.now_us();
  r.event = event;
  r.values = {a, b, c, d};
  if (!hal::ok(hal_.log.write(r))) {
    sensing::saturating_increment(telemetry_.log_records_dropped);
  }
}

}  // namespace cpt::app
