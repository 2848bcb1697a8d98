#include "host_sim/plume/filament_field.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>

#include "host_sim/plume/simd_clones.hpp"

namespace cpt::sim {
namespace {

// Bilinear interpolation of one component of the float wind view at (x, y), coordinates
// clamped to the grid. The filament loop below inlines the same arithmetic.
void wind_at(const WindGridView& w, float x, float y, float& u, float& v) {
  const float fx = std::min(std::max((x - w.x0_m) * w.inv_dx, 0.0f), static_cast<float>(w.nx - 1));
  const float fy = std::min(std::max((y - w.y0_m) * w.inv_dy, 0.0f), static_cast<float>(w.ny - 1));
  const int i = std::min(static_cast<int>(fx), w.nx - 2);
  const int j = std::min(static_cast<int>(fy), w.ny - 2);
  const float tx = fx - static_cast<float>(i);
  const float ty = fy - static_cast<float>(j);
  const int k = j * w.nx + i;
  const float u0 = w.u[k] + tx * (w.u[k + 1] - w.u[k]);
  const float u1 = w.u[k + w.nx] + tx * (w.u[k + w.nx + 1] - w.u[k + w.nx]);
  const float v0 = w.v[k] + tx * (w.v[k + 1] - w.v[k]);
  const float v1 = w.v[k + w.nx] + tx * (w.v[k + w.nx + 1] - w.v[k + w.nx]);
  u = u0 + ty * (u1 - u0);
  v = v0 + ty * (v1 - v0);
}

CPT_PLUME_HOT void fill_normals(FastNormal& g, float* out, std::size_t n) { g.fill(out, n); }

// The hot loop: wind interpolation, Euler-Maruyama step, and the domain test, for n
// filaments. Returns whether any filament ended outside [xmin, xmax] x [ymin, ymax].
CPT_PLUME_HOT bool move_xy(float* __restrict px, float* __restrict py,
                           const float* __restrict nx_noise, const float* __restrict ny_noise,
                           std::size_t n, const WindGridView& w, float dt, float sigma_step,
                           float xmin, float xmax, float ymin, float ymax) {
  const float* __restrict gu = w.u;
  const float* __restrict gv = w.v;
  const float x0 = w.x0_m;
  const float y0 = w.y0_m;
  const float idx = w.inv_dx;
  const float idy = w.inv_dy;
  const int gnx = w.nx;
  const float fxmax = static_cast<float>(w.nx - 1);
  const float fymax = static_cast<float>(w.ny - 1);
  const int imax = w.nx - 2;
  const int jmax = w.ny - 2;
  int outside = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const float x = px[i];
    const float y = py[i];
    const float fx = std::min(std::max((x - x0) * idx, 0.0f), fxmax);
    const float fy = std::min(std::max((y - y0) * idy, 0.0f), fymax);
    const int ci = std::min(static_cast<int>(fx), imax);
    const int cj = std::min(static_cast<int>(fy), jmax);
    const float tx = fx - static_cast<float>(ci);
    const float ty = fy - static_cast<float>(cj);
    const int k = cj * gnx + ci;
    const float u00 = gu[k], u10 = gu[k + 1], u01 = gu[k + gnx], u11 = gu[k + gnx + 1];
    const float v00 = gv[k], v10 = gv[k + 1], v01 = gv[k + gnx], v11 = gv[k + gnx + 1];
    const float ua = u00 + tx * (u10 - u00);
    const float ub = u01 + tx * (u11 - u01);
    const float va = v00 + tx * (v10 - v00);
    const float vb = v01 + tx * (v11 - v01);
    const float u = ua + ty * (ub - ua);
    const float v = va + ty * (vb - va);
    const float xn = x + u * dt + sigma_step * nx_noise[i];
    const float yn = y + v * dt + sigma_step * ny_noise[i];
    px[i] = xn;
    py[i] = yn;
    outside |= static_cast<int>((xn < xmin) | (xn > xmax) | (yn < ymin) | (yn > ymax));
  }
  return outside != 0;
}

CPT_PLUME_HOT void move_z(float* __restrict pz, const float* __restrict noise, std::size_t n,
                          float sigma_step) {
  for (std::size_t i = 0; i < n; ++i) pz[i] = std::abs(pz[i] + sigma_step * noise[i]);
}

}  // namespace

