#include "host_sim/sensors/fluorometer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "host_sim/text/shortest_number.hpp"

namespace cpt::sim {
namespace {

void require(bool ok, const char* field, const char* rule) {
  if (!ok) throw std::invalid_argument(std::string("FluorometerParams.") + field + " must be " + rule);
}

}  // namespace

void FluorometerParams::validate() const {
  // At least one report in 1000 s (T_max); above the physics rate WorldConfig refuses it.
  require(sample_rate_hz >= 0.001 && sample_rate_hz <= 1000.0, "sample_rate_hz",
          "in [0.001, 1000]");
  require(time_constant_s >= 0.0 && time_constant_s <= 100.0, "time_constant_s", "in [0, 100]");
  require(noise_std >= 0.0 && std::isfinite(noise_std), "noise_std", ">= 0 and finite");
  require(full_scale > 0.0 && std::isfinite(full_scale), "full_scale", "> 0 and finite");
  require(std::isfinite(offset_forward_m) && std::abs(offset_forward_m) <= 10.0,
          "offset_forward_m", "in [-10, 10]");
  require(std::isfinite(offset_down_m) && std::abs(offset_down_m) <= 10.0, "offset_down_m",
          "in [-10, 10]");
  require(dropout_probability >= 0.0 && dropout_probability <= 1.0, "dropout_probability",
          "in [0, 1]");
}

Fluorometer::Fluorometer(const FluorometerParams& params, std::uint64_t noise_seed,
                         std::uint64_t dropout_seed)
    : params_((params.validate(), params)),
      clock_(params.sample_rate_hz, "FluorometerParams.sample_rate_hz"),
      noise_(noise_seed),
      dropouts_(dropout_seed) {}

hal::Vec2 Fluorometer::sensor_position(const FluorometerParams& p, const VehicleTruth& v) {
  return v.position_m +
         p.offset_forward_m * hal::Vec2{std::cos(v.heading_rad), std::sin(v.heading_rad)};
}

void Fluorometer::update(std::uint64_t now_us, double dt_s, const VehicleTruth& vehicle,
                         const ChemicalField& chemistry) {
  const hal::Vec2 at = sensor_position(params_, vehicle);
  const double seen =
      chemistry.concentration_at(at.x, at.y, vehicle.depth_m + params_.offset_down_m);
  // The lag would keep a NaN or an infinity for the rest of the run, reported as valid: the
  // field is broken, which is the simulator's fault, so say so instead of sensing it.
  if (!std::isfinite(seen)) {
    throw std::runtime_error("Fluorometer: the chemical field's concentration at (" +
                             shortest_number(at.x) + ", " + shortest_number(at.y) +
                             ") is not finite");
  }
  if (!started_) {
    lagged_ = seen;
    started_ = true;
  } else {
    const double tau = params_.time_constant_s;
    if (tau > 0.0) {
      lagged_ += (1.0 - std::exp(-dt_s / tau)) * (seen - lagged_);
    } else {
      lagged_ = seen;  // no lag
    }
  }
  if (!clock_.due(now_us)) return;
  // Draw both streams on every report so that one purpose never shifts the other.
  const double noise = params_.noise_std > 0.0 ? params_.noise_std * noise_.normal() : 0.0;
  const bool lost = params_.dropout_probability > 0.0 &&
                    dropouts_.uniform() < params_.dropout_probability;
  hal::ChemicalSample s;
  s.time_us = now_us;
  s.valid = !lost;
  s.concentration = lost ? std::numeric_limits<double>::quiet_NaN()
                         : std::clamp(lagged_ + noise, 0.0, params_.full_scale);
  latest_ = s;
}

}  // namespace cpt::sim
