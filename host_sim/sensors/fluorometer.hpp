#pragma once
// A fluorometer (the dye plume's chemical sensor) mounted on the vehicle.
//
//   * it sees the concentration of the ChemicalField at its own position: `offset_forward_m`
//     ahead of the vehicle's origin along the heading, at the vehicle's depth plus
//     `offset_down_m`;
//   * its optics and flow cell respond as a first-order lag with `time_constant_s`, integrated
//     every physics step with the exact discretisation (the concentration held over the step);
//   * it reports at `sample_rate_hz`; each report adds white Gaussian noise of
//     `noise_std` (sensor units) and is clamped to [0, full_scale] (a real instrument neither
//     reads negative after blank subtraction nor beyond its range);
//   * a report is lost (valid = false, concentration NaN) with `dropout_probability`.
#include <cstdint>
#include <optional>

#include "hal/chemical_sensor.hpp"
#include "host_sim/plume/environment.hpp"
#include "host_sim/random/rng.hpp"
#include "host_sim/sensors/sample_clock.hpp"
#include "host_sim/vehicle/vehicle.hpp"

namespace cpt::sim {

struct FluorometerParams {
  double sample_rate_hz = 10.0;     // typical for an AUV-mounted fluorometer (assumed)
  double time_constant_s = 0.5;     // first-order response of the flow cell (assumed)
  double noise_std = 0.0;           // sensor units; 0: noise-free (the paper's binary sensor)
  double full_scale = 1.0e12;       // upper end of the range, sensor units
  double offset_forward_m = 0.6;    // nose-mounted, ahead of the centre of buoyancy
  double offset_down_m = 0.0;
  double dropout_probability = 0.0; // per report

  // Throws std::invalid_argument naming the field.
  void validate() const;
};

class Fluorometer {
 public:
  // noise_seed and dropout_seed come from stream_seed(run, kChemicalSensorNoise) and
  // stream_seed(run, kSensorDropouts, kFluorometerDropoutIndex).
  Fluorometer(const FluorometerParams& params, std::uint64_t noise_seed,
              std::uint64_t dropout_seed);

  // Call once per physics step, after the vehicle and the environment have advanced to now_us
  // (dt_s after the previous call). The first call initialises the lag to the concentration
  // then seen (the instrument has been in that water long enough).
  void update(std::uint64_t now_us, double dt_s, const VehicleTruth& vehicle,
              const ChemicalField& chemistry);

  // The newest report, if any.
  const std::optional<hal::ChemicalSample>& latest() const { return latest_; }
  // The lagged, noise-free signal inside the instrument (truth, for tests and plots).
  double lagged_concentration() const { return lagged_; }
  // Where the sensor is for a vehicle state.
  static hal::Vec2 sensor_position(const FluorometerParams& p, const VehicleTruth& v);

 private:
  FluorometerParams params_;
  SampleClock clock_;
  Xoshiro256pp noise_;
  Xoshiro256pp dropouts_;
  bool started_ = false;
  double lagged_ = 0.0;
  std::optional<hal::ChemicalSample> latest_;
};

inline constexpr std::uint64_t kFluorometerDropoutIndex = 0;
inline constexpr std::uint64_t kDvlDropoutIndex = 1;
inline constexpr std::uint64_t kNavigationDropoutIndex = 2;

}  // namespace cpt::sim
