#include "host_sim/vehicle/vehicle_params.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "host_sim/text/shortest_number.hpp"
#include "host_sim/vehicle/hydrodynamics.hpp"

namespace cpt::sim {

namespace {

[[noreturn]] void reject(std::string_view field, double value, std::string_view rule) {
  // Shortest round-trip numbers: 0.8000001 is not shown as 0.8, inside [0.01, 0.8].
  throw std::invalid_argument("VehicleParams." + std::string(field) + " must be " +
                              std::string(rule) + " (got " + shortest_number(value) + ")");
}

void positive(std::string_view field, double value) {
  if (!(value > 0.0)) reject(field, value, "> 0");
}
void non_positive(std::string_view field, double value) {
  if (!(value <= 0.0)) reject(field, value, "<= 0");
}
void in_range(std::string_view field, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi)) {
    reject(field, value, "in [" + shortest_number(lo) + ", " + shortest_number(hi) + "]");
  }
}

}  // namespace

const std::vector<VehicleParamField>& vehicle_param_fields() {
  static const std::vector<VehicleParamField> fields = {
      {"cruise_speed_mps", &VehicleParams::cruise_speed_mps},
      {"max_speed_mps", &VehicleParams::max_speed_mps},
      {"min_turn_radius_m", &VehicleParams::min_turn_radius_m},
      {"mass_kg", &VehicleParams::mass_kg},
      {"yaw_inertia_kg_m2", &VehicleParams::yaw_inertia_kg_m2},
      {"x_g_m", &VehicleParams::x_g_m},
      {"X_udot_kg", &VehicleParams::X_udot_kg},
      {"Y_vdot_kg", &VehicleParams::Y_vdot_kg},
      {"Y_rdot_kg_m", &VehicleParams::Y_rdot_kg_m},
      {"N_vdot_kg_m", &VehicleParams::N_vdot_kg_m},
      {"N_rdot_kg_m2", &VehicleParams::N_rdot_kg_m2},
      {"X_uu_kg_per_m", &VehicleParams::X_uu_kg_per_m},
      {"Y_vv_kg_per_m", &VehicleParams::Y_vv_kg_per_m},
      {"Y_rr_kg_m", &VehicleParams::Y_rr_kg_m},
      {"N_vv_kg", &VehicleParams::N_vv_kg},
      {"N_rr_kg_m2", &VehicleParams::N_rr_kg_m2},
      {"Y_uv_kg_per_m", &VehicleParams::Y_uv_kg_per_m},
      {"Y_ur_kg", &VehicleParams::Y_ur_kg},
      {"N_uv_kg", &VehicleParams::N_uv_kg},
      {"N_ur_kg_m", &VehicleParams::N_ur_kg_m},
      {"Y_uu_delta_kg_per_m_rad", &VehicleParams::Y_uu_delta_kg_per_m_rad},
      {"N_uu_delta_kg_rad", &VehicleParams::N_uu_delta_kg_rad},
      {"rudder_stall_rad", &VehicleParams::rudder_stall_rad},
      {"rudder_rate_rad_s", &VehicleParams::rudder_rate_rad_s},
      {"thrust_time_constant_s", &VehicleParams::thrust_time_constant_s},
      {"depth_time_constant_s", &VehicleParams::depth_time_constant_s},
      {"max_depth_rate_mps", &VehicleParams::max_depth_rate_mps},
      {"max_depth_m", &VehicleParams::max_depth_m},
      {"heading_natural_frequency_rad_s", &VehicleParams::heading_natural_frequency_rad_s},
      {"heading_damping_ratio", &VehicleParams::heading_damping_ratio},
      {"speed_time_constant_s", &VehicleParams::speed_time_constant_s},
  };
  return fields;
}

void set_vehicle_param(VehicleParams& p, std::string_view name, double value) {
  for (const auto& f : vehicle_param_fields()) {
    if (f.name == name) {
      p.*(f.member) = value;
      return;
    }
  }
  throw std::invalid_argument("VehicleParams has no field '" + std::string(name) + "'");
}

void VehicleParams::validate() const {
  validate_fields();
  // Feasibility of what is derived from the fields (rudder limit, stability, autopilots).
  (void)derive_vehicle_unchecked(*this);
}

void VehicleParams::validate_fields() const {
  for (const auto& f : vehicle_param_fields()) {
    if (!std::isfinite(this->*(f.member))) reject(f.name, this->*(f.member), "finite");
  }
  in_range("cruise_speed_mps", cruise_speed_mps, 0.1, 10.0);
  if (!(max_speed_mps >= cruise_speed_mps && max_speed_mps <= 10.0)) {
    reject("max_speed_mps", max_speed_mps, "in [cruise_speed_mps, 10]");
  }
  in_range("min_turn_radius_m", min_turn_radius_m, 1.0, 1000.0);
  positive("mass_kg", mass_kg);
  positive("yaw_inertia_kg_m2", yaw_inertia_kg_m2);
  in_range("x_g_m", x_g_m, -1.0, 1.0);
  non_positive("X_udot_kg", X_udot_kg);
  non_positive("Y_vdot_kg", Y_vdot_kg);
  non_positive("N_rdot_kg_m2", N_rdot_kg_m2);
  if (std::abs(Y_rdot_kg_m - N_vdot_kg_m) > 1e-9 * (1.0 + std::abs(Y_rdot_kg_m))) {
    reject("N_vdot_kg_m", N_vdot_kg_m, "equal to Y_rdot_kg_m (ideal-fluid added mass is symmetric)");
  }
  // M = M_RB + M_A must be positive definite: its sway-yaw block has a positive determinant.
  const Eigen::Matrix3d m = Hydrodynamics(*this).mass_matrix();
  if (!(m.bottomRightCorner<2, 2>().determinant() > 0.0)) {
    reject("yaw_inertia_kg_m2", yaw_inertia_kg_m2, "large enough for a positive definite M");
  }
  if (!(X_uu_kg_per_m < 0.0)) reject("X_uu_kg_per_m", X_uu_kg_per_m, "< 0 (drag)");
  non_positive("Y_vv_kg_per_m", Y_vv_kg_per_m);
  non_positive("N_rr_kg_m2", N_rr_kg_m2);
  if (Y_uu_delta_kg_per_m_rad == 0.0 && N_uu_delta_kg_rad == 0.0) {
    reject("N_uu_delta_kg_rad", N_uu_delta_kg_rad, "non-zero (the rudder must act)");
  }
  in_range("rudder_stall_rad", rudder_stall_rad, 0.01, 0.8);
  positive("rudder_rate_rad_s", rudder_rate_rad_s);
  in_range("thrust_time_constant_s", thrust_time_constant_s, 0.0, 10.0);
  in_range("depth_time_constant_s", depth_time_constant_s, 0.0, 100.0);
  positive("max_depth_rate_mps", max_depth_rate_mps);
  positive("max_depth_m", max_depth_m);
  in_range("heading_natural_frequency_rad_s", heading_natural_frequency_rad_s, 0.01, 10.0);
  in_range("heading_damping_ratio", heading_damping_ratio, 0.1, 5.0);
  in_range("speed_time_constant_s", speed_time_constant_s, 0.05, 100.0);
}

}  // namespace cpt::sim
