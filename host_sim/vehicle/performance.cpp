#include "host_sim/vehicle/performance.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "firmware/sensing/angle.hpp"
#include "host_sim/vehicle/vehicle.hpp"

namespace cpt::sim {
namespace {

class StillWater final : public FlowField {
 public:
  hal::Vec2 velocity_at(double, double) const override { return {}; }
};

int steps_for(double seconds) {
  return static_cast<int>(std::lround(seconds / kPerformanceDt_s));
}

// Figures of a recorded response sampled every kPerformanceDt_s.
StepResponse analyse(const std::vector<double>& y, double initial, double target) {
  StepResponse s;
  s.initial = initial;
  s.target = target;
  const double step = target - initial;
  const double dir = step >= 0.0 ? 1.0 : -1.0;
  s.settling_band = 0.02 * std::abs(step);
  double t10 = -1.0, t90 = -1.0, peak = 0.0;
  double last_outside = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    const double t = static_cast<double>(i + 1) * kPerformanceDt_s;
    const double progress = (y[i] - initial) / step;
    if (t10 < 0.0 && progress >= 0.1) t10 = t;
    if (t90 < 0.0 && progress >= 0.9) t90 = t;
    peak = std::max(peak, dir * (y[i] - target));
    if (std::abs(y[i] - target) > s.settling_band) last_outside = t;
    if (i % 10 == 9) s.samples.push_back(y[i]);
  }
  s.rise_time_s = (t10 >= 0.0 && t90 >= 0.0) ? t90 - t10 : std::nan("");
  s.overshoot = peak;
  s.overshoot_pct = 100.0 * peak / std::abs(step);
  const bool settled = !y.empty() && std::abs(y.back() - target) <= s.settling_band;
  s.settling_time_s = settled ? last_outside : std::nan("");
  s.final_error = y.empty() ? std::nan("") : y.back() - target;
  return s;
}

}  // namespace

CircleFit fit_circle(const std::vector<hal::Vec2>& points) {
  if (points.size() < 3) throw std::invalid_argument("fit_circle needs at least 3 points");
  // x^2 + y^2 = 2 a x + 2 b y + c, linear in (a, b, c); radius^2 = c + a^2 + b^2.
  Eigen::MatrixXd a(static_cast<Eigen::Index>(points.size()), 3);
  Eigen::VectorXd rhs(static_cast<Eigen::Index>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    a(k, 0) = 2.0 * points[i].x;
    a(k, 1) = 2.0 * points[i].y;
    a(k, 2) = 1.0;
    rhs(k) = points[i].x * points[i].x + points[i].y * points[i].y;
  }
  const Eigen::Vector3d sol = a.colPivHouseholderQr().solve(rhs);
  CircleFit f;
  f.centre_m = {sol(0), sol(1)};
  f.radius_m = std::sqrt(sol(2) + sol(0) * sol(0) + sol(1) * sol(1));
  double sum = 0.0;
  for (const auto& p : points) {
    const double e = norm(p - f.centre_m) - f.radius_m;
    sum += e * e;
  }
  f.rms_m = std::sqrt(sum / static_cast<double>(points.size()));
  return f;
}

TurnMeasurement measure_turn_with_rudder(const VehicleParams& p, double rudder_rad) {
  StillWater water;
  Vehicle v(p, VehiclePose{{0.0, 0.0}, 0.0, 0.0, p.cruise_speed_mps});
  v.set_setpoint({0.0, p.cruise_speed_mps, 0.0});
  v.override_rudder(rudder_rad);
  // Let the turn settle (several time constants of the sway-yaw and surge dynamics), then
  // record one full turn and a bit.
  for (int i = 0; i < steps_for(40.0); ++i) v.step(kPerformanceDt_s, water);
  std::vector<hal::Vec2> track;
  const double start_heading = v.unwrapped_heading_rad();
  double period = 0.0;
  int i = 0;
  while (i < steps_for(600.0)) {
    v.step(kPerformanceDt_s, water);
    ++i;
    if (i % 5 == 0) track.push_back(v.truth().position_m);
    if (std::abs(v.unwrapped_heading_rad() - start_heading) >= 2.0 * std::numbers::pi) {
      period = i * kPerformanceDt_s;
      break;
    }
  }
  const VehicleTruth t = v.truth();
  TurnMeasurement m;
  m.rudder_rad = t.rudder_rad;
  if (track.size() >= 3) {
    const CircleFit f = fit_circle(track);
    m.radius_m = f.radius_m;
    m.fit_rms_m = f.rms_m;
    m.centre_m = f.centre_m;
  } else {
    m.radius_m = std::nan("");
  }
  m.surge_mps = t.surge_mps;
  m.sway_mps = t.sway_mps;
  m.yaw_rate_rad_s = t.yaw_rate_rad_s;
  const double course = std::atan2(t.ground_velocity_mps.y, t.ground_velocity_mps.x);
  m.drift_angle_rad = sensing::normalize_angle_rad(t.heading_rad - course);
  m.period_s = period > 0.0 ? period : std::nan("");
  return m;
}

TurnMeasurement measure_turn(const VehicleParams& p, double rudder_sign) {
  const DerivedVehicle d = derive_vehicle(p);
  return measure_turn_with_rudder(p, (rudder_sign >= 0.0 ? 1.0 : -1.0) * d.max_rudder_rad);
}

double measure_top_speed_mps(const VehicleParams& p) {
  StillWater water;
  Vehicle v(p, VehiclePose{{0.0, 0.0}, 0.0, 0.0, p.cruise_speed_mps});
  v.override_thrust(v.derived().max_thrust_n);
  double previous = 0.0;
  for (int block = 0; block < 100; ++block) {
    for (int i = 0; i < steps_for(10.0); ++i) v.step(kPerformanceDt_s, water);
    const double u = v.truth().surge_mps;
    if (std::abs(u - previous) < 1e-6) return u;
    previous = u;
  }
  return v.truth().surge_mps;
}

StepResponse measure_heading_step(const VehicleParams& p, double step_rad, double duration_s) {
  StillWater water;
  Vehicle v(p, VehiclePose{{0.0, 0.0}, 0.0, 0.0, p.cruise_speed_mps});
  v.set_setpoint({step_rad, p.cruise_speed_mps, 0.0});
  std::vector<double> y;
  for (int i = 0; i < steps_for(duration_s); ++i) {
    v.step(kPerformanceDt_s, water);
    y.push_back(v.unwrapped_heading_rad());
  }
  return analyse(y, 0.0, step_rad);
}

StepResponse measure_speed_step(const VehicleParams& p, double from_mps, double to_mps,
                                double duration_s) {
  StillWater water;
  Vehicle v(p, VehiclePose{{0.0, 0.0}, 0.0, 0.0, from_mps});
  v.set_setpoint({0.0, to_mps, 0.0});
  std::vector<double> y;
  for (int i = 0; i < steps_for(duration_s); ++i) {
    v.step(kPerformanceDt_s, water);
    y.push_back(v.truth().surge_mps);
  }
  return analyse(y, from_mps, to_mps);
}

StepResponse measure_depth_step(const VehicleParams& p, double depth_m, double duration_s) {
  StillWater water;
  Vehicle v(p, VehiclePose{{0.0, 0.0}, 0.0, 0.0, p.cruise_speed_mps});
  v.set_setpoint({0.0, p.cruise_speed_mps, depth_m});
  std::vector<double> y;
  for (int i = 0; i < steps_for(duration_s); ++i) {
    v.step(kPerformanceDt_s, water);
    y.push_back(v.truth().depth_m);
  }
  return analyse(y, 0.0, depth_m);
}

}  // namespace cpt::sim
