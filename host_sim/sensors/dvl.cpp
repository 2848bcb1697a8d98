#include "host_sim/sensors/dvl.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "host_sim/sensors/compass.hpp"

namespace cpt::sim {
namespace {

void require(bool ok, const char* field, const char* rule) {
  if (!ok) throw std::invalid_argument(std::string("DvlParams.") + field + " must be " + rule);
}

// Body-frame vector to world frame with heading psi.
hal::Vec2 to_world(double psi, double fwd, double port) {
  const double c = std::cos(psi), s = std::sin(psi);
  return {c * fwd - s * port, s * fwd + c * port};
}

}  // namespace

void DvlParams::validate() const {
  // At least one ping in 1000 s (T_max); above the physics rate WorldConfig refuses it.
  require(ping_rate_hz >= 0.001 && ping_rate_hz <= 100.0, "ping_rate_hz", "in [0.001, 100]");
  require(bottom_noise_std_mps >= 0.0 && bottom_noise_std_mps <= 10.0, "bottom_noise_std_mps",
          "in [0, 10]");
  require(water_noise_std_mps >= 0.0 && water_noise_std_mps <= 10.0, "water_noise_std_mps",
          "in [0, 10]");
  require(water_layer_range_m >= 0.0 && water_layer_range_m <= 100.0, "water_layer_range_m",
          "in [0, 100]");
  require(dropout_probability >= 0.0 && dropout_probability <= 1.0, "dropout_probability",
          "in [0, 1]");
}

Dvl::Dvl(const DvlParams& params, std::uint64_t noise_seed, std::uint64_t dropout_seed,
         double compass_bias_rad)
    : params_((params.validate(), params)),
      compass_bias_rad_((require(std::isfinite(compass_bias_rad), "compass bias", "finite"),
                         compass_bias_rad)),
      clock_(params.ping_rate_hz, "DvlParams.ping_rate_hz"),
      noise_(noise_seed),
      dropouts_(dropout_seed) {}

void Dvl::update(std::uint64_t now_us, const VehicleTruth& vehicle, const FlowField& flow) {
  if (!clock_.due(now_us)) return;
  // The compass heading the body-frame velocities are rotated with.
  const double psi = compass_bias_rad_ == 0.0 ? vehicle.heading_rad
                                              : vehicle.heading_rad + compass_bias_rad_;
  const hal::Vec2 current =
      finite_velocity_at(flow, vehicle.position_m.x, vehicle.position_m.y, "Dvl");
  // Velocity through the water from the vehicle, over ground with the current at the ping.
  const hal::Vec2 relative = vehicle.water_velocity_mps;
  const hal::Vec2 ground = relative + current;
  // Both as the instrument reports them, rotated with the biased compass.
  const hal::Vec2 ground_seen = seen_through_compass(ground, compass_bias_rad_);
  const hal::Vec2 relative_seen = seen_through_compass(relative, compass_bias_rad_);
  // Four normals per ping, always drawn, so the stream does not depend on the dropouts.
  const double nb_f = noise_.normal(), nb_p = noise_.normal();
  const double nw_f = noise_.normal(), nw_p = noise_.normal();
  const bool bottom_lost = params_.dropout_probability > 0.0 &&
                           dropouts_.uniform() < params_.dropout_probability;
  const bool water_lost = params_.dropout_probability > 0.0 &&
                          dropouts_.uniform() < params_.dropout_probability;
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  hal::DvlSample s;
  s.time_us = now_us;
  s.bottom_valid = !bottom_lost;
  s.water_valid = !water_lost;
  s.bottom_velocity_mps =
      bottom_lost ? hal::Vec2{kNaN, kNaN}
                  : ground_seen + to_world(psi, params_.bottom_noise_std_mps * nb_f,
                                           params_.bottom_noise_std_mps * nb_p);
  s.water_velocity_mps =
      water_lost ? hal::Vec2{kNaN, kNaN}
                 : relative_seen + to_world(psi, params_.water_noise_std_mps * nw_f,
                                            params_.water_noise_std_mps * nw_p);
  latest_ = s;
}

}  // namespace cpt::sim
