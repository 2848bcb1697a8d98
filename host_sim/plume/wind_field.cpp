#include "host_sim/plume/wind_field.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include "host_sim/plume/simd_clones.hpp"

namespace cpt::sim {
namespace {

// Corner channels of the boundary noise: (u, v) at south-west, south-east, north-west,
// north-east, in that order.
constexpr std::size_t kCornerChannels = 8;
constexpr double kSafety = 0.9;

struct FtcsCoefficients {
  double ax, ay, bx, by;  // h / (2 dx), h / (2 dy), h Kx/2 / dx^2, h Ky/2 / dy^2
};

// One FTCS sub-step of the interior nodes of (u, v) into (ou, ov).
//
// Hybrid differencing (Spalding 1972). Where a node's cell Peclet number |u| dx / (Kx/2)
// exceeds 2, centred differences are no longer bounded: in this nonlinear (Burgers-like)
// system a gust steepens into a front thinner than the grid and the wiggles feed on
// themselves until the field overflows (campaign seed 4, run 153: 3.5 m/s at t = 6 s,
// infinite at t = 21 s). There the diffusion is raised to |u| dx / 2, which turns the centred
// step into the first-order upwind one: monotone, so no new extremes. Below the threshold
// (|u| < 2 m/s on the paper grid) the scheme is the published centred one, unchanged.
// |u| h / (2 dx) is exactly the upwind diffusion's coefficient, so ax |u| is compared with bx.
CPT_PLUME_HOT void ftcs_interior(const double* __restrict ub, const double* __restrict vb,
                                 double* __restrict su, double* __restrict sv, std::size_t nx,
                                 std::size_t ny, FtcsCoefficients c) {
  for (std::size_t j = 1; j + 1 < ny; ++j) {
    const std::size_t row = j * nx;
    const double* __restrict u = ub + row;
    const double* __restrict v = vb + row;
    const double* __restrict un = u + nx;
    const double* __restrict us = u - nx;
    const double* __restrict vn = v + nx;
    const double* __restrict vs = v - nx;
    double* __restrict ou = su + row;
    double* __restrict ov = sv + row;
    for (std::size_t i = 1; i + 1 < nx; ++i) {
      const double uc = u[i];
      const double vc = v[i];
      const double ux = c.ax * std::abs(uc);
      const double vy = c.ay * std::abs(vc);
      const double bx = ux > c.bx ? ux : c.bx;
      const double by = vy > c.by ? vy : c.by;
      ou[i] = uc - uc * c.ax * (u[i + 1] - u[i - 1]) - vc * c.ay * (un[i] - us[i]) +
              bx * (u[i + 1] - 2.0 * uc + u[i - 1]) + by * (un[i] - 2.0 * uc + us[i]);
      ov[i] = vc - uc * c.ax * (v[i + 1] - v[i - 1]) - vc * c.ay * (vn[i] - vs[i]) +
              bx * (v[i + 1] - 2.0 * vc + v[i - 1]) + by * (vn[i] - 2.0 * vc + vs[i]);
    }
  }
}

// Largest |f[k]| as the bit pattern of a double: for non-negative doubles the patterns order
// as the values do, and integer max vectorises (a floating max does not without -ffast-math).
// A pattern >= 0x7FF0... is an infinity or a NaN.
CPT_PLUME_HOT std::uint64_t max_abs_bits(const double* __restrict f, std::size_t n) {
  std::uint64_t m = 0;
  for (std::size_t k = 0; k < n; ++k) {
    std::uint64_t b;
    std::memcpy(&b, f + k, sizeof b);
    b &= 0x7FFF'FFFF'FFFF'FFFFull;
    m = b > m ? b : m;
  }
  return m;
}

// out = a + alpha (b - a), in single precision (a and d = b - a were rounded once per solver
// step).
CPT_PLUME_HOT void lerp_float(const float* __restrict a, const float* __restrict d,
                              float* __restrict out, std::size_t n, float alpha) {
  for (std::size_t k = 0; k < n; ++k) out[k] = a[k] + alpha * d[k];
}

}  // namespace

WindField::WindField(const PlumeParams& params, std::uint64_t run_seed)
    : params_((params.validate(), params)),
      nx_(static_cast<int>(std::ceil(
              (params.grid_x_max_m() - params.grid_x_min_m()) / params.grid_spacing_m - 1e-9)) +
          1),
      ny_(static_cast<int>(std::ceil(
              (params.grid_y_max_m() - params.grid_y_min_m()) / params.grid_spacing_m - 1e-9)) +
          1),
      x0_(params.grid_x_min_m()),
      y0_(params.grid_y_min_m()),
      dx_(params.grid_spacing_m),
      dy_(params.grid_spacing_m),
      h_(params.wind_step_s),
      noise_(params.meander, params.noise_reference_dt_s, kCornerChannels, params.wind_step_s,
             stream_seed(run_seed, StreamPurpose::kWindBoundary)) {
  const std::size_t n = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  for (auto* f : {&ua_, &va_, &ub_, &vb_, &su_, &sv_}) f->assign(n, 0.0);
  for (auto* f : {&uf_, &vf_, &ua_f_, &va_f_, &du_f_, &dv_f_}) f->assign(n, 0.0f);
  // Initial field: the boundary values, interpolated bilinearly over the interior. Bilinear
  // functions are harmonic, so this is the diffusive steady state of the initial boundary.
  apply_boundary(ub_, vb_, 0.0);
  for (int j = 1; j < ny_ - 1; ++j) {
    const double s = static_cast<double>(j) / (ny_ - 1);
    for (int i = 1; i < nx_ - 1; ++i) {
      ub_[index(i, j)] = (1.0 - s) * ub_[index(i, 0)] + s * ub_[index(i, ny_ - 1)];
      vb_[index(i, j)] = (1.0 - s) * vb_[index(i, 0)] + s * vb_[index(i, ny_ - 1)];
    }
  }
  ua_ = ub_;
  va_ = vb_;
  update_extremes();
  // States at 0 and h: t = 0 sits at the start of the bracket.
  solver_step(h_);
  k_ = 0;
  blend();
}

hal::Vec2 WindField::mean_flow_at(double t_s) const {
  const double dir = params_.mean_flow_dir_rad + params_.tide_rotation_rad_s * t_s;
  return {params_.mean_flow_speed_mps * std::cos(dir), params_.mean_flow_speed_mps * std::sin(dir)};
}

void WindField::apply_boundary(std::vector<double>& u, std::vector<double>& v, double t_s) {
  if (frozen_boundary_) return;
  const hal::Vec2 mean = mean_flow_at(t_s);
  double cu[4];
  double cv[4];
  for (std::size_t c = 0; c < 4; ++c) {
    cu[c] = mean.x + noise_.value(2 * c);
    cv[c] = mean.y + noise_.value(2 * c + 1);
  }
  enum { kSW, kSE, kNW, kNE };
  for (int i = 0; i < nx_; ++i) {
    const double s = static_cast<double>(i) / (nx_ - 1);
    u[index(i, 0)] = (1.0 - s) * cu[kSW] + s * cu[kSE];
    v[index(i, 0)] = (1.0 - s) * cv[kSW] + s * cv[kSE];
    u[index(i, ny_ - 1)] = (1.0 - s) * cu[kNW] + s * cu[kNE];
    v[index(i, ny_ - 1)] = (1.0 - s) * cv[kNW] + s * cv[kNE];
  }
  for (int j = 1; j < ny_ - 1; ++j) {
    const double s = static_cast<double>(j) / (ny_ - 1);
    u[index(0, j)] = (1.0 - s) * cu[kSW] + s * cu[kNW];
    v[index(0, j)] = (1.0 - s) * cv[kSW] + s * cv[kNW];
    u[index(nx_ - 1, j)] = (1.0 - s) * cu[kSE] + s * cu[kNE];
    v[index(nx_ - 1, j)] = (1.0 - s) * cv[kSE] + s * cv[kNE];
  }
}

double WindField::max_stable_step_s() const {
  const double umax = umax_;
  const double vmax = vmax_;
  // The diffusion the hybrid differencing uses at the fastest node (see ftcs_interior).
  const double kx = std::max(0.5 * params_.diffusivity_x_m2_s, 0.5 * umax * dx_);
  const double ky = std::max(0.5 * params_.diffusivity_y_m2_s, 0.5 * vmax * dy_);
  const double diffusion = ftcs_diffusion_limit_s(kx, ky, dx_, dy_);
  const double adv_diff = 2.0 / (umax * umax / kx + vmax * vmax / ky + 1e-300);
  const double cfl = 1.0 / (umax / dx_ + vmax / dy_ + 1e-300);
  return kSafety * std::min({diffusion, adv_diff, cfl});
}

void WindField::ftcs(double h) {
  const double kx = 0.5 * params_.diffusivity_x_m2_s;
  const double ky = 0.5 * params_.diffusivity_y_m2_s;
  const double ax = h / (2.0 * dx_);
  const double ay = h / (2.0 * dy_);
  const double bx = h * kx / (dx_ * dx_);
  const double by = h * ky / (dy_ * dy_);
  ftcs_interior(ub_.data(), vb_.data(), su_.data(), sv_.data(), static_cast<std::size_t>(nx_),
                static_cast<std::size_t>(ny_), {ax, ay, bx, by});
  // Boundary nodes are not solved: carry them over.
  for (int i = 0; i < nx_; ++i) {
    su_[index(i, 0)] = ub_[index(i, 0)];
    sv_[index(i, 0)] = vb_[index(i, 0)];
    su_[index(i, ny_ - 1)] = ub_[index(i, ny_ - 1)];
    sv_[index(i, ny_ - 1)] = vb_[index(i, ny_ - 1)];
  }
  for (int j = 1; j < ny_ - 1; ++j) {
    su_[index(0, j)] = ub_[index(0, j)];
    sv_[index(0, j)] = vb_[index(0, j)];
    su_[index(nx_ - 1, j)] = ub_[index(nx_ - 1, j)];
    sv_[index(nx_ - 1, j)] = vb_[index(nx_ - 1, j)];
  }
}

void WindField::solver_step(double t_new_s) {
  const double h_stable = max_stable_step_s();
  // Checked before the cast, which a NaN or huge ratio would make undefined.
  const double sub_steps = std::max(1.0, std::ceil(h_ / h_stable));
  if (!std::isfinite(h_stable) || !(sub_steps <= 100000.0)) {
    throw std::runtime_error("wind solver: the stability limit (" + std::to_string(h_stable) +
                             " s) is unusable; the wind field has diverged");
  }
  const auto m = static_cast<std::uint64_t>(sub_steps);
  const double h = h_ / static_cast<double>(m);
  // The first sub-step writes the scratch arrays, which become the later state, while the old
  // later state becomes the earlier one (three-way rotation, no copies); the others go through
  // the scratch arrays of the rotation.
  ftcs(h);
  ua_.swap(ub_);
  va_.swap(vb_);
  ub_.swap(su_);
  vb_.swap(sv_);
  for (std::uint64_t s = 1; s < m; ++s) {
    ftcs(h);
    ub_.swap(su_);
    vb_.swap(sv_);
  }
  substeps_ += m;
  ++steps_;
  if (!frozen_boundary_) noise_.step();
  apply_boundary(ub_, vb_, t_new_s);
  update_extremes();
  // The solver refuses to hand out a field that is not finite.
  if (!std::isfinite(umax_) || !std::isfinite(vmax_)) {
    throw std::runtime_error(
        "wind solver: the field became non-finite at t = " + std::to_string(t_new_s) + " s");
  }
}

void WindField::update_extremes() {
  constexpr std::uint64_t kInf = 0x7FF0'0000'0000'0000ull;
  const std::uint64_t ub = max_abs_bits(ub_.data(), ub_.size());
  const std::uint64_t vb = max_abs_bits(vb_.data(), vb_.size());
  umax_ = ub >= kInf ? std::numeric_limits<double>::infinity() : std::bit_cast<double>(ub);
  vmax_ = vb >= kInf ? std::numeric_limits<double>::infinity() : std::bit_cast<double>(vb);
}

void WindField::advance_to(double t_s) {
  if (!(t_s >= t_)) throw std::invalid_argument("WindField::advance_to: time went backwards");
  // Bracket: states at k h (a) and (k + 1) h (b). Integer step counts avoid drift.
  while (t_s > static_cast<double>(k_ + 1) * h_) {
    solver_step(static_cast<double>(k_ + 2) * h_);
    ++k_;
  }
  t_ = t_s;
  blend();
}

void WindField::blend() {
  const double alpha = std::clamp((t_ - static_cast<double>(k_) * h_) / h_, 0.0, 1.0);
  if (float_state_k_ != k_) {
    for (std::size_t k = 0; k < ub_.size(); ++k) {
      ua_f_[k] = static_cast<float>(ua_[k]);
      va_f_[k] = static_cast<float>(va_[k]);
      du_f_[k] = static_cast<float>(ub_[k] - ua_[k]);
      dv_f_[k] = static_cast<float>(vb_[k] - va_[k]);
    }
    float_state_k_ = k_;
  }
  lerp_float(ua_f_.data(), du_f_.data(), uf_.data(), ub_.size(), static_cast<float>(alpha));
  lerp_float(va_f_.data(), dv_f_.data(), vf_.data(), vb_.size(), static_cast<float>(alpha));
}

double WindField::bilinear(const std::vector<double>& f, int nx, double fx, double fy, int ny) {
  fx = std::clamp(fx, 0.0, static_cast<double>(nx - 1));
  fy = std::clamp(fy, 0.0, static_cast<double>(ny - 1));
  const int i = std::min(static_cast<int>(fx), nx - 2);
  const int j = std::min(static_cast<int>(fy), ny - 2);
  const double tx = fx - i;
  const double ty = fy - j;
  const std::size_t k =
      static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i);
  const std::size_t n = static_cast<std::size_t>(nx);
  return (1.0 - ty) * ((1.0 - tx) * f[k] + tx * f[k + 1]) +
         ty * ((1.0 - tx) * f[k + n] + tx * f[k + n + 1]);
}

