#pragma once
// One closed-loop mission: the firmware's PayloadApp on the simulated HAL of a World whose
// environment is the filament plume, from home back to home.
#include <cstdint>
#include <functional>

#include "firmware/app/payload_app.hpp"
#include "host_sim/mission/mission_result.hpp"
#include "host_sim/mission/mission_trace.hpp"
#include "host_sim/mission/scenario.hpp"

namespace cpt::sim {

class PlumeModel;

struct MissionOptions {
  MissionTrace* trace = nullptr;  // filled when given
  // Runs the firmware's main loop at each step; the default calls app.run_once(now_us).
  // Tests wrap it, e.g. to count allocations made inside the firmware only.
  std::function<void(app::PayloadApp& app, std::uint64_t now_us)> run_firmware;
  // Called once at the end with the plume as it then is and the result (for the figure).
  std::function<void(const PlumeModel&, const MissionResult&)> at_end;
};

// Runs the scenario with `seed` (which determines the plume, the sensors' noise, everything,
// and the source itself when the scenario's placement draws it: the run flies
// scenario.for_run(seed), and the result says where its source was).
// Throws std::invalid_argument for an invalid scenario, and for a run whose plume dropped a
// filament release (plume.max_filaments was full): that run flew a plume with gaps, not the
// scenario's.
MissionResult run_mission(const Scenario& scenario, std::uint64_t seed,
                          const MissionOptions& options = {});

}  // namespace cpt::sim
