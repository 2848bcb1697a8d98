#pragma once
// A Doppler velocity log as on the field vehicle: each ping (at `ping_rate_hz`, 2-3 Hz)
// measures the vehicle's velocity over the bottom (bottom track) and relative to a water layer
// `water_layer_range_m` below it (water track). The flow over ground is their difference:
//
//   bottom = ground velocity + n_b,   water = ground velocity - current(layer) + n_w
//   => bottom - water = current(layer) + n_b - n_w.
//
// The noise is white, Gaussian and independent per axis in the instrument (body) frame; the
// back end rotates both velocities to the world frame with the vehicle's compass heading at
// the ping (the HAL's DvlSample is in the world frame): the true heading plus a constant
// compass bias, `compass_bias_rad` (the scenario's navigation.heading_bias_deg), which so turns
// both velocities, and the flow over ground with them, by the bias. The plume's flow field is depth-uniform, so the
// layer's current is the current at the vehicle's horizontal position. Each track of a ping
// is lost independently with `dropout_probability` (valid = false, values NaN).
#include <cstdint>
#include <optional>

#include "hal/flow_sensor.hpp"
#include "host_sim/plume/environment.hpp"
#include "host_sim/random/rng.hpp"
#include "host_sim/sensors/sample_clock.hpp"
#include "host_sim/vehicle/vehicle.hpp"

namespace cpt::sim {

struct DvlParams {
  double ping_rate_hz = 2.5;             // the field vehicle's DVL pings at 2-3 Hz
  double bottom_noise_std_mps = 0.01;    // per axis; a 1.2 MHz DVL's single-ping precision (assumed)
  double water_noise_std_mps = 0.02;     // per axis; water track is noisier than bottom track (assumed)
  // The reference layer, 2 m from the transducer. Kept for the field DVL's configuration; no
  // effect in the simulator, whose current is depth-uniform.
  double water_layer_range_m = 2.0;
  double dropout_probability = 0.0;      // per track and ping (0: never lost)

  // Throws std::invalid_argument naming the field.
  void validate() const;
};

class Dvl {
 public:
  Dvl(const DvlParams& params, std::uint64_t noise_seed, std::uint64_t dropout_seed,
      double compass_bias_rad = 0.0);

  // Call once per physics step, after the vehicle and the environment have advanced to now_us.
  void update(std::uint64_t now_us, const VehicleTruth& vehicle, const FlowField& flow);
  const std::optional<hal::DvlSample>& latest() const { return latest_; }

 private:
  DvlParams params_;
  double compass_bias_rad_;
  SampleClock clock_;
  Xoshiro256pp noise_;
  Xoshiro256pp dropouts_;
  std::optional<hal::DvlSample> latest_;
};

}  // namespace cpt::sim
