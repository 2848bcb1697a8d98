#include "host_sim/mission/scenario.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace cpt::sim {
namespace {

void require(bool ok, const std::string& field, const std::string& what) {
  if (!ok) throw std::invalid_argument("scenario." + field + ": " + what);
}

}  // namespace

WorldConfig Scenario::default_world_config() {
  WorldConfig w;
  w.dt_s = 0.01;
  // Start at home, pointing at the operation area, at rest.
  const app::MissionParams mission{};
  w.initial_pose.position_m = mission.home_m;
  w.initial_pose.heading_rad = std::numbers::pi;
  w.initial_pose.depth_m = mission.depth_m;
  w.initial_pose.surge_mps = 0.0;
  // The firmware logs a few records per second: 20 000 hold 4000 s of a mission.
  w.mission_log_records = 20'000;
  return w;
}

PlumeParams Scenario::default_plume() {
  PlumeParams p = paper_scenario();
  p.source_depth_m = app::MissionParams{}.depth_m;
  return p;
}

void Scenario::validate() const {
  plume.validate();
  world.validate();
  require(hal::ok(firmware.validate()), "firmware", "invalid firmware parameters");
  require(std::isfinite(plume_warmup_s) && plume_warmup_s >= 0 && plume_warmup_s <= 3600,
          "plume_warmup_s", "must be in [0, 3600]");
  require(std::isfinite(success_radius_m) && success_radius_m > 0, "success_radius_m",
          "must be > 0");
  require(std::isfinite(return_limit_s) && return_limit_s > 0 && return_limit_s <= 1e5,
          "return_limit_s", "must be in (0, 1e5]");
  require(std::isfinite(home_radius_m) && home_radius_m > 0, "home_radius_m", "must be > 0");
}

}  // namespace cpt::sim
