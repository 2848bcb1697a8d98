#pragma once
// The payload application: sensing, the behaviour state machine, SIZ_F, guidance, telemetry
// and health wired into three scheduler tasks. It talks to the world through the HAL only, so
// the same object runs on the board and in the simulator's lock-step world.
//
//   task      period  phase  what
//   acquire    20 ms   0 ms  read navigation and DVL, drain the chemical sensor's queue; vet
//                            every sample
//   control   100 ms  10 ms  step the behaviours, record LCDPs + SIZ_F, guidance, command
//   health   1000 ms  50 ms  counter snapshot to the mission log
//
// No heap: every member has a fixed size; sizeof(PayloadApp) is the application's RAM.
#include <array>
#include <cstdint>

#include "firmware/app/declared_by.hpp"
#include "firmware/app/fault_code.hpp"
#include "firmware/app/payload_params.hpp"
#include "firmware/behaviour/behaviour_machine.hpp"
#include "firmware/guidance/cloverleaf_planner.hpp"
#include "firmware/guidance/find_plume_planner.hpp"
#include "firmware/guidance/geofence.hpp"
#include "firmware/guidance/waypoint_follower.hpp"
#include "firmware/scheduler/scheduler.hpp"
#include "firmware/sensing/chemical_detector.hpp"
#include "firmware/sensing/flow_estimator.hpp"
#include "firmware/sensing/sensor_health.hpp"
#include "firmware/siz/deadline_rule.hpp"
#include "firmware/siz/detection_peaks.hpp"
#include "firmware/siz/lcdp_queue.hpp"
#include "firmware/siz/siz_f.hpp"
#include "hal/chemical_sensor.hpp"
#include "hal/clock.hpp"
#include "hal/flow_sensor.hpp"
#include "hal/mission_log.hpp"
#include "hal/navigation_source.hpp"
#include "hal/vehicle_command_sink.hpp"
#include "hal/watchdog.hpp"

namespace cpt::app {

struct PayloadHal {
  hal::Clock& clock;
  hal::ChemicalSensor& chemical;
  hal::FlowSensor& flow;
  hal::NavigationSource& navigation;
  hal::VehicleCommandSink& commands;
  hal::MissionLog& log;
  hal::Watchdog& watchdog;
};

// What the application publishes about itself (over CAN on a board, to the trace in the sim).
struct Telemetry {
  behaviour::Behaviour behaviour = behaviour::Behaviour::kIdle;
  bool mission_started = false;
  std::uint64_t mission_start_us = 0;
  bool over_time = false;
  // belief about the vehicle and the water
  bool navigation_ok = false;  // a navigation sample no older than mission.navigation_max_age_s
  hal::NavigationSample navigation{};
  bool detecting = false;  // the newest chemical sample, still fresh, is a detection
  // The newest accepted concentration, with the sensor's lag undone when
  // detector.response_time_s > 0 (what the thresholds saw).
  double concentration = 0.0;
  sensing::FlowEstimate flow{};
  double upflow_rad = 0.0;  // the one guidance uses: the last valid estimate, before the
                            // first one the vehicle's heading
  // what the application asks for
  hal::VehicleCommand command{};
  hal::Vec2 goal_m{};
  // Find-Plume's passes through the suspected source still to fly
  // (FindPlumeParams::go_to_suspected_source); 0 in every other behaviour and once the
  // search flies its lanes.
  std::uint8_t suspected_source_passes_left = 0;
  // source identification
  std::uint32_t lcdps = 0;
  siz::SizResult last_siz{};
  bool source_declared = false;
  hal::Vec2 source_m{};
  std::uint64_t declared_at_us = 0;
  DeclaredBy declared_by = DeclaredBy::kNone;
  bool siz_anchored = false;  // SIZ_F's point (or the deadline rule's) was moved to a detection
                              // peak (anchor_radius_m)
  siz::DeadlineBasis deadline_basis = siz::DeadlineBasis::kNone;  // what the deadline rule used
  std::uint32_t near_source_rejected_non_finite = 0;  // samples the rule could not place
  // Declarations a rule made after T_max, refused: the behaviour machine sees T_max only at
  // its control steps, so with a T_max off their 0.1 s grid a rule could fire in between.
  std::uint32_t declarations_after_t_max = 0;
  // counted troubles
  std::uint32_t chemical_overruns = 0;  // samples the sensor's queue had no room for (its count)
  // Samples off the queue stamped with the time of the one before: not another sample (one
  // sensor takes two at different times), so dropped as the same one delivered twice.
  // Counted here because, unlike a latest() stream's repeats, each is a read the queue gave.
  std::uint32_t chemical_repeats = 0;
  // Sensor reads that failed (the device's error: not "nothing new"), per sensor.
  std::uint32_t navigation_device_errors = 0;
  std::uint32_t chemical_device_errors = 0;
  std::uint32_t dvl_device_errors = 0;
  std::uint32_t watchdog_arm_failures = 0;  // logged as FaultCode::kWatchdogArm
  std::uint32_t commands_rejected = 0;
  std::uint32_t log_records_dropped = 0;
  std::uint32_t lcdps_without_position = 0;  // not recorded: the last detection had no position
  std::uint32_t lcdps_overwritten = 0;
  std::uint32_t detection_peaks_overwritten = 0;
  std::uint32_t detection_peaks_rejected_non_finite = 0;
  std::uint32_t control_steps_without_flow = 0;
  std::uint32_t control_steps_without_navigation = 0;
  std::uint32_t geofence_clamps = 0;
};

class PayloadApp {
 public:
  static constexpr std::size_t kLcdpCapacity = kLcdpQueueCapacity;  // payload_params.hpp
  static constexpr std::size_t kDetectionPeakCapacity = 64;
  // The most chemical samples one acquire tick takes off the sensor's queue: 20 per 20 ms keeps
  // up with a sensor up to 1000 Hz (the simulator's highest rate) and bounds the tick's work.
  static constexpr std::size_t kChemicalReadsPerTick = 20;
  static constexpr std::size_t kTaskCount = 3;
  // Ten control periods: a control task that stops running (a stuck task, a clock that
  // stepped back) resets the board within a second.
  static constexpr std::uint32_t kWatchdogTimeoutMs = 1000;
  static constexpr std::size_t kControlTask = 1;  // index in kTasks, for tracing

