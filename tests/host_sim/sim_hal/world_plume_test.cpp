// The World with the real filament plume of the paper scenario: the vehicle is carried by the
// plume's own wind field, the fluorometer meets its filaments, and one seed reproduces the
// whole run (plume, vehicle, sensors) bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <numbers>
#include <vector>

#include "host_sim/plume/plume_model.hpp"
#include "host_sim/sim_hal/world.hpp"

namespace {

using cpt::hal::Status;
using cpt::hal::Vec2;
using namespace cpt::sim;

struct Record {
  std::vector<double> values;
  int reports = 0;
  int reports_in_dye = 0;
  double worst_reading_mismatch = 0.0;
  double worst_current_mismatch = 0.0;
};

// Holds station 10 m down-flow of the source, on the centre line (1 m/s through the water
// against the 1 m/s mean flow), while the meandering plume sweeps over the fluorometer.
Record run(std::uint64_t seed) {
  WorldConfig config;
  config.seed = seed;
  config.initial_pose = {{20.0, 0.0}, std::numbers::pi, 0.0, 1.0};
  config.fluorometer.time_constant_s = 0.0;  // reads the plume as it is, for the comparison
  World world(std::make_unique<PlumeModel>(paper_scenario(), seed), config);
  Record r;
  SimHal hal = world.hal();
  std::uint64_t last_report = 1;
  FunctionTick fw([&](std::uint64_t now) {
    cpt::hal::ChemicalSample c;
    if (hal.chemical.read(c) == Status::kOk && c.valid && c.time_us != last_report) {
      last_report = c.time_us;
      ++r.reports;
      // The report is the plume's concentration at the sensor's mounting point, now.
      const Vec2 at = Fluorometer::sensor_position(config.fluorometer, world.vehicle().truth());
      const double truth = world.environment().chemistry().concentration_at(at.x, at.y, 0.0);
      r.worst_reading_mismatch = std::max(r.worst_reading_mismatch, std::abs(c.concentration - truth));
      if (truth > 0.0) ++r.reports_in_dye;
      r.values.push_back(c.concentration);
    }
    if (now == 10'000) (void)hal.vehicle_command.send({now, std::numbers::pi, 1.0, 0.0});
  });
  world.set_firmware(&fw);
  for (int i = 0; i < 12000; ++i) {
    world.step();
    const VehicleTruth t = world.vehicle().truth();
    const Vec2 plume_flow = world.environment().flow().velocity_at(t.position_m.x, t.position_m.y);
    r.worst_current_mismatch = std::max(r.worst_current_mismatch, norm(plume_flow - t.current_mps));
    r.values.push_back(t.position_m.x);
    r.values.push_back(t.position_m.y);
  }
  return r;
}

TEST(WorldWithPlume, OneSeedReproducesPlumeVehicleAndSensorsBitForBit) {
  const Record a = run(2024);
  const Record b = run(2024);
  ASSERT_EQ(a.values.size(), b.values.size());
  EXPECT_EQ(std::memcmp(a.values.data(), b.values.data(), a.values.size() * sizeof(double)), 0);
  // The vehicle's current is the plume's wind at its position, at the same instant.
  EXPECT_EQ(a.worst_current_mismatch, 0.0);
  EXPECT_EQ(a.worst_reading_mismatch, 0.0);
  EXPECT_EQ(a.reports, 1201);  // 0 .. 120 s at 10 Hz
  // The meandering plume swept over the sensor a few times (9 reports for this seed).
  EXPECT_GT(a.reports_in_dye, 0);
  const Record c = run(2025);
  EXPECT_NE(std::memcmp(a.values.data(), c.values.data(),
                        std::min(a.values.size(), c.values.size()) * sizeof(double)),
            0);
}

}  // namespace