FilamentField::FilamentField(const PlumeParams& params, std::uint64_t run_seed)
    : params_((params.validate(), params)),
      cap_(params.max_filaments),
      normal_(stream_seed(run_seed, StreamPurpose::kFilamentDispersion)),
      release_rng_(stream_seed(run_seed, StreamPurpose::kFilamentRelease)),
      xmin_(static_cast<float>(params.area_x_min_m - params.filament_margin_m)),
      xmax_(static_cast<float>(params.area_x_max_m + params.filament_margin_m)),
      ymin_(static_cast<float>(params.area_y_min_m - params.filament_margin_m)),
      ymax_(static_cast<float>(params.area_y_max_m + params.filament_margin_m)),
      // Published per-step update: sigma * n * dt at dt = ref. Euler-Maruyama with intensity
      // sigma * sqrt(ref): the step is sigma * sqrt(ref) * sqrt(dt) * n, equal at dt = ref.
      sigma_xy_(static_cast<float>(params.centre_rel_dispersion_mps *
                                   std::sqrt(params.noise_reference_dt_s))),
      sigma_z_(static_cast<float>(params.vertical_dispersion_mps *
                                  std::sqrt(params.noise_reference_dt_s))) {
  x_.assign(cap_, 0.0f);
  y_.assign(cap_, 0.0f);
  z_.assign(cap_, 0.0f);
  birth_.assign(cap_, 0.0);
  noise_.assign(3 * FastNormal::padded(cap_), 0.0f);
  const std::size_t groups = (cap_ + kGroup - 1) / kGroup;
  for (auto* g : {&gx0_, &gx1_, &gy0_, &gy1_, &gz0_, &gz1_, &gcut2_}) g->assign(groups, 0.0f);
  // The Poisson process's first arrival.
  next_poisson_s_ = -std::log(1.0 - release_rng_.uniform()) / params_.release_rate_hz;
}

double FilamentField::r_sq_m2(std::size_t i) const {
  return params_.r0_sq_m2 + params_.growth_rate_m2_s * (t_ - birth_[i]);
}

void FilamentField::step(const WindGridView& wind, double dt_s) {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) {
    throw std::invalid_argument("FilamentField::step: dt must be finite and > 0");
  }
  const double t0 = t_;
  if (n_ > 0) {
    const std::size_t pad = FastNormal::padded(n_);
    const float sqrt_dt = static_cast<float>(std::sqrt(dt_s));
    float* noise = noise_.data();
    fill_normals(normal_, noise, 2 * pad);
    const bool out =
        move_xy(x_.data(), y_.data(), noise, noise + pad, n_, wind, static_cast<float>(dt_s),
                sigma_xy_ * sqrt_dt, xmin_, xmax_, ymin_, ymax_);
    if (sigma_z_ > 0.0f) {
      fill_normals(normal_, noise + 2 * pad, n_);
      move_z(z_.data(), noise + 2 * pad, n_, sigma_z_ * sqrt_dt);
    }
    if (out) compact();
  }
  t_ = t0 + dt_s;
  release(wind, t0, dt_s);
  index_valid_ = false;
}

void FilamentField::append(float x, float y, float z, double birth) {
  ++released_;
  if (n_ == cap_) {
    ++dropped_;
    return;
  }
  x_[n_] = x;
  y_[n_] = y;
  z_[n_] = z;
  birth_[n_] = birth;
  ++n_;
}

void FilamentField::release(const WindGridView& wind, double t0, double dt) {
  const double t1 = t0 + dt;
  float us = 0.0f;
  float vs = 0.0f;
  const auto sx = static_cast<float>(params_.source_m.x);
  const auto sy = static_cast<float>(params_.source_m.y);
  const auto sz = static_cast<float>(params_.source_depth_m);
  wind_at(wind, sx, sy, us, vs);
  auto emit = [&](double when) {
    // Released at `when` inside the step: carried by the source's wind for the rest of it.
    const auto rest = static_cast<float>(t1 - when);
    append(sx + us * rest, sy + vs * rest, sz, when);
  };
  if (params_.release_mode == ReleaseMode::kRegular) {
    // Release k at exactly k / rate: the same instants whatever dt is.
    for (;;) {
      const double when = static_cast<double>(next_regular_) / params_.release_rate_hz;
      if (!(when < t1)) break;
      emit(when);
      ++next_regular_;
    }
  } else {
    // A Poisson process by its exponential gaps: the arrival times do not depend on dt.
    while (next_poisson_s_ < t1) {
      emit(next_poisson_s_);
      next_poisson_s_ += -std::log(1.0 - release_rng_.uniform()) / params_.release_rate_hz;
    }
  }
}

void FilamentField::compact() {
  std::size_t w = 0;
  for (std::size_t r = 0; r < n_; ++r) {
    const float x = x_[r];
    const float y = y_[r];
    if (x < xmin_ || x > xmax_ || y < ymin_ || y > ymax_) continue;
    x_[w] = x;
    y_[w] = y;
    z_[w] = z_[r];
    birth_[w] = birth_[r];
    ++w;
  }
  removed_ += n_ - w;
  n_ = w;
}