  explicit PayloadApp(const PayloadHal& hal);

  // Validates and applies every parameter; kInvalidArgument leaves the application as it was:
  // unconfigured (running nothing) before the first accepted set, flying the previous one
  // after it. Arms the watchdog, which the control task then kicks.
  hal::Status configure(const PayloadParams& params);
  bool configured() const { return configured_; }

  // The start command (from the vehicle computer on a board; at once with auto_start).
  void start_mission() { start_requested_ = true; }

  // One pass of the main loop at the HAL clock's now_us.
  void run_once(std::uint64_t now_us);

  const Telemetry& telemetry() const { return telemetry_; }
  const siz::LcdpQueue<kLcdpCapacity>& lcdps() const { return lcdps_; }
  const sched::Scheduler<PayloadApp, kTaskCount>& scheduler() const { return scheduler_; }
  const siz::DetectionPeaks<kDetectionPeakCapacity>& detection_peaks() const {
    return detection_peaks_;
  }
  const sensing::ChemicalDetector& detector() const { return detector_; }
  const sensing::FlowEstimator& flow_estimator() const { return flow_; }
  const sensing::SensorHealth& navigation_health() const { return navigation_health_; }

 private:
  static void acquire_task(PayloadApp& app, std::uint64_t now_us);
  static void control_task(PayloadApp& app, std::uint64_t now_us);
  static void health_task(PayloadApp& app, std::uint64_t now_us);

