#pragma once
// A scenario: everything a simulated mission needs except its seed. The built-in default is
// the paper scenario (the design card, section 5): operation area [0,100] x [-50,50] m, source
// (10, 0), home (110, 40), mean flow 1 m/s toward +x, 5 filaments per second, dt 0.01 s,
// T_max 1000 s, a run starting and ending at home.
#include "firmware/app/payload_params.hpp"
#include "host_sim/plume/plume_params.hpp"
#include "host_sim/mission/source_placement.hpp"
#include "host_sim/sim_hal/world.hpp"

namespace cpt::sim {

struct Scenario {
  PlumeParams plume = default_plume();
  // Where each run's source lies: plume.source_m (fixed, the default) or drawn per run.
  SourcePlacement source_placement;
  // Physics step, vehicle and sensor models (its seed is replaced by each run's).
  WorldConfig world = default_world_config();
  // The firmware's parameters for this scenario: its calibrated detector threshold and the
  // strategy parameters tuned in it (see default_firmware()).
  app::PayloadParams firmware = default_firmware();
  // The plume runs alone this long before the vehicle leaves home, so that the mission starts
  // in a developed plume (filaments need ~90 s to cross the 100 m area at 1 m/s).
  double plume_warmup_s = 120.0;
  // A declaration within this distance of the true source is a success.
  double success_radius_m = 5.0;
  // After T_max the vehicle has this long to get home before the run is cut (and aborted).
  double return_limit_s = 600.0;
  // The vehicle counts as home (truth) within this distance of home.
  double home_radius_m = 10.0;

  // Throws std::invalid_argument naming the bad field.
  void validate() const;

  // The scenario the run with this seed flies: this one with plume.source_m set to the run's
  // source (and, with source_placement.tell_firmware, the firmware's suspected source too) and
  // the placement fixed, so calling it again changes nothing.
  Scenario for_run(std::uint64_t run_seed) const;

  static WorldConfig default_world_config();
  // The paper scenario's plume, its source at the survey depth of the firmware's default
  // mission: the paper's plume is two-dimensional, so the vehicle must fly in its plane.
  static PlumeParams default_plume();
  static app::PayloadParams default_firmware();
};

// The true source position of a scenario (of a run's: see Scenario::for_run).
inline hal::Vec2 true_source(const Scenario& s) { return s.plume.source_m; }

}  // namespace cpt::sim
