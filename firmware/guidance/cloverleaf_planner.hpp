#pragma once
// The Reacquire-Plume cast: a cloverleaf centred on the LCDP. Each leaf runs out from the
// centre along its axis and back; the vehicle flies the turn at the far end at its own
// turning radius, so a leaf is a teardrop about two turning radii wide. A leaf must be longer
// than the turning radius (Kang et al. II.A: 10-15 m for a REMUS) or there is no room for
// that turn. The first leaf points down-flow, so that a vehicle which overshot the source
// re-crosses the plume behind it. The whole pattern is repeated N_re times.
//
// Leaf k (k = 0 .. leaves-1) has axis a_k = down-flow + k * 2 pi / leaves and two waypoints:
// centre + L * u(a_k), then centre. They are flown from k = first_leaf on, wrapping round.
#include <cstdint>

#include "hal/status.hpp"
#include "hal/vec2.hpp"

namespace cpt::guidance {

struct CloverleafParams {
  double leaf_length_m = 20.0;  // > turning radius (10-15 m for a REMUS, per the paper)
  std::uint8_t leaves = 4;
  std::uint8_t repetitions = 2;  // N_re: 2 or 3 in the paper's in-water tests
  // The leaf flown first, counted from the down-flow one (0 .. leaves-1). 0 flies the
  // down-flow leaf first (the vehicle that overshot the source re-crosses the plume at once);
  // 1 with 3 leaves starts with the two up-flow diagonals and flies the down-flow leaf last,
  // which loses less ground to the current when the plume was lost to one side.
  std::uint8_t first_leaf = 0;
  double turning_radius_m = 10.0;  // the vehicle's, for validation

  // leaves in [2, 8], repetitions in [1, 10], first_leaf < leaves, turning radius > 0, leaf
  // length > turning radius and at most 1000 m.
  hal::Status validate() const;
};

class CloverleafPlanner {
 public:
  static constexpr unsigned kWaypointsPerLeaf = 2;  // the far end, then the centre

  hal::Status configure(const CloverleafParams& params);

  // Starts a new cast around `centre_m`, the first leaf toward `downflow_rad`.
  void start(hal::Vec2 centre_m, double downflow_rad);

  // The waypoint to steer to now; kNoData once the pattern is complete.
  hal::Status current(hal::Vec2& waypoint_m) const;
  // Moves on to the next waypoint (call when the current one is reached).
  void advance();
  bool done() const { return index_ >= total(); }
  std::uint16_t index() const { return index_; }
  std::uint16_t total() const {
    return static_cast<std::uint16_t>(kWaypointsPerLeaf * params_.leaves * params_.repetitions);
  }
  const CloverleafParams& params() const { return params_; }

 private:
  CloverleafParams params_{};
  hal::Vec2 centre_m_{};
  double downflow_rad_ = 0.0;
  std::uint16_t index_ = 0;
  bool started_ = false;
};

}  // namespace cpt::guidance
