#pragma once
// The one parameter struct of the vehicle model: a REMUS-100-class AUV in the horizontal plane.
//
// Frame: body x forward, y to port, z up (right-handed, yaw r positive counter-clockwise, as
// the world frame's headings are). Prestero's coefficients are published in the NED/starboard
// frame; every horizontal-plane term keeps its value in this frame (v, r, Y and N all change
// sign together) except the rudder terms, whose sign is chosen so that a positive rudder angle
// turns the vehicle counter-clockwise (to port).
//
// Sources (see host_sim/vehicle/README.md for the full table):
//   [P]  T. Prestero, "Verification of a six-degree of freedom simulation model for the REMUS
//        autonomous underwater vehicle", MS thesis, MIT/WHOI, 2001 (tables of coefficients).
//   [F]  T. I. Fossen, "Handbook of Marine Craft Hydrodynamics and Motion Control", Wiley 2011:
//        the matrix form M nu_dot + C(nu) nu + D(nu) nu = tau and C_A(nu) (sec. 6.3, 7.1).
// Prestero's "combined" lift coefficients contain the added-mass Coriolis (Munk) terms; this
// model computes those from the added masses through C_A(nu), so the lift coefficients below
// are Prestero's combined values minus their added-mass part (worked out in the README).
//
// Performance is specified, and two actuator limits are derived from it (DerivedVehicle):
//   * the thrust limit is the drag at max_speed_mps, so the top speed is max_speed_mps;
//   * the rudder limit is the angle whose steady turn at cruise has radius min_turn_radius_m.
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace cpt::sim {

struct VehicleParams {
  // --- specified performance ----------------------------------------------------------
  double cruise_speed_mps = 2.0;   // through the water; the REMUS-class cruise
  double max_speed_mps = 2.5;      // REMUS 100 top speed (5 kn)
  double min_turn_radius_m = 10.0; // steady turn at full rudder and cruise speed, no current

  // --- rigid body [P] -----------------------------------------------------------------
  double mass_kg = 30.48;           // m
  double yaw_inertia_kg_m2 = 3.45;  // I_zz about the origin (centre of buoyancy)
  double x_g_m = 0.0;               // centre of gravity ahead of the origin

  // --- added mass [P], Fossen's sign convention (X_udot < 0 adds mass) -------------------
  double X_udot_kg = -0.93;
  double Y_vdot_kg = -35.5;
  double Y_rdot_kg_m = 1.93;
  double N_vdot_kg_m = 1.93;  // = Y_rdot for an ideal fluid: M_A is symmetric
  double N_rdot_kg_m2 = -4.88;

  // --- axial drag and cross-flow drag [P] ---------------------------------------------
  double X_uu_kg_per_m = -1.62;  // X_|u|u
  double Y_vv_kg_per_m = -1310.0;// Y_|v|v
  double Y_rr_kg_m = 0.632;      // Y_|r|r
  double N_vv_kg = -3.18;        // N_|v|v
  double N_rr_kg_m2 = -94.0;     // N_|r|r

  // --- body and fin lift, added-mass part removed ([P] combined value -> this one) --------
  double Y_uv_kg_per_m = -28.6;  // [P] Y_uv = -28.6 (no added-mass part)
  double Y_ur_kg = 6.15;         // [P] Y_ur = 5.22 = this + X_udot
  double N_uv_kg = 10.57;        // [P] N_uv = -24.0 = this + (Y_vdot - X_udot) (Munk moment)
  double N_ur_kg_m = -3.93;      // [P] N_ur = -2.00 = this + Y_rdot

  // --- rudder (fin) effectiveness [P], positive rudder turns to port -------------------------
  double Y_uu_delta_kg_per_m_rad = -9.64;  // [P] Y_uudr = 9.64 (frame sign: stern pushed to starboard)
  double N_uu_delta_kg_rad = 6.15;         // [P] N_uudr = -6.15
  double rudder_stall_rad = 0.40;          // ~23 deg: the derived rudder limit must stay below
  double rudder_rate_rad_s = 0.35;         // fin servo slew, ~20 deg/s (assumed)

  // --- propulsion and depth (assumed, first order) ----------------------------------------
  double thrust_time_constant_s = 0.2;  // motor and propeller spin-up
  double depth_time_constant_s = 5.0;   // depth loop closed by the vehicle's pitch autopilot
  double max_depth_rate_mps = 0.5;      // ~15 deg of pitch at cruise
  double max_depth_m = 100.0;           // REMUS 100 depth rating

  // --- the vehicle's own autopilots ---------------------------------------------------------
  double heading_natural_frequency_rad_s = 0.8;  // closed-loop heading bandwidth at cruise
  double heading_damping_ratio = 1.0;            // critically damped design
  double speed_time_constant_s = 2.0;            // closed-loop surge speed response

  // Throws std::invalid_argument naming the first offending field: the field checks below,
  // then the feasibility of what is derived from them (derive_vehicle).
  void validate() const;
  // The field-by-field checks alone (finite, ranges, signs, positive-definite M).
  void validate_fields() const;
};

// One numeric field of VehicleParams, for the CLI's --set and for printing the parameters.
struct VehicleParamField {
  std::string_view name;
  double VehicleParams::*member;
};
const std::vector<VehicleParamField>& vehicle_param_fields();
// Sets a field by name; throws std::invalid_argument for an unknown name.
void set_vehicle_param(VehicleParams& p, std::string_view name, double value);

}  // namespace cpt::sim
