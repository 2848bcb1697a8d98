#include "host_sim/mission/scenario.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace cpt::sim {
namespace {

void require(bool ok, const std::string& field, const std::string& what) {
  if (!ok) throw std::invalid_argument("scenario." + field + ": " + what);
}

}  // namespace

WorldConfig Scenario::default_world_config() {
  WorldConfig w;
  w.dt_s = 0.01;
  // Start at home, pointing at the operation area, at rest.
  const app::MissionParams mission{};
  w.initial_pose.position_m = mission.home_m;
  w.initial_pose.heading_rad = std::numbers::pi;
  w.initial_pose.depth_m = mission.depth_m;
  w.initial_pose.surge_mps = 0.0;
  // The firmware logs a few records per second: 20 000 hold 4000 s of a mission.
  w.mission_log_records = 20'000;
  return w;
}

PlumeParams Scenario::default_plume() {
  PlumeParams p = paper_scenario();
  p.source_depth_m = app::MissionParams{}.depth_m;
  return p;
}

app::PayloadParams Scenario::default_firmware() {
  app::PayloadParams f;
  // Detector threshold, calibrated to the filament model (the firmware's 100 is a placeholder
  // "of the right kind"). A filament's peak is Q/((2 pi)^1.5 R^3), R^2 = 0.001 + 0.001 t m^2;
  // the fluorometer's 0.5 s lag, crossing it at ~2.5 m/s relative to the water, sees about
  // Q/(2 pi R^2 v tau) ~ 1e8/R^2: ~2e10 at 5 s of age, ~4e9 at 30 s, ~1.5e9 at 90 s. At 6e9
  // only the young plume (its first ~20-30 m) is a detection: the LCDPs, and so SIZ_F's
  // clusters, form near the source instead of at bends of the old plume 50-90 m down-flow.
  f.detector.threshold = 6.0e9;
  // The vehicle's top speed (REMUS 100: 2.5 m/s). Against the 1-1.7 m/s current it makes
  // 0.8-1.5 m/s over ground up-flow instead of 0.3-1.0 m/s: the approach is what takes time.
  f.mission.cruise_speed_mps = 2.5;
  // The vehicle turns at ~0.2 rad/s: after 1 s of Track-In it has not even come round to the
  // up-flow heading. 4 s of Track-In, and lambda = 10 s so that the Track-Out counter-turn
  // (45 deg off up-flow) can re-cross the plume before the contact counts as lost.
  f.behaviour.track_in_s = 4.0;
  f.behaviour.lambda_s = 10.0;
  // Track-In straight up-flow (beta = 0) and a 45 deg cast: with a 12.5 m turning radius, a
  // wide offset carries the vehicle out of the narrow young plume before it can turn back.
  f.behaviour.beta_rad = 0.0;
  f.behaviour.cast_rad = 45.0 * std::numbers::pi / 180.0;
  // Shorter leaves (still longer than the 12.5 m turning radius at 2.5 m/s): in the current,
  // the ground track of each end turn is far wider than the leaf already, and 20 m leaves
  // made one Reacquire take 2-4 minutes.
  f.cloverleaf.leaf_length_m = 14.0;
  f.cloverleaf.turning_radius_m = 12.5;
  // Three leaves, the two up-flow diagonals first and the down-flow leaf last: a vehicle that
  // lost the thin young plume to one side re-crosses it on a diagonal before the current has
  // carried it down-flow (400 runs of campaign seed 3, with the trace focus below and before
  // the wind solver's hybrid differencing: 59 % success against 48 % with four leaves,
  // down-flow first).
  f.cloverleaf.leaves = 3;
  f.cloverleaf.first_leaf = 1;
  // Lanes closer than the ~25 m of detectable young plume, so one lane crosses it.
  f.find_plume.lane_spacing_m = 25.0;
  // Lanes end one turning radius inside the area, so the U-turn to the next lane stays inside
  // it: filaments that leave the area are gone, and with 5 m the turns (widened by the
  // current) spent 10-18 % of the search outside, where there is nothing to find. 400 runs of
  // campaign seed 3: 74.8 % success against 50.5 % with 5 m; the source moved to (10, 30),
  // (40, -25), (75, 0) and (10, -42) did as well or better (200 runs each). Wider margins
  // help the built-in source further but lose sources near an edge (16 % at (10, -42) with
  // 22 m): they would only encode where this scenario's source is.
  f.find_plume.edge_margin_m = 12.5;
  // The old plume far down-flow (~1.5e9 at 90 s of age, see the threshold above) is a trace:
  // it focuses the lanes on itself and the search climbs it instead of sweeping the whole
  // area (a first detection after a median of 280 s otherwise, and 6 of seeds 1-50 never
  // found the plume). 1e9 and 2.2e9 did worse (56 %, 51 % on the same 400 runs).
  f.find_plume.trace_threshold = 1.5e9;
  // SIZ_F: with only the young plume detectable, every LCDP lies within ~25 m of the source,
  // so eps_F = 25 m keeps the near-source LCDPs together and drops the odd one far down-flow;
  // N_min = 5 of N_ini = 6 (3 of 5 declared on chance clusters 6-20 m down-flow). N_ini = 7
  // scored the same (74.8 % against 76.2 % on 400 runs of campaign seed 3, before the two
  // extensions below) and took a cast more: 668 s against 608 s. eps_F = 20 m: 315 successes
  // against 319 of those 400 runs (with the extensions), 17 m: 305; 30 and 40 m: 321. The paper
  // notes a failure with eps_F "too small".
  f.siz.eps_f_m = 25.0;
  f.siz.n_min = 5;
  f.siz.n_ini = 6;
  // The most up-flow LCDP of the cluster lay a median 1.3 m down-flow of the source (1000 runs
  // of campaign seed 2). Declaring 0.35 mean LCDP spacings further up-flow, at most 2 m, gave
  // 314 successes of 400 (campaign seed 3) against 305 with the paper's rule, a mean error of
  // 3.16 m against 3.29 m, and the same gain with the source moved to (40, -25) and (10, 30)
  // (300 runs each); 0.25-0.5 scored alike, 0.75 and 1 overshot (291 and 260).
  f.siz.endpoint_gap_fraction = 0.35;
  f.siz.endpoint_max_shift_m = 2.0;
  // Holding while the front advances: the same successes (315 against 314 of those 400 runs,
  // eps_F 20 m), fewer wrong declarations (48 against 51), a mean error of 3.07 m against
  // 3.16 m, and 15 s more per success. With eps_F 25 m and the source at (40, -25) and
  // (10, 30) (300 runs each): 20 and 45 wrong against 22 and 48, 213 and 215 successes against
  // 216 and 214. Holding until two later LCDPs fell behind: 311 successes, 44 wrong, 45
  // over-time (against 37).
  f.siz.hold_while_front_advances = true;
  // The declared points of the successes lay a median 1.5 m across the flow from the source,
  // more than their along-flow error (1000 runs of campaign seed 2). Taking the cross-flow
  // coordinate as the mean of the first 3 kept LCDPs (it changes where the source is
  // declared, never when): 328 successes of 400 (campaign seed 3) against 319, a mean error
  // of 2.82 m against 2.99 m; the first 2: 325; 4: 325; all kept: 312.
  f.siz.cross_flow_front_count = 3;
  // The peak anchor (siz::DetectionPeaks): SIZ_F's wrong declarations lay mostly 5-10 m
  // down-flow of the source (a mean 5.9 m along the flow, with an s.d. of 3.7 m across it;
  // 400 runs of campaign seed 3), at LCDPs where the vehicle lost a plume it had not yet
  // followed to its end. Moving the point to the strongest detection within 6 m, then 5 m
  // up-flow along that detection's flow direction (it changes where SIZ_F declares, never
  // when): 362 successes of those 400 runs against 342, 16 wrong against 36. Shift 3, 4, 6
  // and 7 m: 347, 355, 352 and 326; radius 4, 5 and 8 m (shift 4 m): 356, 356 and 350;
  // radius 5 and 8 m (shift 5 m): 362 and 358. Held out (1000 runs of campaign seed 2): 868
  // against 831, 56 wrong against 93. The shift is longer than the near-source rule's
  // because these detections are weaker: older filaments, carried farther.
  f.siz.anchor_radius_m = 6.0;
  f.siz.anchor_shift_m = 5.0;
  // The near-source rule (siz::NearSourceRule): a sample above 3e10-4e10 comes from a filament
  // a second or two old (the lagged peak ~1e11/(1 + age in s), see the threshold above); the
  // first sample above 4e10 lay a median 1.6 m down-flow of the source (seeds 1-200).
  // Declaring 2.5 m up-flow of one sample above 4e10, unless SIZ_F declared before: 342
  // successes of 400 (campaign seed 3) against 328, 481 s against 618 s, 2.42 m against
  // 2.82 m (3e10: 340, 40 wrong; 3.5e10: 344, 35 wrong, 460 s; shifts of 1.5 and 3.5 m: 337
  // and 345: all within the noise). A declaration is final, so one spurious sample must not
  // make it: two consecutive samples. Above 3.5e10: 342, 479 s; above 3e10: 343, 456 s, but
  // on the 1000 runs of campaign seed 2 it scored 818 (43 wrong near-source declarations)
  // against 831 (14) above 3.5e10 and 833 (16) for one sample above 4e10; above 2.5e10: 334,
  // 47 wrong. With the rule on, a detector
  // threshold of 4e9 scored 291 and 9e9 328; N_ini 5, 7 and 8: 339, 343 and 337.
  // With the peak anchor on (362 successes, 485 s): two samples above 3e10 with a 4 m shift
  // scored 361 in 461 s (campaign seed 5: 355 in 486 s against 350 in 513 s), but on seed 2's
  // 1000 runs 867 against 868, with 69 wrong against 56; above 2.5e10, 356 in 433 s (seed 5:
  // 356 in 458 s); one sample above 3e10, 361 in 438 s. Faster, as accurate, more often wrong.
  f.near_source.concentration = 3.5e10;
  f.near_source.upflow_shift_m = 2.5;
  f.near_source.confirm_samples = 2;
  // The deadline rule (siz/deadline_rule.hpp): 10 s before T_max (time enough to report over
  // the bus before the deadline), a mission with no source declared reports SIZ_F's point from
  // the LCDPs it holds where a detection above 1.5e10 lies within the anchor's 6 m of it, or
  // else its strongest detection if that was above 1.5e10 (a filament about 5 s old, from
  // within ~7 m of the source: the lagged peak ~1e11/(1 + age in s), see the threshold above).
  // 400 runs of campaign seed 3: 371 successes against 362, 19 declared wrong against 16, 10
  // over-time against 22. Held out (1000 runs of campaign seed 2): 911 against 868, 59 wrong
  // against 56. An earlier form, in which one such detection anywhere let any LCDP cluster be
  // declared: 372 and 18 wrong (seed 2: 905 and 65); with no concentration condition at all,
  // 372 and 25 (910 and 84); above 2e10, 371 and 16; above 2.5e10, 366 and 16.
  f.deadline.lead_s = 10.0;
  f.deadline.min_concentration = 1.5e10;
  return f;
}

