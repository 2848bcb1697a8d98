#pragma once
// The simulated AUV: the 3-DOF hydrodynamics (hydrodynamics.hpp), its actuators (a rate-limited
// rudder, a first-order thruster) and its own autopilots (autopilot.hpp), moving through water
// that itself moves:
//
//   d/dt [x, y] = R(psi) [u, v] + current(x, y),   d/dt psi = r
//
// where [u, v, r] is the velocity relative to the water. The current is read from the
// environment's FlowField at each Runge-Kutta stage position, so the vehicle is carried by
// the same flow that carries the plume's filaments. The velocity relative to the water is
// unaffected by a uniform current (the current's own accelerations are neglected, as in
// Fossen's irrotational, slowly varying current model).
#include <Eigen/Dense>
#include <cstdint>
#include <optional>

#include "hal/vec2.hpp"
#include "host_sim/plume/environment.hpp"
#include "host_sim/vehicle/autopilot.hpp"
#include "host_sim/vehicle/hydrodynamics.hpp"
#include "host_sim/vehicle/vehicle_params.hpp"

namespace cpt::sim {

struct VehiclePose {
  hal::Vec2 position_m;      // world frame
  double heading_rad = 0.0;  // counter-clockwise from +x
  double depth_m = 0.0;      // positive down
  double surge_mps = 0.0;    // initial speed through the water (straight ahead, steady)
};

// Ground truth of the vehicle, what the sensor models observe.
struct VehicleTruth {
  hal::Vec2 position_m;
  double heading_rad = 0.0;         // wrapped to (-pi, pi]
  double depth_m = 0.0;
  double surge_mps = 0.0;           // u, relative to the water
  double sway_mps = 0.0;            // v, relative to the water
  double yaw_rate_rad_s = 0.0;      // r
  hal::Vec2 water_velocity_mps;     // R(psi) [u, v]: velocity relative to the water, world
  hal::Vec2 current_mps;            // the water's velocity over ground at the vehicle
  hal::Vec2 ground_velocity_mps;    // water_velocity + current
  hal::Vec2 water_track_m;          // integral of water_velocity since the start
  double rudder_rad = 0.0;
  double thrust_n = 0.0;
};

// The set-points of the vehicle's autopilots (fed by the payload's VehicleCommand).
struct VehicleSetpoint {
  double heading_rad = 0.0;
  double speed_mps = 0.0;
  double depth_m = 0.0;
};

class Vehicle {
 public:
  // Validates the parameters (std::invalid_argument naming the field). The set-point starts
  // as the initial pose: hold heading, speed and depth.
  explicit Vehicle(const VehicleParams& params, const VehiclePose& initial = {});

  // Set-points are clamped to what the vehicle can do: speed to [0, max_speed], depth to
  // [0, max_depth]; the heading is wrapped. Non-finite values are ignored (kept as before).
  void set_setpoint(const VehicleSetpoint& sp);
  const VehicleSetpoint& setpoint() const { return setpoint_; }

  // Bypasses an autopilot, for tests and vehicle-check: a fixed rudder angle (clamped to the
  // derived limit) or thrust (clamped to [0, max_thrust]); std::nullopt gives control back.
  void override_rudder(std::optional<double> rudder_rad);
  void override_thrust(std::optional<double> thrust_n);

  // Advances dt_s seconds through `flow` (the flow field at the start of the step).
  void step(double dt_s, const FlowField& flow);

  // Re-reads the current at the vehicle's position (after the environment has advanced), so
  // truth() describes one instant.
  void refresh_current(const FlowField& flow);

  VehicleTruth truth() const;
  const VehicleParams& params() const { return params_; }
  const DerivedVehicle& derived() const { return derived_; }
  const Hydrodynamics& hydrodynamics() const { return hydro_; }
  // The heading without wrapping (turns add up), for measuring turns.
  double unwrapped_heading_rad() const { return state_(5); }

 private:
  using State = Eigen::Matrix<double, 8, 1>;  // u v r x y psi wx wy
  State derivative(const State& s, const FlowField& flow) const;

  VehicleParams params_;
  DerivedVehicle derived_;
  Hydrodynamics hydro_;
  HeadingAutopilot heading_ap_;
  SpeedAutopilot speed_ap_;
  DepthAutopilot depth_ap_;
  VehicleSetpoint setpoint_;
  std::optional<double> rudder_override_;
  std::optional<double> thrust_override_;
  State state_ = State::Zero();
  double depth_m_ = 0.0;
  double rudder_rad_ = 0.0;
  double thrust_n_ = 0.0;
  hal::Vec2 current_mps_;  // at the end of the last step, for truth()
};

}  // namespace cpt::sim
