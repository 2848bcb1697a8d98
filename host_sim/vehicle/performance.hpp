#pragma once
// Measured performance of a parameter set: the manoeuvres a trials engineer would run, on the
// full nonlinear model with no current. Used by `cpt-sim vehicle-check` and by the tests.
#include <vector>

#include "hal/vec2.hpp"
#include "host_sim/vehicle/vehicle_params.hpp"

namespace cpt::sim {

// Sampling of the manoeuvres (the scenario's physics step).
inline constexpr double kPerformanceDt_s = 0.01;

struct TurnMeasurement {
  double rudder_rad = 0.0;        // the constant rudder held
  double radius_m = 0.0;          // least-squares circle through the steady part of the track
  double fit_rms_m = 0.0;         // how far the track is from that circle
  double surge_mps = 0.0;         // steady values in the turn
  double sway_mps = 0.0;
  double yaw_rate_rad_s = 0.0;
  double drift_angle_rad = 0.0;   // heading minus course over ground (bow in: same sign as r)
  double period_s = 0.0;          // time for one full turn
  hal::Vec2 centre_m;
};

// Constant rudder (full, or `rudder_rad` when given), speed autopilot holding cruise, no
// current. rudder_sign +1 turns to port, -1 to starboard.
TurnMeasurement measure_turn(const VehicleParams& p, double rudder_sign = 1.0);
TurnMeasurement measure_turn_with_rudder(const VehicleParams& p, double rudder_rad);

// Full thrust straight ahead until the speed settles.
double measure_top_speed_mps(const VehicleParams& p);

struct StepResponse {
  double initial = 0.0;
  double target = 0.0;
  double rise_time_s = 0.0;      // 10 % to 90 % of the step; NaN when 90 % is never reached
  double overshoot = 0.0;        // beyond the target, in the step's units (>= 0)
  double overshoot_pct = 0.0;    // of the step size
  // The last time outside the band; NaN when the run ends outside it (not settled within
  // the run: its length would only be the window's).
  double settling_time_s = 0.0;
  double settling_band = 0.0;    // +- band around the target
  double final_error = 0.0;      // at the end of the run
  std::vector<double> samples;   // the response every 0.1 s, for plots and tests
};

// Heading step of `step_rad` at cruise; band 2 % of the step.
StepResponse measure_heading_step(const VehicleParams& p, double step_rad, double duration_s = 60.0);
// Speed step from `from_mps` (steady) to `to_mps`; band 2 % of the step.
StepResponse measure_speed_step(const VehicleParams& p, double from_mps, double to_mps,
                                double duration_s = 60.0);
// Depth step from the surface to `depth_m` at cruise; band 2 % of the step.
StepResponse measure_depth_step(const VehicleParams& p, double depth_m, double duration_s = 90.0);

// Least-squares (Kasa) circle through points; returns {centre, radius, rms residual}.
struct CircleFit {
  hal::Vec2 centre_m;
  double radius_m = 0.0;
  double rms_m = 0.0;
};
CircleFit fit_circle(const std::vector<hal::Vec2>& points);

}  // namespace cpt::sim
