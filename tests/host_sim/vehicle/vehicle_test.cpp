// The vehicle model against independent references: the published form of Prestero's
// equations, conservation laws, closed-form solutions, kinematics, and the performance the
// parameters promise (turning radius, top speed, step responses).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

#include "host_sim/vehicle/autopilot.hpp"
#include "host_sim/vehicle/hydrodynamics.hpp"
#include "host_sim/vehicle/performance.hpp"
#include "host_sim/vehicle/vehicle.hpp"

namespace {

using cpt::hal::Vec2;
using namespace cpt::sim;
constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

class UniformCurrent final : public FlowField {
 public:
  explicit UniformCurrent(Vec2 c) : c_(c) {}
  Vec2 velocity_at(double, double) const override { return c_; }

 private:
  Vec2 c_;
};

// u(x, y) = shear * y toward +x.
class ShearCurrent final : public FlowField {
 public:
  explicit ShearCurrent(double shear) : shear_(shear) {}
  Vec2 velocity_at(double, double y) const override { return {shear_ * y, 0.0}; }

 private:
  double shear_;
};

std::string message_of(const VehicleParams& p) {
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// ---------------------------------------------------------------- parameters ----------------

TEST(VehicleParams, DefaultsAreValidAndDeriveTheLimits) {
  const VehicleParams p;
  EXPECT_NO_THROW(p.validate());
  const DerivedVehicle d = derive_vehicle(p);
  // Thrust limit = drag at 2.5 m/s = 1.62 * 2.5^2.
  EXPECT_NEAR(d.max_thrust_n, 1.62 * 6.25, 1e-12);
  EXPECT_GT(d.max_rudder_rad, 0.0);
  EXPECT_LT(d.max_rudder_rad, p.rudder_stall_rad);
  // Prestero's coefficients are directionally unstable: with the rudder amidships the vehicle
  // settles into a spiral (13.2 m), wider than the 10 m full-rudder turn.
  EXPECT_GT(d.open_loop_pole_max_per_s, 0.0);
  EXPECT_GT(d.zero_rudder_spiral_radius_m, p.min_turn_radius_m);
  EXPECT_LT(d.zero_rudder_spiral_radius_m, 20.0);
  EXPECT_LT(d.heading_real_pole_per_s, 0.0);
  // In the steady turn r = U / R.
  EXPECT_NEAR(d.turn_yaw_rate_rad_s,
              std::hypot(p.cruise_speed_mps, d.turn_sway_mps) / p.min_turn_radius_m, 1e-9);
}

TEST(VehicleParams, ValidateNamesTheOffendingField) {
  auto expect_named = [](VehicleParams p, const std::string& field) {
    const std::string m = message_of(p);
    EXPECT_NE(m.find(field), std::string::npos) << "message: '" << m << "'";
  };
  VehicleParams p;
  p.mass_kg = -1.0;
  expect_named(p, "mass_kg");
  p = {};
  p.X_uu_kg_per_m = std::nan("");
  expect_named(p, "X_uu_kg_per_m");
  p = {};
  p.max_speed_mps = 1.5;  // below cruise
  expect_named(p, "max_speed_mps");
  p = {};
  p.N_vdot_kg_m = 3.0;  // M_A not symmetric
  expect_named(p, "N_vdot_kg_m");
  p = {};
  p.min_turn_radius_m = 1.0;  // needs more rudder than the fins can give before stalling
  p.rudder_stall_rad = 0.02;
  expect_named(p, "min_turn_radius_m");
  p = {};
  p.rudder_rate_rad_s = 0.0;
  expect_named(p, "rudder_rate_rad_s");
  p = {};
  // Wider than the spiral the directionally unstable vehicle turns with no rudder: that turn
  // would need counter-rudder, so it cannot be the tightest one.
  p.min_turn_radius_m = 20.0;
  expect_named(p, "min_turn_radius_m");
  p = {};
  p.X_uu_kg_per_m = 0.5;  // drag that pushes
  expect_named(p, "X_uu_kg_per_m");
}

// The range and the value print as what they are: 0.8000001 is not shown as 0.8, inside
// [0.01, 0.8], and the bounds are not padded to six decimals.
TEST(VehicleParams, ARangeMessageShowsTheValueAndTheBoundsExactly) {
  VehicleParams p;
  p.rudder_stall_rad = 0.8000001;
  EXPECT_NE(message_of(p).find("rudder_stall_rad must be in [0.01, 0.8] (got 0.8000001)"),
            std::string::npos)
      << message_of(p);
}

TEST(VehicleParams, FieldsCanBeSetByName) {
  VehicleParams p;
  set_vehicle_param(p, "min_turn_radius_m", 15.0);
  EXPECT_EQ(p.min_turn_radius_m, 15.0);
  EXPECT_THROW(set_vehicle_param(p, "no_such_field", 1.0), std::invalid_argument);
  // Every field is listed exactly once (the table drives --set and the JSON output).
  EXPECT_EQ(vehicle_param_fields().size(), 31u);
}

// ------------------------------------------------------------- hydrodynamics ------------------

TEST(Hydrodynamics, MassMatrixIsSymmetricPositiveDefinite) {
  const Hydrodynamics h(VehicleParams{});
  const Eigen::Matrix3d& m = h.mass_matrix();
  EXPECT_TRUE(m.isApprox(m.transpose(), 1e-15));
  EXPECT_EQ(Eigen::LLT<Eigen::Matrix3d>(m).info(), Eigen::Success);
  // Prestero's values: m - X_udot, m - Y_vdot, I_zz - N_rdot.
  EXPECT_NEAR(m(0, 0), 30.48 + 0.93, 1e-12);
  EXPECT_NEAR(m(1, 1), 30.48 + 35.5, 1e-12);
  EXPECT_NEAR(m(2, 2), 3.45 + 4.88, 1e-12);
  EXPECT_NEAR(m(1, 2), -1.93, 1e-12);
}

TEST(Hydrodynamics, CoriolisIsSkewSymmetricSoItDoesNoWork) {
  const Hydrodynamics h(VehicleParams{});
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> d(-3.0, 3.0);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d nu(d(gen), d(gen), d(gen));
    const Eigen::Matrix3d c = h.coriolis(nu);
    EXPECT_TRUE((c + c.transpose()).isZero(1e-12));
    EXPECT_NEAR(nu.dot(c * nu), 0.0, 1e-10);
  }
}

TEST(Hydrodynamics, PowerBalanceHolds) {
  // d/dt (1/2 nu' M nu) = nu' (tau - D(nu) nu): kinetic energy changes only through the
  // actuators and the damping. A wrong sign anywhere in C breaks this.
  const Hydrodynamics h(VehicleParams{});
  std::mt19937_64 gen(11);
  std::uniform_real_distribution<double> d(-2.0, 2.0);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d nu(d(gen), 0.3 * d(gen), 0.3 * d(gen));
    const double rudder = 0.02 * d(gen), thrust = 3.0 * d(gen);
    const double power = nu.dot(h.mass_matrix() * h.acceleration(nu, rudder, thrust));
    const double expected = nu.dot(h.control(nu, rudder, thrust) - h.damping(nu));
    EXPECT_NEAR(power, expected, 1e-9 * (1.0 + std::abs(expected)));
  }
}

