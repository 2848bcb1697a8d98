#pragma once
// The filaments of Farrell 2002 and the concentration they make.
//
// State, in structure-of-arrays single precision (the update loop vectorises): position
// (x, y, z; z positive down) and release time (double, so that the size R^2 = R0^2 + gamma *
// age is exact at any age and costs nothing per step). Arrays are allocated once, for
// PlumeParams::max_filaments; they stay in release order (removal compacts stably), so the
// oldest filament is the first and the largest R is known in O(1).
//
// Per step of dt (Euler-Maruyama): every filament moves with the wind at its position (the
// wind field's bilinear interpolation at the step's start) plus the centre-line-relative
// dispersion, an independent N(0, 1) per axis scaled by sigma * sqrt(ref) * sqrt(dt) with sigma
// the published per-step velocity std at the reference step ref = 0.01 s (see PlumeParams);
// z is reflected at the surface (z >= 0). Filaments outside the area plus filament margin are
// removed. Then the releases due in [t, t + dt) join at the source, each advanced by the
// source's wind over the part of the step after its release time.
//
// Concentration at p: sum over filaments of Q / ((2 pi)^(3/2) R^3) exp(-|p - c|^2 / (2 R^2)),
// with filaments farther than cutoff_sigmas * R left out.
//
// Spatial index: consecutive groups of kGroup = 16 filaments (in release order) with
// their bounding boxes and the cut-off radius of their oldest (largest) member. Filaments
// released a few seconds apart travel together, so a group's box is a few metres wide; a
// query visits only the groups whose box, grown by that radius, holds the point. Rebuilding it
// is one pass of min/max over the positions (no sort, no scatter), done at the first query
// after a step; a uniform cell grid would cost a counting sort per step. Queries are const but
// may rebuild that index: one FilamentField is not for concurrent use (one model per run, one
// thread per model).
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "host_sim/plume/environment.hpp"
#include "host_sim/plume/fast_normal.hpp"
#include "host_sim/plume/plume_params.hpp"
#include "host_sim/plume/wind_field.hpp"
#include "host_sim/random/rng.hpp"

namespace cpt::sim {

class FilamentField final : public ChemicalField {
 public:
  FilamentField(const PlumeParams& params, std::uint64_t run_seed);

  // Moves the filaments from t_s (the wind as given) to t_s + dt_s, removes those outside and
  // releases those due. t_s must be this field's time_s().
  void step(const WindGridView& wind, double dt_s);

  double time_s() const { return t_; }
  std::size_t size() const { return n_; }
  std::span<const float> x() const { return {x_.data(), n_}; }
  std::span<const float> y() const { return {y_.data(), n_}; }
  std::span<const float> z() const { return {z_.data(), n_}; }
  std::span<const double> release_time_s() const { return {birth_.data(), n_}; }
  double r_sq_m2(std::size_t i) const;  // R^2 of filament i now

  // Total releases so far, and those lost because the arrays were full.
  std::uint64_t released() const { return released_; }
  std::uint64_t dropped_releases() const { return dropped_; }
  std::uint64_t removed() const { return removed_; }

  double concentration_at(double x_m, double y_m, double z_m) const override;
  // The same sum over every filament without the index, with or without the cut-off (tests).
  double concentration_brute_force(double x_m, double y_m, double z_m, bool cut_off) const;
  // Filaments whose data the last concentration_at() looked at (for tests of the index).
  std::size_t last_query_candidates() const { return last_candidates_; }

 private:
  void release(const WindGridView& wind, double t0, double dt);
  void append(float x, float y, float z, double birth);
  void compact();
  void build_index() const;

  PlumeParams params_;
  std::size_t cap_;
  std::size_t n_ = 0;
  double t_ = 0.0;
  std::vector<float> x_, y_, z_;
  std::vector<double> birth_;
  std::vector<float> noise_;  // scratch: 3 blocks of padded(cap_) normals
  FastNormal normal_;
  Xoshiro256pp release_rng_;
  std::uint64_t next_regular_ = 0;  // index of the next regular release (time k / rate)
  double next_poisson_s_ = 0.0;     // time of the next Poisson release
  std::uint64_t released_ = 0;
  std::uint64_t dropped_ = 0;
  std::uint64_t removed_ = 0;
  float xmin_, xmax_, ymin_, ymax_;
  float sigma_xy_;  // m / sqrt(s)
  float sigma_z_;

  // Spatial index (rebuilt lazily): per group, its box and squared cut-off radius.
  static constexpr std::size_t kGroup = 16;
  mutable bool index_valid_ = false;
  mutable std::size_t groups_ = 0;
  mutable std::vector<float> gx0_, gx1_, gy0_, gy1_, gz0_, gz1_, gcut2_;
  mutable std::size_t last_candidates_ = 0;
};

}  // namespace cpt::sim