  void arm_watchdog();
  // A kFault record for each sensor fault counter that grew since the last one logged, so
  // that the mission log, the board's only record, has them too.
  void log_grown_fault_counters();
  void acquire_navigation(std::uint64_t now_us);
  void acquire_chemistry(std::uint64_t now_us);
  // One sample off the sensor's queue: vetted, thresholded, the trace focus, the detection
  // peaks and the near-source rule.
  void take_chemical_sample(const hal::ChemicalSample& s, std::uint64_t now_us);
  void acquire_flow(std::uint64_t now_us);
  void handle_actions(std::uint8_t actions, std::uint64_t now_us);
  // Find-Plume from where the vehicle is, or (after lost contact, if so configured) from
  // below the last detection.
  void start_find_plume(std::uint64_t now_us);
  void record_lcdp(std::uint64_t now_us);
  // A sample strong enough for the near-source rule (siz::NearSourceRule) declares the source
  // upflow_shift_m up-flow of where it was taken; only while searching.
  void check_near_source(std::uint64_t now_us);
  // lead_s before T_max with no source declared, the deadline rule's estimate
  // (siz/deadline_rule.hpp); only while searching.
  void check_deadline(std::uint64_t now_us);
  // The direction SIZ_F ranks the LCDPs in (SizParams::mean_flow_frame), from the current
  // up-flow direction.
  double siz_flow_dir(double upflow_rad) const;
  // The first declaration stands; later ones (SIZ_F after the rule, say) change nothing.
  void declare_source(hal::Vec2 source_m, DeclaredBy rule, std::uint64_t now_us);
  // Whether `now_us` is at most T_max after the mission's start.
  bool within_t_max(std::uint64_t now_us) const;
  void steer(std::uint64_t now_us);
  hal::Vec2 goal_for_behaviour(hal::Vec2 position_m, bool& waypoint_goal) const;
  void send_command(const hal::VehicleCommand& command);
  void log(hal::LogEvent event, double a, double b = 0.0, double c = 0.0, double d = 0.0);
  double current_upflow(std::uint64_t now_us);
  // The last valid up-flow direction; never a valid flow yet: the vehicle's heading (assume it
  // points up-flow, as it keeps its heading).
  double last_upflow() const { return has_upflow_ ? upflow_rad_ : navigation_.heading_rad; }
  // Whether the last accepted navigation sample is no older than mission.navigation_max_age_s.
  bool navigation_fresh(std::uint64_t now_us) const {
    return navigation_health_.is_fresh(
        now_us, hal::seconds_to_us(params_.mission.navigation_max_age_s));
  }
  // Track-In and Track-Out's up-flow: the last valid estimate, or, before the first one, the
  // fallback as it was when tracking began. The heading it steers to changes the heading, so
  // a fallback read afresh every step would chase itself round in circles.
  double tracking_upflow() const { return has_upflow_ ? upflow_rad_ : tracking_upflow_rad_; }

  static constexpr std::array<sched::TaskSpec<PayloadApp>, kTaskCount> kTasks{{
      {"acquire", 20'000, 2'000, 0, &PayloadApp::acquire_task},
      {"control", 100'000, 5'000, 10'000, &PayloadApp::control_task},
      {"health", 1'000'000, 2'000, 50'000, &PayloadApp::health_task},
  }};
  // (Checked by static_assert in the constructor, where the class is complete.)

  PayloadHal hal_;
  PayloadParams params_{};
  bool configured_ = false;
  bool start_requested_ = false;

  sensing::ChemicalDetector detector_;
  sensing::FlowEstimator flow_;
  sensing::SensorHealth navigation_health_;
  hal::NavigationSample navigation_{};
  bool pending_detection_ = false;  // a detection since the last control step

  behaviour::MachineState machine_{};
  siz::LcdpQueue<kLcdpCapacity> lcdps_;
  siz::SizF<kLcdpCapacity> siz_;
  siz::NearSourceRule near_source_;
  siz::DetectionPeaks<kDetectionPeakCapacity> detection_peaks_;

  guidance::Geofence geofence_;
  guidance::FindPlumePlanner find_plume_;
  guidance::CloverleafPlanner cloverleaf_;
  guidance::WaypointFollower follower_;
  hal::Vec2 entry_point_m_{};
  bool goal_reached_ = false;
  bool has_upflow_ = false;
  double upflow_rad_ = 0.0;
  double tracking_upflow_rad_ = 0.0;  // last_upflow() on entering Track-In from outside it

  Telemetry telemetry_{};
  static constexpr std::size_t kFaultCounters = 5;
  std::array<std::uint32_t, kFaultCounters> logged_fault_counts_{};
  bool clock_was_behind_ = false;  // the last pass was refused: its stall is logged
  sched::Scheduler<PayloadApp, kTaskCount> scheduler_;
};

}  // namespace cpt::app
