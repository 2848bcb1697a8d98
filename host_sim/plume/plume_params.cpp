#include "host_sim/plume/plume_params.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cpt::sim {
namespace {

[[noreturn]] void bad(const std::string& field, const std::string& why) {
  throw std::invalid_argument("PlumeParams." + field + " " + why);
}

void finite(const std::string& field, double v) {
  if (!std::isfinite(v)) bad(field, "must be finite");
}

void positive(const std::string& field, double v) {
  finite(field, v);
  if (!(v > 0.0)) bad(field, "must be > 0");
}

void non_negative(const std::string& field, double v) {
  finite(field, v);
  if (v < 0.0) bad(field, "must be >= 0");
}

}  // namespace

void PlumeParams::validate() const {
  finite("area_x_min_m", area_x_min_m);
  finite("area_x_max_m", area_x_max_m);
  finite("area_y_min_m", area_y_min_m);
  finite("area_y_max_m", area_y_max_m);
  if (!(area_x_max_m > area_x_min_m)) bad("area_x_max_m", "must be > area_x_min_m");
  if (!(area_y_max_m > area_y_min_m)) bad("area_y_max_m", "must be > area_y_min_m");
  non_negative("wind_margin_x_min_m", wind_margin_x_min_m);
  non_negative("wind_margin_x_max_m", wind_margin_x_max_m);
  non_negative("wind_margin_y_min_m", wind_margin_y_min_m);
  non_negative("wind_margin_y_max_m", wind_margin_y_max_m);
  positive("grid_spacing_m", grid_spacing_m);
  const double nx = (grid_x_max_m() - grid_x_min_m()) / grid_spacing_m;
  const double ny = (grid_y_max_m() - grid_y_min_m()) / grid_spacing_m;
  if (nx < 2.0 || ny < 2.0) bad("grid_spacing_m", "leaves fewer than 3 nodes along an axis");
  if (nx > 2000.0 || ny > 2000.0) bad("grid_spacing_m", "gives more than 2000 nodes along an axis");
  non_negative("filament_margin_m", filament_margin_m);
  if (filament_margin_m > std::min({wind_margin_x_min_m, wind_margin_x_max_m, wind_margin_y_min_m,
                                    wind_margin_y_max_m})) {
    bad("filament_margin_m", "must be <= every wind margin (filaments stay inside the grid)");
  }
  finite("source_m.x", source_m.x);
  finite("source_m.y", source_m.y);
  if (!in_filament_domain(source_m)) {
    bad("source_m", "must lie inside the filament domain (area plus filament_margin_m)");
  }
  non_negative("source_depth_m", source_depth_m);
  positive("release_rate_hz", release_rate_hz);
  if (release_rate_hz > 1000.0) bad("release_rate_hz", "must be <= 1000");
  if (release_mode != ReleaseMode::kRegular && release_mode != ReleaseMode::kPoisson) {
    bad("release_mode", "is not a known mode");
  }
  non_negative("mean_flow_speed_mps", mean_flow_speed_mps);
  if (mean_flow_speed_mps > 10.0) bad("mean_flow_speed_mps", "must be <= 10");
  finite("mean_flow_dir_rad", mean_flow_dir_rad);
  finite("tide_rotation_rad_s", tide_rotation_rad_s);
  positive("diffusivity_x_m2_s", diffusivity_x_m2_s);
  positive("diffusivity_y_m2_s", diffusivity_y_m2_s);
  non_negative("meander.gain", meander.gain);
  positive("meander.bandwidth_rad_s", meander.bandwidth_rad_s);
  positive("meander.damping", meander.damping);
  positive("wind_step_s", wind_step_s);
  if (wind_step_s > 1.0) bad("wind_step_s", "must be <= 1 s");
  positive("noise_reference_dt_s", noise_reference_dt_s);
  non_negative("centre_rel_dispersion_mps", centre_rel_dispersion_mps);
  non_negative("vertical_dispersion_mps", vertical_dispersion_mps);
  positive("r0_sq_m2", r0_sq_m2);
  non_negative("growth_rate_m2_s", growth_rate_m2_s);
  positive("filament_amount", filament_amount);
  positive("cutoff_sigmas", cutoff_sigmas);
  if (cutoff_sigmas < 3.0) bad("cutoff_sigmas", "must be >= 3 (the cut would be visible)");
  if (max_filaments < 1 || max_filaments > (std::size_t{1} << 24)) {
    bad("max_filaments", "must be in [1, 2^24]");
  }
}

PlumeParams paper_scenario(Meander meander) {
  PlumeParams p;
  p.meander = meander_params(meander);
  return p;
}

std::string to_string(Meander m) { return m == Meander::kSmall ? "small" : "large"; }

}  // namespace cpt::sim