TEST(Hydrodynamics, NetForceMatchesPresterosPublishedEquations) {
  // Prestero (2001) writes the horizontal-plane forces with combined coefficients (the
  // added-mass cross terms folded into them). Rebuild them here from his table alone.
  const double m = 30.48;
  const double Xuu = -1.62, Xvr = 35.5, Xrr = -1.93;
  const double Yvv = -1310.0, Yrr = 0.632, Yuv = -28.6, Yur = 5.22, Yuudr = 9.64;
  const double Nvv = -3.18, Nrr = -94.0, Nuv = -24.0, Nur = -2.0, Nuudr = -6.15;
  const Hydrodynamics h(VehicleParams{});
  for (const Eigen::Vector3d& nu : {Eigen::Vector3d(2.0, 0.1, 0.05), Eigen::Vector3d(1.5, -0.2, 0.3),
                                   Eigen::Vector3d(0.4, 0.05, -0.4)}) {
    const double u = nu(0), v = nu(1), r = nu(2);
    const double rudder = 0.03, thrust = 4.0;
    const double x = Xuu * u * std::abs(u) + (Xvr + m) * v * r + Xrr * r * r + thrust;
    // Positive rudder here turns to port: Prestero's positive rudder, with the frame's sign.
    const double y = Yvv * v * std::abs(v) + Yrr * r * std::abs(r) + Yuv * u * v +
                     (Yur - m) * u * r - Yuudr * u * u * rudder;
    const double n = Nvv * v * std::abs(v) + Nrr * r * std::abs(r) + Nuv * u * v + Nur * u * r -
                     Nuudr * u * u * rudder;
    const Eigen::Vector3d f = h.net_force(nu, rudder, thrust);
    EXPECT_NEAR(f(0), x, 1e-9);
    EXPECT_NEAR(f(1), y, 1e-9);
    EXPECT_NEAR(f(2), n, 1e-9);
  }
}

