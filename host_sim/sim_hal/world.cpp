#include "host_sim/sim_hal/world.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "host_sim/random/rng.hpp"
#include "host_sim/text/shortest_number.hpp"

namespace cpt::sim {
namespace {

std::uint64_t dt_in_us(double dt_s) {
  if (!(dt_s >= 1e-6 && dt_s <= 1.0)) {
    throw std::invalid_argument("WorldConfig.dt_s must be in [1e-6, 1] s");
  }
  const double us = dt_s * 1e6;
  const double whole = std::round(us);
  if (std::abs(us - whole) > 1e-6 * whole) {
    throw std::invalid_argument("WorldConfig.dt_s must be a whole number of microseconds");
  }
  return static_cast<std::uint64_t>(whole);
}

const Environment& checked(const std::unique_ptr<Environment>& env) {
  if (!env) throw std::invalid_argument("World needs an environment");
  return *env;
}

// A sensor reports at most once a physics step (World::observe() asks each clock once), so
// a rate above 1/dt would silently be the physics rate instead.
void require_rate_fits(double rate_hz, const char* field, std::uint64_t dt_us) {
  const double physics_rate_hz = 1e6 / static_cast<double>(dt_us);
  if (rate_hz > physics_rate_hz * (1.0 + 1e-9)) {
    throw std::invalid_argument(std::string(field) + " (" + shortest_number(rate_hz) +
                                " Hz) must be at most the physics rate 1/dt_s (" +
                                shortest_number(physics_rate_hz) +
                                " Hz): a sensor reports at most once a physics step");
  }
}

}  // namespace

void WorldConfig::validate() const {
  const std::uint64_t dt_us = dt_in_us(dt_s);
  vehicle.validate();
  fluorometer.validate();
  dvl.validate();
  navigation.validate();
  require_rate_fits(fluorometer.sample_rate_hz, "FluorometerParams.sample_rate_hz", dt_us);
  require_rate_fits(dvl.ping_rate_hz, "DvlParams.ping_rate_hz", dt_us);
  require_rate_fits(navigation.rate_hz, "NavigationParams.rate_hz", dt_us);
  if (parameter_store_bytes == 0) {
    throw std::invalid_argument("WorldConfig.parameter_store_bytes must be > 0");
  }
}

World::World(std::unique_ptr<Environment> environment, const WorldConfig& config)
    : config_((config.validate(), config)),
      dt_us_(dt_in_us(config.dt_s)),
      dt_s_(static_cast<double>(dt_us_) * 1e-6),
      environment_((checked(environment), std::move(environment))),
      vehicle_(config.vehicle, config.initial_pose),
      fluorometer_(config.fluorometer,
                   stream_seed(config.seed, StreamPurpose::kChemicalSensorNoise),
                   stream_seed(config.seed, StreamPurpose::kSensorDropouts,
                               kFluorometerDropoutIndex)),
      dvl_(config.dvl, stream_seed(config.seed, StreamPurpose::kFlowSensorNoise),
           stream_seed(config.seed, StreamPurpose::kSensorDropouts, kDvlDropoutIndex),
           config.navigation.heading_bias_rad),
      navigation_(config.navigation, stream_seed(config.seed, StreamPurpose::kNavigationNoise),
                  stream_seed(config.seed, StreamPurpose::kSensorDropouts,
                              kNavigationDropoutIndex)),
      chemical_sensor_(fluorometer_),
      flow_sensor_(dvl_),
      navigation_source_(navigation_),
      command_sink_(vehicle_, config.navigation.heading_bias_rad),
      parameter_store_(config.parameter_store_bytes),
      mission_log_(config.mission_log_records),
      watchdog_(clock_) {
  // The sensors' first reports are at t = 0, before the firmware's first tick.
  vehicle_.refresh_current(environment_->flow());
  observe();
}

SimHal World::hal() {
  return SimHal{clock_,        chemical_sensor_, flow_sensor_, navigation_source_,
                command_sink_, parameter_store_, mission_log_, watchdog_};
}

void World::observe() {
  const VehicleTruth truth = vehicle_.truth();
  const std::uint64_t now = clock_.now_us();
  fluorometer_.update(now, dt_s_, truth, environment_->chemistry());
  chemical_sensor_.capture();
  dvl_.update(now, truth, environment_->flow());
  navigation_.update(now, truth);
}

void World::step() {
  vehicle_.step(dt_s_, environment_->flow());
  environment_->advance(dt_s_);
  vehicle_.refresh_current(environment_->flow());
  ++steps_;
  clock_.set(steps_ * dt_us_);
  observe();
  if (firmware_ != nullptr) firmware_->run_once(clock_.now_us());
  watchdog_.check(clock_.now_us());
}

void World::run_for(double seconds) {
  if (!(seconds >= 0.0) || !std::isfinite(seconds)) {
    throw std::invalid_argument("World::run_for: seconds must be finite and >= 0");
  }
  const auto n = static_cast<std::uint64_t>(std::ceil(seconds * 1e6 / static_cast<double>(dt_us_) - 1e-9));
  for (std::uint64_t i = 0; i < n; ++i) step();
}

}  // namespace cpt::sim
