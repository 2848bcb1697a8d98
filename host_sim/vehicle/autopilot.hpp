#pragma once
// The vehicle computer's own autopilots, which the payload's set-points drive:
//   * heading: PD on the wrapped heading error with yaw-rate feedback, gains placed on the
//     linearised sway-yaw-heading loop at cruise (DerivedVehicle), scheduled with (u_cruise/u)^2 as the rudder
//     force grows with u^2; the command saturates at the derived rudder limit;
//   * speed: thrust = drag feed-forward + PI, the zero placed on the linearised surge pole, with
//     clamping anti-windup at the thrust limits [0, max_thrust];
//   * depth: first order with a rate limit (the vertical plane is not modelled in 3-DOF).
#include "host_sim/vehicle/hydrodynamics.hpp"
#include "host_sim/vehicle/vehicle_params.hpp"

namespace cpt::sim {

class HeadingAutopilot {
 public:
  HeadingAutopilot(const VehicleParams& p, const DerivedVehicle& d);
  // Rudder demand for a heading set-point, from the heading, yaw rate and surge speed.
  double rudder_demand(double setpoint_rad, double heading_rad, double yaw_rate_rad_s,
                       double surge_mps) const;

 private:
  double kp_, kd_, max_rudder_rad_, cruise_mps_;
};

class SpeedAutopilot {
 public:
  SpeedAutopilot(const VehicleParams& p, const DerivedVehicle& d);
  // Thrust demand; integrates the error over dt_s.
  double thrust_demand(double setpoint_mps, double surge_mps, double dt_s);
  void reset(double integral_n = 0.0) { integral_n_ = integral_n; }

 private:
  double kp_, ki_, x_uu_, max_thrust_n_;
  double integral_n_ = 0.0;  // the integral term, in newtons
};

class DepthAutopilot {
 public:
  explicit DepthAutopilot(const VehicleParams& p);
  // The depth after dt_s, moving toward the set-point.
  double step(double setpoint_m, double depth_m, double dt_s) const;

 private:
  double time_constant_s_, max_rate_mps_, max_depth_m_;
};

}  // namespace cpt::sim