namespace {

// Min and max of 16 floats: four 4-wide vectors (GCC/Clang vector extensions), a tree of
// depth 2 and a horizontal step, instead of one chain of 15 dependent steps.
typedef float v4sf __attribute__((vector_size(16)));

inline v4sf vmin(v4sf a, v4sf b) { return a < b ? a : b; }
inline v4sf vmax(v4sf a, v4sf b) { return a > b ? a : b; }

inline void bounds16(const float* __restrict p, float& lo, float& hi) {
  v4sf a, b, c, d;
  std::memcpy(&a, p, sizeof a);
  std::memcpy(&b, p + 4, sizeof b);
  std::memcpy(&c, p + 8, sizeof c);
  std::memcpy(&d, p + 12, sizeof d);
  const v4sf mn = vmin(vmin(a, b), vmin(c, d));
  const v4sf mx = vmax(vmax(a, b), vmax(c, d));
  lo = std::min(std::min(mn[0], mn[1]), std::min(mn[2], mn[3]));
  hi = std::max(std::max(mx[0], mx[1]), std::max(mx[2], mx[3]));
}

inline void bounds_n(const float* p, std::size_t n, float& lo, float& hi) {
  lo = hi = p[0];
  for (std::size_t i = 1; i < n; ++i) {
    lo = std::min(lo, p[i]);
    hi = std::max(hi, p[i]);
  }
}

}  // namespace

void FilamentField::build_index() const {
  groups_ = (n_ + kGroup - 1) / kGroup;
  const auto cut2 = static_cast<float>(params_.cutoff_sigmas * params_.cutoff_sigmas);
  const auto sz = static_cast<float>(params_.source_depth_m);
  for (std::size_t g = 0; g < groups_; ++g) {
    const std::size_t lo = g * kGroup;
    const std::size_t len = std::min(kGroup, n_ - lo);
    if (len == kGroup) {
      bounds16(x_.data() + lo, gx0_[g], gx1_[g]);
      bounds16(y_.data() + lo, gy0_[g], gy1_[g]);
    } else {
      bounds_n(x_.data() + lo, len, gx0_[g], gx1_[g]);
      bounds_n(y_.data() + lo, len, gy0_[g], gy1_[g]);
    }
    if (sigma_z_ > 0.0f) {
      bounds_n(z_.data() + lo, len, gz0_[g], gz1_[g]);
    } else {  // every z is the source depth
      gz0_[g] = gz1_[g] = sz;
    }
    // The group's first filament is its oldest, hence its largest. 1e-3 of margin covers the
    // float rounding of this test; the exact test per filament is done in double.
    gcut2_[g] = 1.001f * cut2 * static_cast<float>(r_sq_m2(lo));
  }
  index_valid_ = true;
}

double FilamentField::concentration_at(double x_m, double y_m, double z_m) const {
  last_candidates_ = 0;
  if (n_ == 0) return 0.0;
  if (!index_valid_) build_index();
  const double cut2 = params_.cutoff_sigmas * params_.cutoff_sigmas;
  const double norm = params_.filament_amount / std::pow(2.0 * std::numbers::pi, 1.5);
  const auto qx = static_cast<float>(x_m);
  const auto qy = static_cast<float>(y_m);
  const auto qz = static_cast<float>(z_m);
  double sum = 0.0;
  std::size_t visited = 0;
  for (std::size_t g = 0; g < groups_; ++g) {
    // Distance from the point to the group's box.
    const float dx = std::max({gx0_[g] - qx, qx - gx1_[g], 0.0f});
    const float dy = std::max({gy0_[g] - qy, qy - gy1_[g], 0.0f});
    const float dz = std::max({gz0_[g] - qz, qz - gz1_[g], 0.0f});
    if (dx * dx + dy * dy + dz * dz >= gcut2_[g]) continue;
    const std::size_t lo = g * kGroup;
    const std::size_t hi = std::min(lo + kGroup, n_);
    visited += hi - lo;
    for (std::size_t i = lo; i < hi; ++i) {
      const double ex = x_m - x_[i];
      const double ey = y_m - y_[i];
      const double ez = z_m - z_[i];
      const double d2 = ex * ex + ey * ey + ez * ez;
      const double r2 = r_sq_m2(i);
      if (d2 >= cut2 * r2) continue;
      sum += norm / (r2 * std::sqrt(r2)) * std::exp(-0.5 * d2 / r2);
    }
  }
  last_candidates_ = visited;
  return sum;
}

double FilamentField::concentration_brute_force(double x_m, double y_m, double z_m,
                                                bool cut_off) const {
  const double norm = params_.filament_amount / std::pow(2.0 * std::numbers::pi, 1.5);
  const double cut2 = params_.cutoff_sigmas * params_.cutoff_sigmas;
  double sum = 0.0;
  for (std::size_t i = 0; i < n_; ++i) {
    const double dx = x_m - x_[i];
    const double dy = y_m - y_[i];
    const double dz = z_m - z_[i];
    const double d2 = dx * dx + dy * dy + dz * dz;
    const double r2 = r_sq_m2(i);
    if (cut_off && d2 >= cut2 * r2) continue;
    sum += norm / (r2 * std::sqrt(r2)) * std::exp(-0.5 * d2 / r2);
  }
  return sum;
}

}  // namespace cpt::sim