void Scenario::validate() const {
  plume.validate();
  source_placement.validate(plume);
  source_placement.validate_told(plume, firmware.mission.operation_area);
  world.validate();
  // The vehicle starts at the firmware's home and survey depth (the files' start_at_home), so
  // a survey depth the vehicle cannot dive to is the firmware key's error, found at loading,
  // not the vehicle model's when the first run is built.
  require(world.initial_pose.depth_m >= 0.0 &&
              world.initial_pose.depth_m <= world.vehicle.max_depth_m,
          "firmware.mission.depth_m",
          "the vehicle starts at it, so it must be at most vehicle.max_depth_m");
  // The physics step must divide the 10 ms grid the firmware's tasks and the sensors run on
  // (otherwise no control step lands on the trace's clock), and the vehicle and wind
  // integrators are only stable for short steps: the paper's 0.01 s is the longest.
  const double steps_per_10ms = 0.01 / world.dt_s;
  require(world.dt_s > 0 && world.dt_s <= 0.01 + 1e-12 &&
              std::abs(steps_per_10ms - std::round(steps_per_10ms)) < 1e-6,
          "dt_s", "must be 0.01 s or a whole fraction of it (0.005, 0.0025, ...)");
  plume.validate_step(world.dt_s);
  // A told firmware flies each run's source, not the point it holds until then.
  app::PayloadParams flown = firmware;
  if (source_placement.tell_firmware) {
    flown.find_plume.suspected_source_m = source_placement.any_source(plume);
  }
  require(hal::ok(flown.validate()), "firmware", "invalid firmware parameters");
  require(std::isfinite(plume_warmup_s) && plume_warmup_s >= 0 && plume_warmup_s <= 3600,
          "plume_warmup_s", "must be in [0, 3600]");
  require(std::isfinite(success_radius_m) && success_radius_m > 0, "success_radius_m",
          "must be > 0");
  require(std::isfinite(return_limit_s) && return_limit_s > 0 && return_limit_s <= 1e5,
          "return_limit_s", "must be in (0, 1e5]");
  require(std::isfinite(home_radius_m) && home_radius_m > 0, "home_radius_m", "must be > 0");
}

Scenario Scenario::for_run(std::uint64_t run_seed) const {
  Scenario run = *this;
  run.plume.source_m = source_placement.source_for_run(plume, run_seed);
  run.source_placement.mode = SourcePlacement::Mode::kFixed;
  if (source_placement.tell_firmware) {
    run.firmware.find_plume.suspected_source_m = run.plume.source_m;
  }
  return run;
}

}  // namespace cpt::sim