// ------------------------------------------------------------------ motion ------------------

TEST(Vehicle, CoastingFollowsTheClosedFormQuadraticDragSolution) {
  // No thrust, no rudder: (m - X_udot) u' = X_uu u^2 -> u(t) = u0 / (1 + k u0 t),
  // x(t) = ln(1 + k u0 t) / k with k = -X_uu / (m - X_udot).
  VehicleParams p;
  p.thrust_time_constant_s = 0.0;  // the thrust drops to zero at once
  Vehicle v(p, VehiclePose{{0.0, 0.0}, 0.0, 0.0, 2.0});
  v.override_thrust(0.0);
  v.override_rudder(0.0);
  const UniformCurrent still({0.0, 0.0});
  const double k = 1.62 / (30.48 + 0.93), u0 = 2.0;
  for (int i = 1; i <= 3000; ++i) {
    v.step(0.01, still);
    if (i % 500 == 0) {
      const double t = i * 0.01;
      EXPECT_NEAR(v.truth().surge_mps, u0 / (1.0 + k * u0 * t), 1e-9) << t;
      EXPECT_NEAR(v.truth().position_m.x, std::log(1.0 + k * u0 * t) / k, 1e-8) << t;
    }
  }
  EXPECT_EQ(v.truth().position_m.y, 0.0);  // straight: no sway, no yaw
  EXPECT_EQ(v.truth().heading_rad, 0.0);
  EXPECT_EQ(v.truth().thrust_n, 0.0);
}

TEST(Vehicle, ConstantRudderCircleMatchesTheTurningRadiusParameter) {
  for (double radius : {10.0, 6.0}) {
    VehicleParams p;
    p.min_turn_radius_m = radius;
    for (double side : {1.0, -1.0}) {
      const TurnMeasurement t = measure_turn(p, side);
      // Issue requirement: within 10 %. The model delivers far better (the tolerance is
      // the requirement, not what is measured).
      EXPECT_NEAR(t.radius_m, radius, 0.10 * radius) << "side " << side;
      EXPECT_NEAR(t.radius_m, radius, 0.005 * radius) << "side " << side;
      EXPECT_LT(t.fit_rms_m, 0.01);
      EXPECT_NEAR(t.surge_mps, p.cruise_speed_mps, 0.01);
      // One full turn takes 2 pi R / U.
      EXPECT_NEAR(t.period_s, 2.0 * kPi * radius / std::hypot(t.surge_mps, t.sway_mps), 0.1);
    }
  }
}

TEST(Vehicle, TurnsWithTheBowInsideTheCircle) {
  const TurnMeasurement port = measure_turn(VehicleParams{}, 1.0);
  // Positive rudder turns counter-clockwise: starting east from the origin, the centre is north.
  EXPECT_GT(port.yaw_rate_rad_s, 0.0);
  EXPECT_GT(port.centre_m.y, 0.0);
  // Bow in: the heading leads the course over ground, the sway points out of the turn.
  EXPECT_GT(port.drift_angle_rad, 0.0);
  EXPECT_LT(port.sway_mps, 0.0);
  EXPECT_NEAR(port.drift_angle_rad, -std::atan2(port.sway_mps, port.surge_mps), 1e-6);
  const TurnMeasurement stbd = measure_turn(VehicleParams{}, -1.0);
  EXPECT_LT(stbd.yaw_rate_rad_s, 0.0);
  EXPECT_LT(stbd.centre_m.y, 0.0);
  EXPECT_NEAR(stbd.drift_angle_rad, -port.drift_angle_rad, 1e-6);
}

