#pragma once
// The vehicle computer's navigation solution as the payload receives it (a DVL-aided
// dead-reckoning INS): at `rate_hz`, truth plus
//
//   position: dead reckoning's turn by the compass bias + drift(t) + white noise
//             (position_noise_std_m per axis); dead reckoning integrates the DVL's velocities
//             rotated with the compass, so a compass bias turns the whole navigated track by
//             the bias about where navigation began (the first report's true position: home);
//             with dead_reckoning false (a position-aided INS) the bias does not reach it
//             drift(t) = drift_velocity_mps * t + random walk with
//             drift_random_walk_m_per_sqrt_s (per axis: variance grows as sigma^2 t)
//   heading:  heading_bias_rad + white noise (heading_noise_std_rad), wrapped
//   depth:    white noise (depth_noise_std_m); a pressure sensor does not drift
//
// The random walk is advanced at each report by the time since the previous one, so its
// statistics do not depend on the physics step. A report is lost (valid = false) with
// `dropout_probability` (values NaN); the drift keeps growing underneath.
#include <cstdint>
#include <optional>

#include "hal/navigation_source.hpp"
#include "host_sim/random/rng.hpp"
#include "host_sim/sensors/sample_clock.hpp"
#include "host_sim/vehicle/vehicle.hpp"

namespace cpt::sim {

struct NavigationParams {
  double rate_hz = 10.0;                          // vehicle computer's navigation broadcast
  double position_noise_std_m = 0.1;              // per axis (assumed)
  double drift_random_walk_m_per_sqrt_s = 0.02;   // ~0.6 m (1 sigma) after 1000 s (assumed)
  hal::Vec2 drift_velocity_mps{};                 // systematic drift, e.g. a DVL scale error
  double heading_noise_std_rad = 0.0087;          // 0.5 deg (assumed)
  // The compass's bias: it turns the navigated track about its start (see above), and it is
  // also what the DVL's velocities are rotated to the world frame with and what the vehicle's
  // heading autopilot holds (World passes it to both), so it turns the measured flow and the
  // vehicle's course. The white heading noise is the navigation solution's alone.
  double heading_bias_rad = 0.0;
  double depth_noise_std_m = 0.02;                // (assumed)
  // true: the position is dead-reckoned from where navigation began, so the compass bias turns
  // it (above); false: it is aided by fixes that do not go through the compass (USBL, LBL),
  // and only the drift and the noise reach it.
  bool dead_reckoning = true;
  double dropout_probability = 0.0;               // per report

  // Throws std::invalid_argument naming the field.
  void validate() const;
};

class NavigationModel {
 public:
  NavigationModel(const NavigationParams& params, std::uint64_t noise_seed,
                  std::uint64_t dropout_seed);

  // Call once per physics step, after the vehicle has advanced to now_us.
  void update(std::uint64_t now_us, const VehicleTruth& vehicle);
  const std::optional<hal::NavigationSample>& latest() const { return latest_; }
  // The accumulated drift (truth, for tests and plots).
  hal::Vec2 drift_m() const { return drift_m_; }

 private:
  // The true position as dead reckoning with the compass bias places it (no drift, no noise).
  hal::Vec2 dead_reckoned(hal::Vec2 true_position_m) const;

  NavigationParams params_;
  SampleClock clock_;
  Xoshiro256pp noise_;
  Xoshiro256pp dropouts_;
  hal::Vec2 drift_m_{};
  hal::Vec2 origin_m_{};  // where navigation began: the first report's true position
  bool has_origin_ = false;
  std::uint64_t last_report_us_ = 0;
  std::optional<hal::NavigationSample> latest_;
};

}  // namespace cpt::sim
