#include "host_sim/vehicle/hydrodynamics.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "host_sim/text/shortest_number.hpp"

namespace cpt::sim {

Hydrodynamics::Hydrodynamics(const VehicleParams& p) : p_(p) {
  const double m = p.mass_kg;
  // M_RB [F, eq. 7.12 restricted to surge, sway, yaw] plus M_A = -diag-ish(added masses).
  m_ << m - p.X_udot_kg, 0.0, 0.0,                        //
      0.0, m - p.Y_vdot_kg, m * p.x_g_m - p.Y_rdot_kg_m,  //
      0.0, m * p.x_g_m - p.N_vdot_kg_m, p.yaw_inertia_kg_m2 - p.N_rdot_kg_m2;
  m_inv_ = m_.inverse();
}

Eigen::Matrix3d Hydrodynamics::coriolis(const Eigen::Vector3d& nu) const {
  const double u = nu(0), v = nu(1), r = nu(2);
  const double m = p_.mass_kg;
  Eigen::Matrix3d c_rb;
  c_rb << 0.0, 0.0, -m * (p_.x_g_m * r + v),  //
      0.0, 0.0, m * u,                        //
      m * (p_.x_g_m * r + v), -m * u, 0.0;
  // C_A for a slender body [F, eq. 6.50 in three DOF], symmetric M_A assumed.
  const double a2 = p_.Y_vdot_kg * v + p_.Y_rdot_kg_m * r;
  const double a1 = p_.X_udot_kg * u;
  Eigen::Matrix3d c_a;
  c_a << 0.0, 0.0, a2,  //
      0.0, 0.0, -a1,    //
      -a2, a1, 0.0;
  return c_rb + c_a;
}

Eigen::Vector3d Hydrodynamics::damping(const Eigen::Vector3d& nu) const {
  const double u = nu(0), v = nu(1), r = nu(2);
  const double x = p_.X_uu_kg_per_m * std::abs(u) * u;
  const double y = p_.Y_uv_kg_per_m * u * v + p_.Y_ur_kg * u * r +
                   p_.Y_vv_kg_per_m * std::abs(v) * v + p_.Y_rr_kg_m * std::abs(r) * r;
  const double n = p_.N_uv_kg * u * v + p_.N_ur_kg_m * u * r + p_.N_vv_kg * std::abs(v) * v +
                   p_.N_rr_kg_m2 * std::abs(r) * r;
  return -Eigen::Vector3d(x, y, n);
}

Eigen::Vector3d Hydrodynamics::control(const Eigen::Vector3d& nu, double rudder_rad,
                                       double thrust_n) const {
  const double uu = std::abs(nu(0)) * nu(0);
  return {thrust_n, p_.Y_uu_delta_kg_per_m_rad * uu * rudder_rad,
          p_.N_uu_delta_kg_rad * uu * rudder_rad};
}

Eigen::Vector3d Hydrodynamics::net_force(const Eigen::Vector3d& nu, double rudder_rad,
                                         double thrust_n) const {
  return control(nu, rudder_rad, thrust_n) - coriolis(nu) * nu - damping(nu);
}

Eigen::Vector3d Hydrodynamics::acceleration(const Eigen::Vector3d& nu, double rudder_rad,
                                            double thrust_n) const {
  return m_inv_ * net_force(nu, rudder_rad, thrust_n);
}

namespace {

[[noreturn]] void infeasible(const std::string& field, const std::string& why) {
  throw std::invalid_argument("VehicleParams." + field + ": " + why);
}

// Sway and yaw of the net force with the rudder's contribution removed, at (u, v, r).
Eigen::Vector2d sway_yaw_without_rudder(const Hydrodynamics& h, double u, double v, double r) {
  const Eigen::Vector3d f = h.net_force({u, v, r}, 0.0, 0.0);
  return {f(1), f(2)};
}

// The 2x2 Jacobian of sway/yaw acceleration with respect to (v, r) at fixed u and rudder.
Eigen::Matrix2d sway_yaw_jacobian(const Hydrodynamics& h, double u, double v, double r,
                                  double rudder) {
  const Eigen::Matrix2d ms_inv = h.mass_matrix().bottomRightCorner<2, 2>().inverse();
  Eigen::Matrix2d j;
  const double eps = 1e-6;
  for (int k = 0; k < 2; ++k) {
    Eigen::Vector3d plus(u, v, r), minus(u, v, r);
    plus(k + 1) += eps;
    minus(k + 1) -= eps;
    const Eigen::Vector3d df =
        (h.net_force(plus, rudder, 0.0) - h.net_force(minus, rudder, 0.0)) / (2.0 * eps);
    j.col(k) = ms_inv * df.tail<2>();
  }
  return j;
}

bool is_stable(const Eigen::Matrix2d& a) { return a.trace() < 0.0 && a.determinant() > 0.0; }

}  // namespace

double zero_rudder_spiral_radius(const Hydrodynamics& h, double u0) {
  // A steady turn with r > 0 and no rudder: sway and yaw balances both zero. Scan the radius
  // through the drift v (bow in: v < 0) and look for the yaw balance's sign change with the
  // sway balanced: for each r solve the sway balance for v by bisection.
  auto sway = [&](double v, double r) { return sway_yaw_without_rudder(h, u0, v, r)(0); };
  auto yaw_at = [&](double r) {
    double lo = -u0, hi = u0;
    if ((sway(lo, r) < 0.0) == (sway(hi, r) < 0.0)) return std::nan("");
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (lo + hi);
      if ((sway(mid, r) < 0.0) == (sway(lo, r) < 0.0)) lo = mid; else hi = mid;
    }
    return sway_yaw_without_rudder(h, u0, 0.5 * (lo + hi), r)(1);
  };
  // From a wide turn (R = 10 km) to a tight one (R = 0.5 m) in 5 % steps; the first sign
  // change is the spiral.
  double r_prev = 1e-4 * u0, y_prev = yaw_at(r_prev);
  for (int i = 1; i <= 210; ++i) {
    const double r = r_prev * 1.05;
    const double y = yaw_at(r);
    if (std::isfinite(y) && std::isfinite(y_prev) && (y < 0.0) != (y_prev < 0.0)) {
      double lo = r_prev, hi = r;
      for (int k = 0; k < 60; ++k) {
        const double mid = 0.5 * (lo + hi);
        if ((yaw_at(mid) < 0.0) == (y_prev < 0.0)) lo = mid; else hi = mid;
      }
      const double rr = 0.5 * (lo + hi);
      double vlo = -u0, vhi = u0;
      for (int k = 0; k < 60; ++k) {
        const double mid = 0.5 * (vlo + vhi);
        if ((sway(mid, rr) < 0.0) == (sway(vlo, rr) < 0.0)) vlo = mid; else vhi = mid;
      }
      return std::hypot(u0, 0.5 * (vlo + vhi)) / rr;
    }
    r_prev = r;
    y_prev = y;
  }
  return std::numeric_limits<double>::infinity();  // directionally stable: no spiral
}


