#pragma once
// Where a run's source lies. The paper gives one source, and a campaign flown at one point
// measures the firmware there: a search whose lanes happen to cross the plume just down-flow
// of that point looks better than it is (README, "The source elsewhere in the area"), and a
// tuner fits the lanes to it. A uniform placement draws each run's source anywhere in a
// rectangle instead, so a campaign or a tuning averages over where the source could be.
//
// The draw comes from the run seed's own stream (StreamPurpose::kSourcePlacement), so it
// depends on the run alone (not on --jobs or the MPI ranks) and leaves every other stream of
// the run as it was: a rectangle shrunk to one point flies exactly the fixed-source mission.
#include <cstdint>
#include <string>

#include "firmware/guidance/geofence.hpp"
#include "hal/vec2.hpp"
#include "host_sim/plume/plume_params.hpp"

namespace cpt::sim {

struct SourcePlacement {
  enum class Mode : std::uint8_t {
    kFixed,    // every run's source is plume.source_m (the paper scenario)
    kUniform,  // each run's source is drawn uniformly in [min_m, max_m]
  };
  Mode mode = Mode::kFixed;
  hal::Vec2 min_m{0.0, -50.0};  // the rectangle's corners; the default is the paper's area
  hal::Vec2 max_m{100.0, 50.0};
  // Tell the firmware where the run's source is: firmware.find_plume.suspected_source_m is set
  // to it. With go_to_suspected_source (and suspected_source_every_search) that is the "source
  // known" oracle of README's "What limits it", which then follows a drawn source; without it
  // the point is set but not flown.
  bool tell_firmware = false;

  // Throws std::invalid_argument naming the bad field: a uniform rectangle must be finite,
  // have min <= max on both axes and lie inside the plume's filament domain (the area plus
  // filament_margin_m), where a source is allowed.
  void validate(const PlumeParams& plume) const;
  // With tell_firmware, every source it can give must lie in the firmware's operation area
  // (where the firmware accepts a suspected source); throws std::invalid_argument otherwise.
  void validate_told(const PlumeParams& plume, const guidance::Rect& operation_area) const;

  // One source it can give, whatever the run: plume.source_m when fixed, the rectangle's
  // corner min_m when uniform. With tell_firmware it is the firmware's suspected source until a
  // run's own replaces it, so that a file need not name a point that is never flown.
  hal::Vec2 any_source(const PlumeParams& plume) const {
    return mode == Mode::kFixed ? plume.source_m : min_m;
  }

  // The source of the run with this seed: plume.source_m when fixed.
  hal::Vec2 source_for_run(const PlumeParams& plume, std::uint64_t run_seed) const;
};

std::string to_string(SourcePlacement::Mode mode);

}  // namespace cpt::sim