TEST(Vehicle, WithTheRudderAmidshipsItSpiralsAtThePredictedRadius) {
  // The open-loop instability is real dynamics, not a numerical artefact: a small yaw
  // disturbance grows into the steady spiral that derive_vehicle predicts.
  const VehicleParams p;
  const DerivedVehicle d = derive_vehicle(p);
  const TurnMeasurement t = measure_turn_with_rudder(p, 0.0);
  // measure_turn starts straight: an exactly straight start stays straight (no disturbance).
  EXPECT_EQ(t.yaw_rate_rad_s, 0.0);
  class Still final : public FlowField {
   public:
    cpt::hal::Vec2 velocity_at(double, double) const override { return {}; }
  } still;
  Vehicle v(p, VehiclePose{{0.0, 0.0}, 0.0, 0.0, p.cruise_speed_mps});
  v.override_rudder(0.002);  // a nudge for one second, then amidships
  for (int i = 0; i < 100; ++i) v.step(0.01, still);
  v.override_rudder(0.0);
  for (int i = 0; i < 6000; ++i) v.step(0.01, still);
  const VehicleTruth tr = v.truth();
  const double radius = std::hypot(tr.surge_mps, tr.sway_mps) / tr.yaw_rate_rad_s;
  EXPECT_NEAR(radius, d.zero_rudder_spiral_radius_m, 0.01 * d.zero_rudder_spiral_radius_m);
}

TEST(Vehicle, TopSpeedIsTheMaximumSpeedParameter) {
  EXPECT_NEAR(measure_top_speed_mps(VehicleParams{}), 2.5, 0.005 * 2.5);
  VehicleParams p;
  p.max_speed_mps = 2.2;
  EXPECT_NEAR(measure_top_speed_mps(p), 2.2, 0.005 * 2.2);
}

// Stated bounds of the autopilots (the README repeats them): heading steps overshoot by at most
// 2 % of the step (and 1 degree), speed steps by at most 5 %; both settle into a 2 % band.
TEST(Autopilot, HeadingStepsSettleWithBoundedOvershoot) {
  const VehicleParams p;
  for (double step_deg : {10.0, 45.0, 90.0, -135.0}) {
    const StepResponse s = measure_heading_step(p, step_deg * kDeg);
    EXPECT_LE(s.overshoot_pct, 2.0) << step_deg;
    EXPECT_LE(s.overshoot, 1.0 * kDeg) << step_deg;
    // Full rudder turns at about U / R = 0.2 rad/s, so a step takes at least |step| / 0.2.
    EXPECT_GE(s.rise_time_s, 0.8 * std::abs(step_deg * kDeg) / 0.2 * 0.8) << step_deg;
    EXPECT_LT(s.settling_time_s, 30.0) << step_deg;
    EXPECT_LT(std::abs(s.final_error), 0.05 * kDeg) << step_deg;
  }
}

TEST(Autopilot, HeadingSetpointTakesTheShortWayRound) {
  // From heading 0 to 200 deg: the short way is 160 deg clockwise.
  const UniformCurrent still({0.0, 0.0});
  Vehicle v(VehicleParams{}, VehiclePose{{0.0, 0.0}, 0.0, 0.0, 2.0});
  v.set_setpoint({200.0 * kDeg, 2.0, 0.0});
  double min_unwrapped = 0.0;
  for (int i = 0; i < 4000; ++i) {
    v.step(0.01, still);
    min_unwrapped = std::min(min_unwrapped, v.unwrapped_heading_rad());
    EXPECT_LE(v.unwrapped_heading_rad(), 0.5 * kDeg);
  }
  EXPECT_NEAR(v.unwrapped_heading_rad(), -160.0 * kDeg, 0.1 * kDeg);
  EXPECT_NEAR(v.truth().heading_rad, -160.0 * kDeg, 0.1 * kDeg);
}