hal::Vec2 WindField::velocity_at(double x_m, double y_m) const {
  // A NaN would pass the clamps in bilinear() and index the grid through an undefined cast.
  if (!std::isfinite(x_m) || !std::isfinite(y_m)) {
    throw std::invalid_argument("WindField::velocity_at: the position must be finite");
  }
  const double fx = (x_m - x0_) / dx_;
  const double fy = (y_m - y0_) / dy_;
  const double alpha = std::clamp((t_ - static_cast<double>(k_) * h_) / h_, 0.0, 1.0);
  const double beta = 1.0 - alpha;
  return {beta * bilinear(ua_, nx_, fx, fy, ny_) + alpha * bilinear(ub_, nx_, fx, fy, ny_),
          beta * bilinear(va_, nx_, fx, fy, ny_) + alpha * bilinear(vb_, nx_, fx, fy, ny_)};
}

hal::Vec2 WindField::node(int i, int j) const {
  const double alpha = std::clamp((t_ - static_cast<double>(k_) * h_) / h_, 0.0, 1.0);
  const std::size_t k = index(i, j);
  return {(1.0 - alpha) * ua_[k] + alpha * ub_[k], (1.0 - alpha) * va_[k] + alpha * vb_[k]};
}

WindGridView WindField::view() const {
  return {uf_.data(),
          vf_.data(),
          static_cast<float>(x0_),
          static_cast<float>(y0_),
          static_cast<float>(1.0 / dx_),
          static_cast<float>(1.0 / dy_),
          nx_,
          ny_};
}

}  // namespace cpt::sim
