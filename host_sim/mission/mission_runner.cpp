#include "host_sim/mission/mission_runner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

#include "firmware/config/key_units.hpp"
#include "host_sim/plume/plume_model.hpp"

namespace cpt::sim {
namespace {

using behaviour::Behaviour;
using config::us_to_seconds;

app::PayloadHal payload_hal(const SimHal& h) {
  return {h.clock, h.chemical, h.flow, h.navigation, h.vehicle_command, h.log, h.watchdog};
}

bool terminal(Behaviour b) { return b == Behaviour::kAtHome || b == Behaviour::kAbort; }

// Follows a running mission step by step: distance, hits, LCDPs and the trace.
class MissionObserver {
 public:
  MissionObserver(const World& world, const app::PayloadApp& app, MissionTrace* trace)
      : world_(world), app_(app), trace_(trace), previous_(world.vehicle().truth().position_m) {}

  void after_step(bool control_step) {
    const auto& truth = world_.vehicle().truth();
    distance_m_ += hal::norm(truth.position_m - previous_);
    previous_ = truth.position_m;
    if (!trace_) return;
    const app::Telemetry& t = app_.telemetry();
    if (t.detecting && !was_detecting_) trace_->hits.push_back(t.navigation.position_m);
    was_detecting_ = t.detecting;
    // The LCDPs recorded since the last step, oldest first, from the end of the firmware's
    // ring: once it is full its size stays at its capacity while new ones overwrite the old.
    const auto& queue = app_.lcdps();
    const std::size_t fresh = std::min<std::size_t>(queue.recorded() - lcdps_seen_, queue.size());
    for (std::size_t k = queue.size() - fresh; k < queue.size(); ++k) {
      trace_->lcdps.push_back(queue.at(k).position_m);
    }
    lcdps_seen_ = queue.recorded();
    // From the mission's start: before it (waiting for navigation) there is no mission time.
    if (control_step && t.mission_started) trace_->rows.push_back(row(truth, t));
  }

  double distance_m() const { return distance_m_; }

 private:
  TraceRow row(const VehicleTruth& truth, const app::Telemetry& t) const {
    TraceRow r;
    r.t_s = us_to_seconds(world_.now_us() - t.mission_start_us);
    r.position_m = truth.position_m;
    r.heading_rad = truth.heading_rad;
    r.believed_m = t.navigation.position_m;
    r.behaviour = t.behaviour;
    r.detecting = t.detecting;
    r.concentration = t.concentration;
    r.flow_valid = t.flow.valid;
    r.upflow_rad = t.upflow_rad;
    r.true_flow_mps = world_.environment().flow().velocity_at(truth.position_m.x,
                                                              truth.position_m.y);
    r.command_heading_rad = t.command.heading_rad;
    r.goal_m = t.goal_m;
    r.suspected_source_passes_left = t.suspected_source_passes_left;
    return r;
  }

  const World& world_;
  const app::PayloadApp& app_;
  MissionTrace* trace_;
  hal::Vec2 previous_;
  double distance_m_ = 0.0;
  bool was_detecting_ = false;
  std::uint32_t lcdps_seen_ = 0;  // LCDPs recorded when the trace last took them
};

MissionResult outcome_of(const Scenario& sc, const app::Telemetry& t, const World& world,
                         double distance_m, std::uint64_t seed) {
  MissionResult r;
  r.seed = seed;
  r.true_source_m = true_source(sc);
  r.lcdps = t.lcdps;
  r.distance_m = distance_m;
  // A mission that never started (navigation never valid) never left home: 0.
  r.mission_time_s = t.mission_started ? us_to_seconds(world.now_us() - t.mission_start_us) : 0.0;
  r.home_reached = t.behaviour == Behaviour::kAtHome &&
                   hal::norm(world.vehicle().truth().position_m - sc.firmware.mission.home_m) <=
                       sc.home_radius_m;
  const double t_max = sc.firmware.behaviour.t_max_s;
  r.declared = t.source_declared;
  if (r.declared) {
    r.source_m = t.source_m;
    r.declared_by = t.declared_by;
    r.error_m = hal::norm(t.source_m - true_source(sc));
    r.identification_time_s = us_to_seconds(t.declared_at_us - t.mission_start_us);
  }
  if (t.behaviour == Behaviour::kAbort || !r.home_reached) {
    r.outcome = Outcome::kAborted;
  } else if (r.declared && r.identification_time_s <= t_max) {
    r.outcome = r.error_m <= sc.success_radius_m ? Outcome::kSuccess : Outcome::kDeclaredWrong;
  } else {
    r.outcome = Outcome::kOverTime;
  }
  return r;
}

}  // namespace

MissionResult run_mission(const Scenario& placed, std::uint64_t seed,
                          const MissionOptions& options) {
  placed.validate();
  const Scenario scenario = placed.for_run(seed);
  auto plume = std::make_unique<PlumeModel>(scenario.plume, seed);
  const PlumeModel& plume_view = *plume;
  const double dt = scenario.world.dt_s;
  const auto warmup_steps = static_cast<long>(std::llround(scenario.plume_warmup_s / dt));
  for (long i = 0; i < warmup_steps; ++i) plume->advance(dt);

  WorldConfig config = scenario.world;
  config.seed = seed;
  World world(std::move(plume), config);
  auto app = std::make_unique<app::PayloadApp>(payload_hal(world.hal()));
  if (!hal::ok(app->configure(scenario.firmware))) {
    throw std::invalid_argument("scenario.firmware: the payload application refused it");
  }
  FunctionTick tick([&](std::uint64_t now_us) {
    if (options.run_firmware) {
      options.run_firmware(*app, now_us);
    } else {
      app->run_once(now_us);
    }
  });
  world.set_firmware(&tick);

  MissionObserver observer(world, *app, options.trace);
  // Counted from the run's beginning, in whole microseconds (not the seconds now against a
  // double, which cut some limits a step early and others not).
  const std::uint64_t limit_us = hal::seconds_to_us(scenario.firmware.behaviour.t_max_s) +
                                 hal::seconds_to_us(scenario.return_limit_s);
  // Trace rows are taken right after each run of the control task.
  const auto& control = app->scheduler().task(app::PayloadApp::kControlTask);
  while (!terminal(app->telemetry().behaviour) && world.now_us() < limit_us) {
    world.step();
    observer.after_step(world.now_us() % control.period_us == control.phase_us);
  }
  // A release that found the filament arrays full left a gap in the plume: the run flew
  // another plume than the scenario's, so it has no result (the paper scenario keeps under
  // 500 of its 4096 filaments alive).
  if (const std::uint64_t dropped = plume_view.filaments().dropped_releases(); dropped > 0) {
    throw std::invalid_argument("the plume dropped " + std::to_string(dropped) +
                             " filament releases, its plume.max_filaments (" +
                             std::to_string(scenario.plume.max_filaments) +
                             ") being full: raise plume.max_filaments");
  }
  const MissionResult result =
      outcome_of(scenario, app->telemetry(), world, observer.distance_m(), seed);
  if (options.at_end) options.at_end(plume_view, result);
  return result;
}

}  // namespace cpt::sim