// A step still outside its band when the run ends has not settled: its settling time is
// NaN, not the run's length (60 s), which would read as "settled just in time".
TEST(Autopilot, AStepThatNeverSettlesHasNoSettlingTime) {
  VehicleParams sluggish;
  sluggish.heading_natural_frequency_rad_s = 0.01;
  const StepResponse s = measure_heading_step(sluggish, 10.0 * kDeg);
  EXPECT_TRUE(std::isnan(s.settling_time_s)) << s.settling_time_s;
  EXPECT_TRUE(std::isnan(s.rise_time_s)) << s.rise_time_s;
  EXPECT_GT(std::abs(s.final_error), s.settling_band);
}

TEST(Autopilot, SpeedStepsSettleWithBoundedOvershoot) {
  const VehicleParams p;
  for (auto [from, to] : {std::pair{2.0, 2.5}, {1.0, 2.0}, {2.0, 1.0}, {0.0, 2.0}}) {
    const StepResponse s = measure_speed_step(p, from, to);
    EXPECT_LE(s.overshoot_pct, 5.0) << from << " -> " << to;
    EXPECT_LT(s.settling_time_s, 30.0) << from << " -> " << to;
    EXPECT_LT(std::abs(s.final_error), 0.002) << from << " -> " << to;
  }
}

TEST(Autopilot, DepthFollowsAFirstOrderLagWithinItsRateLimit) {
  const VehicleParams p;
  const StepResponse s = measure_depth_step(p, 10.0);
  EXPECT_EQ(s.overshoot, 0.0);
  EXPECT_LT(std::abs(s.final_error), 0.01);
  // Never faster than max_depth_rate: samples are 0.1 s apart.
  double prev = 0.0;
  for (double z : s.samples) {
    EXPECT_LE(z - prev, p.max_depth_rate_mps * 0.1 + 1e-12);
    prev = z;
  }
  // Small steps are not rate-limited: exactly first order, 63.2 % after one time constant.
  const StepResponse small = measure_depth_step(p, 1.0, 10.0);
  EXPECT_NEAR(small.samples[49], 1.0 - std::exp(-1.0), 1e-9);
}

TEST(Autopilot, SetpointsAreClampedAndNonFiniteOnesIgnored) {
  Vehicle v(VehicleParams{});
  v.set_setpoint({1.0, 10.0, -5.0});
  EXPECT_EQ(v.setpoint().speed_mps, 2.5);
  EXPECT_EQ(v.setpoint().depth_m, 0.0);
  v.set_setpoint({std::nan(""), 1.0, std::nan("")});
  EXPECT_EQ(v.setpoint().heading_rad, 1.0);
  EXPECT_EQ(v.setpoint().speed_mps, 1.0);
  EXPECT_EQ(v.setpoint().depth_m, 0.0);
  v.set_setpoint({3.0 * kPi, 1.0, 200.0});
  EXPECT_NEAR(v.setpoint().heading_rad, kPi, 1e-12);
  EXPECT_EQ(v.setpoint().depth_m, 100.0);
}

// ---------------------------------------------------------------- currents ------------------

TEST(Vehicle, InAUniformCurrentTheGroundTrackIsTheWaterTrackPlusTheCurrent) {
  const Vec2 c{0.7, -0.3};
  const UniformCurrent current(c), still({0.0, 0.0});
  const VehiclePose start{{5.0, -2.0}, 0.3, 0.0, 2.0};
  Vehicle in_current(VehicleParams{}, start), in_still(VehicleParams{}, start);
  for (int i = 1; i <= 20000; ++i) {
    if (i % 1500 == 0) {  // a zig-zag, so the water track is not a straight line
      const double heading = (i / 1500) % 2 == 0 ? 1.2 : -0.8;
      in_current.set_setpoint({heading, 2.0, 0.0});
      in_still.set_setpoint({heading, 2.0, 0.0});
    }
    in_current.step(0.01, current);
    in_still.step(0.01, still);
    if (i % 500 == 0) {
      const double t = i * 0.01;
      const VehicleTruth a = in_current.truth(), b = in_still.truth();
      // The motion through the water does not see a uniform current at all: bit for bit.
      EXPECT_EQ(a.water_track_m, b.water_track_m);
      EXPECT_EQ(a.heading_rad, b.heading_rad);
      EXPECT_EQ(a.surge_mps, b.surge_mps);
      // Over ground it is displaced by the current times the time, to rounding.
      EXPECT_NEAR(a.position_m.x, b.position_m.x + c.x * t, 1e-9);
      EXPECT_NEAR(a.position_m.y, b.position_m.y + c.y * t, 1e-9);
      EXPECT_NEAR(a.position_m.x, start.position_m.x + a.water_track_m.x + c.x * t, 1e-9);
      EXPECT_NEAR(a.position_m.y, start.position_m.y + a.water_track_m.y + c.y * t, 1e-9);
      EXPECT_EQ(a.current_mps, c);
      EXPECT_NEAR(a.ground_velocity_mps.x, a.water_velocity_mps.x + c.x, 1e-15);
    }
  }
}

