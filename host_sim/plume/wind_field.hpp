#pragma once
// The meandering wind (water current) of Farrell 2002 on a regular grid covering the operation
// area plus a margin: the 2-D advection-diffusion equations
//     du/dt = -(u du/dx + v du/dy) + (Kx/2) d2u/dx2 + (Ky/2) d2u/dy2   (the same for v)
// solved explicitly (forward Euler in time, centred differences in space, "FTCS"). Boundary
// nodes hold the mean flow plus coloured noise (ColouredNoise, one channel for u and one for v
// at each corner), interpolated linearly along the edges.
//
// Time. The solver runs on its own clock with the fixed step PlumeParams::wind_step_s, so the
// wind is the same process whatever dt the caller uses. Before each solver step it checks the
// stability limits of FTCS advection-diffusion with the current largest speeds (Hindmarsh,
// Gresho and Griffiths 1984: dx + dy <= 1/2 and cx^2/dx + cy^2/dy <= 2, with d the diffusion
// numbers and c the Courant numbers per axis, plus the advective CFL |cx| + |cy| <= 1) and
// splits the step into as many equal sub-steps as they need (with a 0.9 safety factor); a
// field that nevertheless stops being finite throws std::runtime_error. Between two solver
// states the wind is interpolated linearly in time. Where a node's cell Peclet number exceeds
// 2 the advection is upwinded (hybrid differencing, see ftcs_interior in the .cpp): centred
// differences there let a gust steepen into an unresolved front that overflows.
//
// Space. Velocity between nodes is bilinear in the four surrounding nodes: exact on fields
// linear in x and y (and on the bilinear x*y term), continuous, and cheap enough for the
// filament loop (it is also what the solver's own edge interpolation implies). Outside the
// grid the coordinates are clamped to it, i.e. the flow is the value at the nearest edge point.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "hal/vec2.hpp"
#include "host_sim/plume/coloured_noise.hpp"
#include "host_sim/plume/environment.hpp"
#include "host_sim/plume/plume_params.hpp"

namespace cpt::sim {

// The longest FTCS step the diffusion allows (Hindmarsh, Gresho and Griffiths 1984: the
// diffusion numbers kx h / dx^2 + ky h / dy^2 at most 1/2), for the diffusivities kx, ky the
// equations use (K/2, raised by the hybrid differencing) on a dx by dy grid.
inline double ftcs_diffusion_limit_s(double kx, double ky, double dx, double dy) {
  return 0.5 / (kx / (dx * dx) + ky / (dy * dy));
}

// What the filament loop needs: the wind at the current time in single precision.
struct WindGridView {
  const float* u = nullptr;  // node (i, j) at index j * nx + i
  const float* v = nullptr;
  float x0_m = 0.0f;
  float y0_m = 0.0f;
  float inv_dx = 0.0f;
  float inv_dy = 0.0f;
  int nx = 0;
  int ny = 0;
};

class WindField final : public FlowField {
 public:
  WindField(const PlumeParams& params, std::uint64_t run_seed);

  // Runs the solver until its states bracket t_s and interpolates the wind at t_s. t_s must not
  // decrease.
  void advance_to(double t_s);
  double time_s() const { return t_; }

  // Bilinear, at the current time; outside the grid, the nearest edge point's value. Throws
  // std::invalid_argument for a position that is not finite.
  hal::Vec2 velocity_at(double x_m, double y_m) const override;

  // The mean flow at the current time (its direction rotates with the tide).
  hal::Vec2 mean_flow() const { return mean_flow_at(t_); }
  hal::Vec2 mean_flow_at(double t_s) const;

  WindGridView view() const;
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  double x0_m() const { return x0_; }
  double y0_m() const { return y0_; }
  double dx_m() const { return dx_; }
  double dy_m() const { return dy_; }
  double node_x(int i) const { return x0_ + dx_ * i; }
  double node_y(int j) const { return y0_ + dy_ * j; }
  // Node velocity at the current time.
  hal::Vec2 node(int i, int j) const;

  // Solver bookkeeping, for tests and the stability report.
  std::uint64_t solver_steps() const { return steps_; }
  std::uint64_t solver_substeps() const { return substeps_; }
  double max_stable_step_s() const;  // for the current later state
  const ColouredNoise& boundary_noise() const { return noise_; }

  // Tests only: replaces both solver states by f(x, y) (boundary included) and freezes the
  // boundary at those values, so that interpolation and the interior solver can be checked
  // against known fields.
  template <typename F>
  void set_field_for_test(F f) {
    for (int j = 0; j < ny_; ++j) {
      for (int i = 0; i < nx_; ++i) {
        const hal::Vec2 w = f(node_x(i), node_y(j));
        const std::size_t k = index(i, j);
        ua_[k] = ub_[k] = w.x;
        va_[k] = vb_[k] = w.y;
      }
    }
    frozen_boundary_ = true;
    float_state_k_ = ~std::uint64_t{0};
    update_extremes();
    blend();
  }

 private:
  std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) +
           static_cast<std::size_t>(i);
  }
  void apply_boundary(std::vector<double>& u, std::vector<double>& v, double t_s);
  // (ua, va) <- (ub, vb); (ub, vb) <- one step of wind_step_s, ending at t_new_s.
  void solver_step(double t_new_s);
  void ftcs(double h);     // one sub-step of ub, vb in place (through the scratch arrays)
  void blend();            // float arrays at t_
  void update_extremes();  // umax_, vmax_ of the later state (infinite if not finite)
  static double bilinear(const std::vector<double>& f, int nx, double fx, double fy, int ny);

  PlumeParams params_;
  int nx_ = 0;
  int ny_ = 0;
  double x0_ = 0.0;
  double y0_ = 0.0;
  double dx_ = 0.0;
  double dy_ = 0.0;
  double h_ = 0.0;  // solver step
  ColouredNoise noise_;
  bool frozen_boundary_ = false;

  // Solver states at ta = k h and tb = (k + 1) h, with ta <= t_ <= tb.
  std::uint64_t k_ = 0;
  double t_ = 0.0;
  std::vector<double> ua_, va_, ub_, vb_, su_, sv_;
  std::vector<float> uf_, vf_;  // blended at t_
  // The bracket in single precision: earlier state and the difference, for solver step k.
  std::vector<float> ua_f_, va_f_, du_f_, dv_f_;
  std::uint64_t float_state_k_ = ~std::uint64_t{0};
  std::uint64_t steps_ = 0;
  std::uint64_t substeps_ = 0;
  double umax_ = 0.0;  // largest |u|, |v| of the later state
  double vmax_ = 0.0;
};

}  // namespace cpt::sim
