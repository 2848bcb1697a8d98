#include "host_sim/plume/plume_params.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "host_sim/plume/wind_field.hpp"
#include "host_sim/text/shortest_number.hpp"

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

// The meander's noise must stay a meander: its stationary std bounded like the mean flow, and
// its Van Loan discretisation (ColouredNoise) well conditioned: the matrix exponential holds
// exp(+lambda h) for the fastest pole lambda, and Q cancels it against exp(-lambda h).
void check_meander(const PlumeParams& p) {
  const double w = p.meander.bandwidth_rad_s;
  const double zeta = p.meander.damping;
  const double stationary_std = p.meander.stationary_std(std::sqrt(p.noise_reference_dt_s));
  if (!(stationary_std <= 10.0)) {
    bad("meander", "gives a boundary wind of std " + shortest_number(stationary_std) +
                       " m/s (G w^2 sqrt(noise_reference_dt_s) / (2 sqrt(zeta w^3))): must "
                       "be <= 10 m/s");
  }
  const double fastest_pole = w * (zeta + std::sqrt(std::max(zeta * zeta - 1.0, 0.0)));
  if (!(fastest_pole * p.wind_step_s <= 10.0)) {
    bad("meander", "has a pole of " + shortest_number(fastest_pole) +
                       " rad/s, too fast for wind_step_s (w (zeta + sqrt(zeta^2 - 1)) * "
                       "wind_step_s must be <= 10)");
  }
}

// The wind solver splits a wind step into sub-steps the FTCS diffusion limit allows
// (WindField::max_stable_step_s); past 1e5 of them it gives up, so refuse such a diffusivity
// here rather than as a "diverged" field in the middle of a run.
void check_diffusion(const PlumeParams& p) {
  const double limit_s =
      ftcs_diffusion_limit_s(0.5 * p.diffusivity_x_m2_s, 0.5 * p.diffusivity_y_m2_s,
                             p.grid_spacing_m, p.grid_spacing_m);
  if (!(p.wind_step_s / limit_s <= 1e4)) {
    bad("diffusivity_x_m2_s", "and diffusivity_y_m2_s need more than 1e4 wind solver "
                              "sub-steps per wind_step_s at this grid_spacing_m (the "
                              "diffusion limit is " + shortest_number(limit_s) + " s)");
  }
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
  check_meander(*this);
  check_diffusion(*this);
}

void PlumeParams::validate_step(double dt_s) const {
  if (!std::isfinite(dt_s) || !(dt_s > 0.0)) bad("validate_step", "needs a finite dt_s > 0");
  const double largest = std::max({std::abs(grid_x_min_m()), std::abs(grid_x_max_m()),
                                   std::abs(grid_y_min_m()), std::abs(grid_y_max_m())});
  const auto at = static_cast<float>(largest);
  const double half_ulp =
      0.5 * (static_cast<double>(std::nextafter(at, INFINITY)) - static_cast<double>(at));
  const double flow_step_m = std::max(mean_flow_speed_mps, 0.1) * dt_s;
  if (half_ulp > 0.01 * flow_step_m) {
    throw std::invalid_argument(
        "the plume's grid reaches " + shortest_number(largest) + " m from the origin, where its " +
        "single precision filament positions round a step of " + shortest_number(flow_step_m) +
        " m (the mean flow times dt_s " + shortest_number(dt_s) + " s) by up to " +
        shortest_number(half_ulp) + " m: move the area nearer the origin or use a longer step");
  }
}

PlumeParams paper_scenario(Meander meander) {
  PlumeParams p;
  p.meander = meander_params(meander);
  return p;
}

std::string to_string(Meander m) { return m == Meander::kSmall ? "small" : "large"; }

}  // namespace cpt::sim
