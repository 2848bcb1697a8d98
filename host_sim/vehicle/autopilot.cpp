#include "host_sim/vehicle/autopilot.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "firmware/sensing/angle.hpp"

namespace cpt::sim {

HeadingAutopilot::HeadingAutopilot(const VehicleParams& p, const DerivedVehicle& d)
    : kp_(d.heading_kp),
      kd_(d.heading_kd),
      max_rudder_rad_(d.max_rudder_rad),
      cruise_mps_(p.cruise_speed_mps) {}

double HeadingAutopilot::rudder_demand(double setpoint_rad, double heading_rad,
                                       double yaw_rate_rad_s, double surge_mps) const {
  // Below half of cruise the schedule stops growing: the rudder has little authority there.
  const double u = std::max(surge_mps, 0.5 * cruise_mps_);
  const double schedule = (cruise_mps_ / u) * (cruise_mps_ / u);
  const double error = sensing::normalize_angle_rad(setpoint_rad - heading_rad);
  const double demand = schedule * (kp_ * error - kd_ * yaw_rate_rad_s);
  return std::clamp(demand, -max_rudder_rad_, max_rudder_rad_);
}

SpeedAutopilot::SpeedAutopilot(const VehicleParams& p, const DerivedVehicle& d)
    : kp_(d.speed_kp), ki_(d.speed_ki), x_uu_(p.X_uu_kg_per_m), max_thrust_n_(d.max_thrust_n) {}

double SpeedAutopilot::thrust_demand(double setpoint_mps, double surge_mps, double dt_s) {
  const double feed_forward = -x_uu_ * std::abs(setpoint_mps) * setpoint_mps;
  const double error = setpoint_mps - surge_mps;
  const double unclamped = feed_forward + kp_ * error + integral_n_;
  // Clamping anti-windup: integrate only when that does not push further into a limit.
  const bool high = unclamped >= max_thrust_n_ && error > 0.0;
  const bool low = unclamped <= 0.0 && error < 0.0;
  if (!high && !low) integral_n_ += ki_ * error * dt_s;
  return std::clamp(feed_forward + kp_ * error + integral_n_, 0.0, max_thrust_n_);
}

DepthAutopilot::DepthAutopilot(const VehicleParams& p)
    : time_constant_s_(p.depth_time_constant_s),
      max_rate_mps_(p.max_depth_rate_mps),
      max_depth_m_(p.max_depth_m) {}

double DepthAutopilot::step(double setpoint_m, double depth_m, double dt_s) const {
  const double target = std::clamp(setpoint_m, 0.0, max_depth_m_);
  // Exact first-order step, then the rate limit.
  const double alpha = time_constant_s_ > 0.0 ? 1.0 - std::exp(-dt_s / time_constant_s_) : 1.0;
  const double change = std::clamp(alpha * (target - depth_m), -max_rate_mps_ * dt_s,
                                   max_rate_mps_ * dt_s);
  return depth_m + change;
}

}  // namespace cpt::sim
