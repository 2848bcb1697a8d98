#pragma once
// An SVG picture of the plume at the model's current time, like Figure 3 of Farrell 2002:
// the filaments as discs of radius 2R (their 2-sigma extent, never smaller than a pixel),
// the wind at every grid node as an arrow, the operation area, the source and any probes.
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "hal/vec2.hpp"
#include "host_sim/plume/plume_model.hpp"

namespace cpt::sim {

struct SvgMarker {
  hal::Vec2 at_m;
  std::string label;
};

struct SvgOptions {
  double px_per_m = 6.0;
  double arrow_s = 2.0;  // an arrow is the distance the water moves in this time
  std::vector<SvgMarker> probes;
  std::optional<SvgMarker> home;
  std::string title;  // one line under the picture; empty: time and filament count
};

void write_plume_svg(std::ostream& out, const PlumeModel& model, const SvgOptions& options);

}  // namespace cpt::sim
