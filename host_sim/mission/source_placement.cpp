#include "host_sim/mission/source_placement.hpp"

#include <cmath>
#include <stdexcept>

#include "host_sim/random/rng.hpp"

namespace cpt::sim {
namespace {

void require(bool ok, const std::string& field, const std::string& what) {
  if (!ok) throw std::invalid_argument("source_placement." + field + ": " + what);
}

bool finite(hal::Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

}  // namespace

void SourcePlacement::validate(const PlumeParams& plume) const {
  if (mode == Mode::kFixed) return;
  require(finite(min_m), "min_m", "must be finite");
  require(finite(max_m), "max_m", "must be finite");
  require(min_m.x <= max_m.x && min_m.y <= max_m.y, "max_m", "must be >= min_m on both axes");
  // Ordered corners: the rectangle is inside the domain when both corners are.
  require(plume.in_filament_domain(min_m), "min_m",
          "must lie inside the filament domain (area plus plume.filament_margin_m)");
  require(plume.in_filament_domain(max_m), "max_m",
          "must lie inside the filament domain (area plus plume.filament_margin_m)");
}

void SourcePlacement::validate_told(const PlumeParams& plume,
                                    const guidance::Rect& operation_area) const {
  if (!tell_firmware) return;
  const bool ok = mode == Mode::kFixed ? guidance::contains(operation_area, plume.source_m)
                                       : guidance::contains(operation_area, min_m) &&
                                             guidance::contains(operation_area, max_m);
  require(ok, "tell_firmware",
          mode == Mode::kFixed ? "plume.source_m must lie in firmware.mission's operation area"
                               : "min_m and max_m must lie in firmware.mission's operation area");
}

hal::Vec2 SourcePlacement::source_for_run(const PlumeParams& plume,
                                          std::uint64_t run_seed) const {
  if (mode == Mode::kFixed) return plume.source_m;
  Xoshiro256pp rng(stream_seed(run_seed, StreamPurpose::kSourcePlacement));
  const double u = rng.uniform();
  const double v = rng.uniform();
  return {min_m.x + u * (max_m.x - min_m.x), min_m.y + v * (max_m.y - min_m.y)};
}

std::string to_string(SourcePlacement::Mode mode) {
  return mode == SourcePlacement::Mode::kUniform ? "uniform" : "fixed";
}

}  // namespace cpt::sim