TEST(Vehicle, ADrifterIsCarriedByTheCurrentAtItsOwnPosition) {
  // At rest in the water (no thrust), the vehicle moves with the local current: in a shear
  // u = 0.1 y, at y = 5 it drifts east at 0.5 m/s.
  const ShearCurrent shear(0.1);
  Vehicle v(VehicleParams{}, VehiclePose{{0.0, 5.0}, 0.0, 0.0, 0.0});
  v.set_setpoint({0.0, 0.0, 0.0});
  for (int i = 0; i < 1000; ++i) v.step(0.01, shear);
  EXPECT_NEAR(v.truth().position_m.x, 0.5 * 10.0, 1e-9);
  EXPECT_NEAR(v.truth().position_m.y, 5.0, 1e-12);
  EXPECT_NEAR(v.truth().ground_velocity_mps.x, 0.5, 1e-12);
}

// A current that is not finite would make the state NaN for the rest of the run; it is the
// flow field's fault, so the vehicle says so, and it has not moved.
TEST(Vehicle, AFlowThatIsNotFiniteIsAnErrorNotAState) {
  Vehicle v(VehicleParams{}, VehiclePose{{3.0, 4.0}, 0.0, 0.0, 0.0});
  v.set_setpoint({0.5, 1.0, 0.0});
  for (double bad : {std::nan(""), std::numeric_limits<double>::infinity()}) {
    const UniformCurrent broken({0.1, bad});
    try {
      v.step(0.01, broken);
      FAIL() << "no exception for " << bad;
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "Vehicle: the flow at (3, 4) is not finite");
    }
    EXPECT_THROW(v.refresh_current(broken), std::runtime_error);
    EXPECT_EQ(v.truth().position_m.x, 3.0);
    EXPECT_EQ(v.truth().position_m.y, 4.0);
  }
}

TEST(Vehicle, RejectsBadInitialPoseAndStep) {
  EXPECT_THROW(Vehicle(VehicleParams{}, VehiclePose{{0.0, 0.0}, 0.0, 0.0, 3.0}),
               std::invalid_argument);
  EXPECT_THROW(Vehicle(VehicleParams{}, VehiclePose{{std::nan(""), 0.0}, 0.0, 0.0, 1.0}),
               std::invalid_argument);
  VehicleParams bad;
  bad.mass_kg = 0.0;
  EXPECT_THROW(Vehicle{bad}, std::invalid_argument);
  Vehicle v(VehicleParams{});
  const UniformCurrent still({0.0, 0.0});
  EXPECT_THROW(v.step(0.0, still), std::invalid_argument);
}

TEST(CircleFit, RecoversAKnownCircle) {
  std::vector<Vec2> pts;
  for (int i = 0; i < 50; ++i) {
    const double a = 0.1 * i;
    pts.push_back({3.0 + 7.0 * std::cos(a), -2.0 + 7.0 * std::sin(a)});
  }
  const CircleFit f = fit_circle(pts);
  EXPECT_NEAR(f.radius_m, 7.0, 1e-9);
  EXPECT_NEAR(f.centre_m.x, 3.0, 1e-9);
  EXPECT_NEAR(f.centre_m.y, -2.0, 1e-9);
  EXPECT_LT(f.rms_m, 1e-9);
}

}  // namespace
