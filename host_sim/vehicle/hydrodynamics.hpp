#pragma once
// The 3-DOF (surge, sway, yaw) equations of motion in Fossen's matrix form [F, ch. 7]:
//
//   M nu_r_dot + C(nu_r) nu_r + D(nu_r) nu_r = tau(nu_r, rudder, thrust)
//
// nu_r = [u, v, r] is the velocity relative to the water in the body frame (x forward,
// y port). With an irrotational current that varies slowly, the rigid-body and hydrodynamic
// terms are written in nu_r alone [F, sec. 10.3]; the ground velocity is R(psi) [u, v] plus
// the current at the vehicle's position (vehicle.hpp).
//
//   M     = M_RB + M_A, symmetric positive definite
//   C     = C_RB(nu_r) + C_A(nu_r), skew-symmetric (so it does no work)
//   D nu  = minus (body/fin lift + cross-flow and axial drag), see vehicle_params.hpp
//   tau   = [thrust, Y_uu_delta u|u| delta, N_uu_delta u|u| delta]
#include <Eigen/Dense>

#include "host_sim/vehicle/vehicle_params.hpp"

namespace cpt::sim {

class Hydrodynamics {
 public:
  // Does not validate: VehicleParams::validate() uses this class to check feasibility.
  explicit Hydrodynamics(const VehicleParams& p);

  const Eigen::Matrix3d& mass_matrix() const { return m_; }
  const Eigen::Matrix3d& inverse_mass_matrix() const { return m_inv_; }
  // C_RB(nu) + C_A(nu).
  Eigen::Matrix3d coriolis(const Eigen::Vector3d& nu) const;
  // D(nu) nu: the damping and lift forces with their sign flipped (Fossen's convention).
  Eigen::Vector3d damping(const Eigen::Vector3d& nu) const;
  // tau: thruster force along x and the rudder's side force and yaw moment.
  Eigen::Vector3d control(const Eigen::Vector3d& nu, double rudder_rad, double thrust_n) const;
  // The net force tau - C nu - D nu.
  Eigen::Vector3d net_force(const Eigen::Vector3d& nu, double rudder_rad, double thrust_n) const;
  // nu_dot = M^-1 (tau - C nu - D nu).
  Eigen::Vector3d acceleration(const Eigen::Vector3d& nu, double rudder_rad,
                               double thrust_n) const;

 private:
  VehicleParams p_;
  Eigen::Matrix3d m_;
  Eigen::Matrix3d m_inv_;
};

// Constants that follow from the parameters: the derived actuator limits, the steady turn
// that defines the rudder limit, the linearised yaw dynamics at cruise and the autopilot
// gains placed on them.
struct DerivedVehicle {
  double max_thrust_n = 0.0;          // drag at max_speed_mps: the top speed is max_speed_mps
  double cruise_thrust_n = 0.0;       // drag at cruise_speed_mps, straight ahead
  double max_rudder_rad = 0.0;        // steady turn of radius min_turn_radius_m at cruise
  double turn_sway_mps = 0.0;         // sway in that turn (negative: the bow points inward)
  double turn_yaw_rate_rad_s = 0.0;   // yaw rate in that turn
  double zero_rudder_spiral_radius_m = 0.0;  // the steady turn with the rudder amidships of a
                                             // directionally unstable vehicle (inf if stable)
  double open_loop_pole_max_per_s = 0.0;  // largest real part of the straight-course sway-yaw
                                          // poles at cruise (> 0: directionally unstable)
  double heading_kp = 0.0;            // rudder rad per rad of heading error, at cruise
  double heading_kd = 0.0;            // rudder rad per rad/s of yaw rate, at cruise
  double heading_real_pole_per_s = 0.0;   // the third closed-loop pole (< 0)
  double speed_kp = 0.0;              // N per m/s of speed error
  double speed_ki = 0.0;              // N per m of integrated speed error
};

// The radius of the steady turn with no rudder at surge u0 (infinity when there is none, as
// for a directionally stable vehicle). A minimum turning radius above it would need
// counter-rudder, which is why validate() rejects it.
double zero_rudder_spiral_radius(const Hydrodynamics& h, double u0);

// Validates p and derives the constants; throws std::invalid_argument naming the field.
DerivedVehicle derive_vehicle(const VehicleParams& p);
// The same without the field-by-field validation (used by validate() itself).
DerivedVehicle derive_vehicle_unchecked(const VehicleParams& p);

}  // namespace cpt::sim