DerivedVehicle derive_vehicle_unchecked(const VehicleParams& p) {
  const Hydrodynamics h(p);
  DerivedVehicle d;
  const double u0 = p.cruise_speed_mps;
  d.max_thrust_n = -p.X_uu_kg_per_m * p.max_speed_mps * p.max_speed_mps;
  d.cruise_thrust_n = -p.X_uu_kg_per_m * u0 * u0;

  // Steady turn at surge u0 with radius R: r = sqrt(u0^2 + v^2) / R; the sway and yaw
  // balances are both linear in the rudder angle, so eliminating it leaves g(v) = 0.
  const double radius = p.min_turn_radius_m;
  const double yd = p.Y_uu_delta_kg_per_m_rad, nd = p.N_uu_delta_kg_rad;
  auto yaw_rate = [&](double v) { return std::sqrt(u0 * u0 + v * v) / radius; };
  auto g = [&](double v) {
    const Eigen::Vector2d f = sway_yaw_without_rudder(h, u0, v, yaw_rate(v));
    return f(0) * nd - f(1) * yd;
  };
  // The root nearest v = 0 (the bow-in drift of a normal turn), found by a scan then bisection.
  constexpr int kScan = 400;
  bool found = false;
  double lo = 0.0, hi = 0.0;
  for (int i = 0; i < kScan && !found; ++i) {
    for (double sign : {-1.0, 1.0}) {
      const double a = sign * u0 * i / kScan, b = sign * u0 * (i + 1) / kScan;
      if (g(a) == 0.0 || (g(a) < 0.0) != (g(b) < 0.0)) {
        lo = a;
        hi = b;
        found = true;
        break;
      }
    }
  }
  if (!found) infeasible("min_turn_radius_m", "no steady turn of this radius exists");
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    if ((g(mid) < 0.0) == (g(lo) < 0.0)) lo = mid; else hi = mid;
  }
  const double v_turn = 0.5 * (lo + hi);
  const double r_turn = yaw_rate(v_turn);
  const Eigen::Vector2d f = sway_yaw_without_rudder(h, u0, v_turn, r_turn);
  const double rudder = std::abs(yd) > std::abs(nd) ? -f(0) / (yd * u0 * u0)
                                                    : -f(1) / (nd * u0 * u0);
  if (!(rudder > 0.0)) {
    // Either the rudder turns the wrong way, or the vehicle is directionally unstable and
    // spirals tighter than this radius with the rudder amidships (it would need counter-rudder).
    const double spiral = zero_rudder_spiral_radius(h, u0);
    if (std::isfinite(spiral) && spiral < radius) {
      infeasible("min_turn_radius_m",
                 "must be below " + shortest_number(spiral) +
                     " m, the radius this directionally unstable vehicle turns with the rudder "
                     "amidships");
    }
    infeasible("N_uu_delta_kg_rad", "a positive rudder angle must turn the vehicle to port");
  }
  if (rudder > p.rudder_stall_rad) {
    infeasible("min_turn_radius_m", "needs a rudder angle of " + shortest_number(rudder) +
                                        " rad, beyond rudder_stall_rad");
  }
  if (!is_stable(sway_yaw_jacobian(h, u0, v_turn, r_turn, rudder))) {
    infeasible("min_turn_radius_m", "the steady turn of this radius is not stable");
  }
  d.max_rudder_rad = rudder;
  d.zero_rudder_spiral_radius_m = zero_rudder_spiral_radius(h, u0);
  d.turn_sway_mps = v_turn;
  d.turn_yaw_rate_rad_s = r_turn;

  // Linearised sway-yaw dynamics on a straight course at cruise: x_dot = A x + B delta,
  // x = [v, r]. Prestero's REMUS coefficients are directionally unstable in the open loop
  // (the Munk moment outweighs the fins' yaw damping), so the heading gains are placed on the
  // full third-order loop [v, r, psi] rather than on a first-order Nomoto reduction.
  const Eigen::Matrix2d a = sway_yaw_jacobian(h, u0, 0.0, 0.0, 0.0);
  const Eigen::Matrix2d ms_inv = h.mass_matrix().bottomRightCorner<2, 2>().inverse();
  const Eigen::Vector2d b = ms_inv * Eigen::Vector2d(yd * u0 * u0, nd * u0 * u0);
  const Eigen::Vector2cd poles = a.eigenvalues();
  d.open_loop_pole_max_per_s = std::max(poles(0).real(), poles(1).real());
  // Closed loop with delta = kp (psi_d - psi) - kd r: the characteristic polynomial
  // s^3 + a2 s^2 + a1 s + a0 has coefficients affine in (kp, kd). Ask for
  // (s + p)(s^2 + 2 zeta wn s + wn^2): three equations, linear in (kp, kd, p).
  auto coefficients = [&](double kp, double kd) {
    Eigen::Matrix3d acl;
    acl << a(0, 0), a(0, 1) - b(0) * kd, -b(0) * kp,  //
        a(1, 0), a(1, 1) - b(1) * kd, -b(1) * kp,     //
        0.0, 1.0, 0.0;
    const double minors = acl(0, 0) * acl(1, 1) - acl(0, 1) * acl(1, 0) +
                          acl(0, 0) * acl(2, 2) - acl(0, 2) * acl(2, 0) +
                          acl(1, 1) * acl(2, 2) - acl(1, 2) * acl(2, 1);
    return Eigen::Vector3d(-acl.trace(), minors, -acl.determinant());  // a2, a1, a0
  };
  const Eigen::Vector3d c0 = coefficients(0.0, 0.0);
  const Eigen::Vector3d ckp = coefficients(1.0, 0.0) - c0;
  const Eigen::Vector3d ckd = coefficients(0.0, 1.0) - c0;
  const double wn = p.heading_natural_frequency_rad_s, zeta = p.heading_damping_ratio;
  // Unknowns (kp, kd, p):  c0 + ckp kp + ckd kd = [p + 2 zeta wn, 2 zeta wn p + wn^2, wn^2 p].
  Eigen::Matrix3d lhs;
  lhs << ckp(0), ckd(0), -1.0,  //
      ckp(1), ckd(1), -2.0 * zeta * wn,  //
      ckp(2), ckd(2), -wn * wn;
  const Eigen::Vector3d rhs(2.0 * zeta * wn - c0(0), wn * wn - c0(1), -c0(2));
  const Eigen::Vector3d gains = lhs.fullPivLu().solve(rhs);
  d.heading_kp = gains(0);
  d.heading_kd = gains(1);
  d.heading_real_pole_per_s = -gains(2);
  if (!(gains(2) > 0.0) || !(d.heading_kp > 0.0) || !(d.heading_kd >= 0.0) ||
      !(lhs * gains - rhs).isZero(1e-9 * (1.0 + rhs.norm()))) {
    infeasible("heading_natural_frequency_rad_s",
               "no heading PD gains place the closed-loop poles there");
  }

  // PI speed loop with the zero on the linearised surge pole: closed loop 1 / (1 + tau s).
  const double m11 = h.mass_matrix()(0, 0);
  const double drag_slope = -2.0 * p.X_uu_kg_per_m * u0;
  d.speed_kp = m11 / p.speed_time_constant_s;
  d.speed_ki = d.speed_kp * drag_slope / m11;
  return d;
}

DerivedVehicle derive_vehicle(const VehicleParams& p) {
  p.validate_fields();
  return derive_vehicle_unchecked(p);
}

}  // namespace cpt::sim
