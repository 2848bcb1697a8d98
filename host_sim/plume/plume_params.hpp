#pragma once
// Parameters of the filament plume model of Farrell, Murlis, Long, Li and Carde, "Filament-based
// atmospheric dispersion model to achieve short time-scale structure of odor plumes",
// Environmental Fluid Mechanics 2:143-169 (2002), hereafter "Farrell 2002".
//
// Every default is the paper scenario of this project (the design card, section 5) with the
// published model values; the comment next to each says where it comes from. "pompy" is the
// public Python re-implementation of the model (InsectRobotics/pompy), whose per-step noise
// updates define what "the published per-step update" means for the stochastic terms (see
// noise_reference_dt_s).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "hal/vec2.hpp"

namespace cpt::sim {

// Coloured noise x'' = -w^2 x - 2 zeta w x' + G w^2 n(t) driving the wind at the grid corners.
struct ColouredNoiseParams {
  double gain = 20.0;            // G (dimensionless; output in m/s)
  double bandwidth_rad_s = 0.2;  // w, natural frequency
  double damping = 0.1;          // zeta

  // Stationary standard deviation of the output, m/s, for white noise of intensity sigma_n:
  // b / (2 sqrt(zeta w^3)), b = G w^2 sigma_n.
  double stationary_std(double sigma_n) const {
    const double b = gain * bandwidth_rad_s * bandwidth_rad_s * sigma_n;
    return b / (2.0 * std::sqrt(damping * bandwidth_rad_s * bandwidth_rad_s * bandwidth_rad_s));
  }
};

enum class Meander { kSmall, kLarge };

// Farrell 2002's two meander settings (Table 1 of the paper, as pompy uses them).
constexpr ColouredNoiseParams meander_params(Meander m) {
  return m == Meander::kSmall ? ColouredNoiseParams{3.0, 0.71, 0.071}
                              : ColouredNoiseParams{20.0, 0.2, 0.1};
}

enum class ReleaseMode {
  kRegular,  // one filament every 1/rate seconds exactly
  kPoisson,  // a Poisson process of the same rate (pompy's choice)
};

struct PlumeParams {
  // --- Geometry -----------------------------------------------------------------------------
  // Operation area (the design card, section 5). Filaments live in this area plus
  // filament_margin_m.
  double area_x_min_m = 0.0;
  double area_x_max_m = 100.0;
  double area_y_min_m = -50.0;
  double area_y_max_m = 50.0;
  // The wind grid covers the area plus these margins. Home (110, 40), where the vehicle starts
  // and ends, lies 10 m east of the area: 20 m east keeps it and the transit inside the grid.
  // The other sides have none, as in pompy's Farrell example (grid = area): the inflow
  // boundary, whose coloured noise is the meander, stays 10 m up-flow of the source; a margin
  // there would let the diffusion smooth the meander out before it reaches the plume.
  // Outside the grid the flow is the value at the nearest point of the grid's edge
  // (coordinates clamped), which is continuous.
  double wind_margin_x_min_m = 0.0;
  double wind_margin_x_max_m = 20.0;
  double wind_margin_y_min_m = 0.0;
  double wind_margin_y_max_m = 0.0;
  // Wind grid spacing: Farrell 2002 uses a coarse grid; pompy's example is 21 x 21 nodes over
  // 100 m, i.e. 5 m (the design card, section 4: "about 5 m").
  double grid_spacing_m = 5.0;
  // Filaments that leave the area plus this margin are removed. 0 keeps the paper scenario's
  // steady state of about 450 filaments (5 per second, about 90 s from the source to x = 100).
  // The filament domain must lie inside the wind grid.
  double filament_margin_m = 0.0;

  // --- Source -------------------------------------------------------------------------------
  hal::Vec2 source_m{10.0, 0.0};  // the design card, section 5
  double source_depth_m = 0.0;    // z, positive down; sensors query at their own depth
  double release_rate_hz = 5.0;   // the design card, section 5: 5 filaments per second
  ReleaseMode release_mode = ReleaseMode::kRegular;

