#include "host_sim/sensors/navigation.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "firmware/sensing/angle.hpp"
#include "host_sim/sensors/compass.hpp"

namespace cpt::sim {
namespace {

void require(bool ok, const char* field, const char* rule) {
  if (!ok) {
    throw std::invalid_argument(std::string("NavigationParams.") + field + " must be " + rule);
  }
}

bool in(double x, double lo, double hi) { return x >= lo && x <= hi; }

}  // namespace

void NavigationParams::validate() const {
  // At least one report in 1000 s (T_max); above the physics rate WorldConfig refuses it.
  require(rate_hz >= 0.001 && rate_hz <= 1000.0, "rate_hz", "in [0.001, 1000]");
  require(in(position_noise_std_m, 0.0, 1000.0), "position_noise_std_m", "in [0, 1000]");
  require(in(drift_random_walk_m_per_sqrt_s, 0.0, 100.0), "drift_random_walk_m_per_sqrt_s",
          "in [0, 100]");
  require(is_finite(drift_velocity_mps) && norm(drift_velocity_mps) <= 10.0,
          "drift_velocity_mps", "finite, at most 10 m/s");
  require(in(heading_noise_std_rad, 0.0, 3.2), "heading_noise_std_rad", "in [0, 3.2]");
  require(in(heading_bias_rad, -3.2, 3.2), "heading_bias_rad", "in [-3.2, 3.2]");
  require(in(depth_noise_std_m, 0.0, 100.0), "depth_noise_std_m", "in [0, 100]");
  require(in(dropout_probability, 0.0, 1.0), "dropout_probability", "in [0, 1]");
}

NavigationModel::NavigationModel(const NavigationParams& params, std::uint64_t noise_seed,
                                 std::uint64_t dropout_seed)
    : params_((params.validate(), params)),
      clock_(params.rate_hz, "NavigationParams.rate_hz"),
      noise_(noise_seed),
      dropouts_(dropout_seed) {}

hal::Vec2 NavigationModel::dead_reckoned(hal::Vec2 true_position_m) const {
  const double b = params_.heading_bias_rad;
  if (b == 0.0 || !params_.dead_reckoning) return true_position_m;  // exactly as unbiased
  // Integrating velocities the compass turned by b turns the whole track by b about its start.
  return origin_m_ + seen_through_compass(true_position_m - origin_m_, b);
}

void NavigationModel::update(std::uint64_t now_us, const VehicleTruth& vehicle) {
  if (!clock_.due(now_us)) return;
  const double elapsed_s = static_cast<double>(now_us - last_report_us_) * 1e-6;
  last_report_us_ = now_us;
  // Drift: deterministic part plus a random walk over the elapsed time (sqrt(dt) scaling).
  const double walk = params_.drift_random_walk_m_per_sqrt_s * std::sqrt(elapsed_s);
  const double wx = noise_.normal(), wy = noise_.normal();
  drift_m_ = drift_m_ + elapsed_s * params_.drift_velocity_mps + hal::Vec2{walk * wx, walk * wy};
  const double px = noise_.normal(), py = noise_.normal();
  const double ph = noise_.normal(), pz = noise_.normal();
  const bool lost = params_.dropout_probability > 0.0 &&
                    dropouts_.uniform() < params_.dropout_probability;
  hal::NavigationSample s;
  s.time_us = now_us;
  s.valid = !lost;
  if (!has_origin_) {
    origin_m_ = vehicle.position_m;
    has_origin_ = true;
  }
  s.position_m = dead_reckoned(vehicle.position_m) + drift_m_ +
                 params_.position_noise_std_m * hal::Vec2{px, py};
  s.heading_rad = sensing::normalize_angle_rad(vehicle.heading_rad + params_.heading_bias_rad +
                                               params_.heading_noise_std_rad * ph);
  s.depth_m = vehicle.depth_m + params_.depth_noise_std_m * pz;
  if (lost) {
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    s.position_m = {kNaN, kNaN};
    s.heading_rad = kNaN;
    s.depth_m = kNaN;
  }
  latest_ = s;
}

}  // namespace cpt::sim
