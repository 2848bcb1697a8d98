#include "host_sim/vehicle/vehicle.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "firmware/sensing/angle.hpp"

namespace cpt::sim {

Vehicle::Vehicle(const VehicleParams& params, const VehiclePose& initial)
    : params_(params),
      derived_(derive_vehicle(params)),
      hydro_(params),
      heading_ap_(params, derived_),
      speed_ap_(params, derived_),
      depth_ap_(params) {
  const bool finite = is_finite(initial.position_m) && std::isfinite(initial.heading_rad) &&
                      std::isfinite(initial.depth_m) && std::isfinite(initial.surge_mps);
  if (!finite) throw std::invalid_argument("VehiclePose: every field must be finite");
  if (initial.surge_mps < 0.0 || initial.surge_mps > params.max_speed_mps) {
    throw std::invalid_argument("VehiclePose.surge_mps must be in [0, max_speed_mps]");
  }
  if (initial.depth_m < 0.0 || initial.depth_m > params.max_depth_m) {
    throw std::invalid_argument("VehiclePose.depth_m must be in [0, max_depth_m]");
  }
  state_(0) = initial.surge_mps;
  state_(3) = initial.position_m.x;
  state_(4) = initial.position_m.y;
  state_(5) = sensing::normalize_angle_rad(initial.heading_rad);
  depth_m_ = initial.depth_m;
  // Start in trim: the thrust that holds the initial speed, already spun up.
  thrust_n_ = -params.X_uu_kg_per_m * initial.surge_mps * initial.surge_mps;
  setpoint_ = {state_(5), initial.surge_mps, initial.depth_m};
}

void Vehicle::set_setpoint(const VehicleSetpoint& sp) {
  if (std::isfinite(sp.heading_rad)) {
    setpoint_.heading_rad = sensing::normalize_angle_rad(sp.heading_rad);
  }
  if (std::isfinite(sp.speed_mps)) {
    setpoint_.speed_mps = std::clamp(sp.speed_mps, 0.0, params_.max_speed_mps);
  }
  if (std::isfinite(sp.depth_m)) setpoint_.depth_m = std::clamp(sp.depth_m, 0.0, params_.max_depth_m);
}

void Vehicle::override_rudder(std::optional<double> rudder_rad) {
  if (rudder_rad) {
    rudder_override_ = std::clamp(*rudder_rad, -derived_.max_rudder_rad, derived_.max_rudder_rad);
  } else {
    rudder_override_.reset();
  }
}

void Vehicle::override_thrust(std::optional<double> thrust_n) {
  if (thrust_n) {
    thrust_override_ = std::clamp(*thrust_n, 0.0, derived_.max_thrust_n);
  } else {
    thrust_override_.reset();
    speed_ap_.reset(0.0);
  }
}

Vehicle::State Vehicle::derivative(const State& s, const FlowField& flow) const {
  const Eigen::Vector3d nu = s.head<3>();
  const Eigen::Vector3d nu_dot = hydro_.acceleration(nu, rudder_rad_, thrust_n_);
  const double c = std::cos(s(5)), sn = std::sin(s(5));
  const double wx = c * nu(0) - sn * nu(1);
  const double wy = sn * nu(0) + c * nu(1);
  const hal::Vec2 current = finite_velocity_at(flow, s(3), s(4), "Vehicle");
  State d;
  d << nu_dot, wx + current.x, wy + current.y, nu(2), wx, wy;
  return d;
}

void Vehicle::step(double dt_s, const FlowField& flow) {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) {
    throw std::invalid_argument("Vehicle::step: dt_s must be a positive finite number");
  }
  const double u = state_(0), r = state_(2), psi = state_(5);
  // Autopilots (or the overrides) decide the actuator demands from the state at the step start.
  const double rudder_demand = rudder_override_.value_or(
      heading_ap_.rudder_demand(setpoint_.heading_rad, sensing::normalize_angle_rad(psi), r, u));
  const double thrust_demand =
      thrust_override_.value_or(speed_ap_.thrust_demand(setpoint_.speed_mps, u, dt_s));
  // Actuators: a rate-limited rudder, a first-order thruster (exact discretisation); both are
  // held over the step.
  const double max_move = params_.rudder_rate_rad_s * dt_s;
  rudder_rad_ += std::clamp(rudder_demand - rudder_rad_, -max_move, max_move);
  const double tau = params_.thrust_time_constant_s;
  const double alpha = tau > 0.0 ? 1.0 - std::exp(-dt_s / tau) : 1.0;
  thrust_n_ += alpha * (thrust_demand - thrust_n_);

  // Classical fourth-order Runge-Kutta over the rigid-body state and the tracks.
  const State k1 = derivative(state_, flow);
  const State k2 = derivative(state_ + 0.5 * dt_s * k1, flow);
  const State k3 = derivative(state_ + 0.5 * dt_s * k2, flow);
  const State k4 = derivative(state_ + dt_s * k3, flow);
  state_ += (dt_s / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);

  depth_m_ = depth_ap_.step(setpoint_.depth_m, depth_m_, dt_s);
  current_mps_ = finite_velocity_at(flow, state_(3), state_(4), "Vehicle");
}

void Vehicle::refresh_current(const FlowField& flow) {
  current_mps_ = finite_velocity_at(flow, state_(3), state_(4), "Vehicle");
}

VehicleTruth Vehicle::truth() const {
  VehicleTruth t;
  t.position_m = {state_(3), state_(4)};
  t.heading_rad = sensing::normalize_angle_rad(state_(5));
  t.depth_m = depth_m_;
  t.surge_mps = state_(0);
  t.sway_mps = state_(1);
  t.yaw_rate_rad_s = state_(2);
  const double c = std::cos(state_(5)), s = std::sin(state_(5));
  t.water_velocity_mps = {c * state_(0) - s * state_(1), s * state_(0) + c * state_(1)};
  t.current_mps = current_mps_;
  t.ground_velocity_mps = t.water_velocity_mps + t.current_mps;
  t.water_track_m = {state_(6), state_(7)};
  t.rudder_rad = rudder_rad_;
  t.thrust_n = thrust_n_;
  return t;
}

}  // namespace cpt::sim