  // --- Wind -------------------------------------------------------------------------------------
  double mean_flow_speed_mps = 1.0;  // the design card, section 5 / Farrell 2002: 1 m/s
  double mean_flow_dir_rad = 0.0;    // toward +x
  double tide_rotation_rad_s = 0.0;  // slow rotation of the mean flow's direction (tides)
  double diffusivity_x_m2_s = 10.0;  // Kx (Farrell 2002; pompy's Farrell example: k_x = 10)
  double diffusivity_y_m2_s = 10.0;  // Ky; the equations use Kx/2 and Ky/2
  ColouredNoiseParams meander = meander_params(Meander::kLarge);  // the scenario's default
  // Internal step of the wind solver, independent of the caller's dt (so the wind statistics
  // do not depend on it). Each solver step is further split if the stability limits (diffusion
  // number, advective CFL) ask for it; the filaments see the wind interpolated linearly in
  // time between solver steps.
  double wind_step_s = 0.05;

  // --- Stochastic-term calibration ---------------------------------------------------------
  // The published per-step updates are Euler steps x += sigma * n * dt (n ~ N(0, 1) per step)
  // at dt = 0.01 s, which changes the process when dt changes. Here a white-noise term has
  // intensity sigma * sqrt(noise_reference_dt_s) (Euler-Maruyama: x += sigma * sqrt(ref) * n *
  // sqrt(dt)), which equals the published update in distribution at dt = ref and keeps the
  // diffusion of the process fixed at any other dt.
  double noise_reference_dt_s = 0.01;

  // --- Filaments ------------------------------------------------------------------------------
  // Centre-line-relative dispersion, as a per-step velocity noise std in the published update
  // (pompy's Farrell example: centre_rel_diff_scale = 2 m/s). Continuous intensity:
  // 2 * sqrt(0.01) = 0.2 m/sqrt(s), i.e. a diffusivity of 0.02 m^2/s per axis.
  double centre_rel_dispersion_mps = 2.0;
  // The same for z. 0 (the default) keeps every filament at the source depth: the 2-D model.
  double vertical_dispersion_mps = 0.0;
  double r0_sq_m2 = 0.001;          // R(0)^2, Farrell 2002
  double growth_rate_m2_s = 0.001;  // gamma in dR^2/dt = gamma, Farrell 2002
  double filament_amount = 8.3e8;   // Q per filament (molecules), Farrell 2002
  // A filament contributes nothing beyond cutoff_sigmas * R (exp(-25/2) = 3.7e-6 of its peak).
  double cutoff_sigmas = 5.0;
  // Capacity of the filament arrays, allocated once. A release that finds them full is
  // counted (FilamentField::dropped_releases()) instead of allocating.
  std::size_t max_filaments = 4096;

  // Throws std::invalid_argument naming the first bad field.
  void validate() const;
  // Throws std::invalid_argument unless a step of dt_s is resolved by the filaments' single
  // precision positions: half a float ulp at the grid's largest coordinate must be at most 1 %
  // of a step at the mean flow (at least 0.1 m/s), or the rounding of every step would
  // change the plume's drift (at x = 1e5 m a 1 cm step rounds to 0.78 cm).
  void validate_step(double dt_s) const;

  // The wind grid's extent (area plus wind margin).
  double grid_x_min_m() const { return area_x_min_m - wind_margin_x_min_m; }
  double grid_x_max_m() const { return area_x_max_m + wind_margin_x_max_m; }
  double grid_y_min_m() const { return area_y_min_m - wind_margin_y_min_m; }
  double grid_y_max_m() const { return area_y_max_m + wind_margin_y_max_m; }

  // Whether p lies in the filament domain (the area plus filament_margin_m), where a source
  // may lie.
  bool in_filament_domain(hal::Vec2 p) const {
    return p.x >= area_x_min_m - filament_margin_m && p.x <= area_x_max_m + filament_margin_m &&
           p.y >= area_y_min_m - filament_margin_m && p.y <= area_y_max_m + filament_margin_m;
  }
};

// The paper scenario with the chosen meander.
PlumeParams paper_scenario(Meander meander = Meander::kLarge);

std::string to_string(Meander m);

}  // namespace cpt::sim
