// The lock-step World: time, the order of a step, the firmware hook reading only the HAL,
// closed loop through the command sink, and reproducibility from one seed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <numbers>
#include <vector>

#include "host_sim/sim_hal/world.hpp"

namespace {

using cpt::hal::Status;
using cpt::hal::Vec2;
using namespace cpt::sim;

// A uniform current and a dye concentration that is C for x >= 30 (a step in space), with a
// clock of its own so the World's ordering can be checked.
class TestEnvironment final : public Environment {
 public:
  class Flow final : public FlowField {
   public:
    Vec2 c;
    Vec2 velocity_at(double, double) const override { return c; }
  };
  class Chem final : public ChemicalField {
   public:
    double concentration_at(double x, double, double) const override {
      return x >= 30.0 ? 100.0 : 0.0;
    }
  };
  explicit TestEnvironment(Vec2 current) { flow_.c = current; }
  void advance(double dt_s) override { t_ += dt_s; ++advances; }
  double time_s() const override { return t_; }
  const FlowField& flow() const override { return flow_; }
  const ChemicalField& chemistry() const override { return chem_; }
  int advances = 0;

 private:
  double t_ = 0.0;
  Flow flow_;
  Chem chem_;
};

WorldConfig noisy_config(std::uint64_t seed) {
  WorldConfig c;
  c.seed = seed;
  c.initial_pose = {{0.0, 0.0}, 0.0, 0.0, 2.0};
  c.fluorometer.noise_std = 5.0;
  c.fluorometer.dropout_probability = 0.05;
  c.dvl.dropout_probability = 0.05;
  c.navigation.dropout_probability = 0.05;
  return c;
}

// A stand-in for the payload application: reads the HAL only, zig-zags on its navigation
// heading, logs detections, kicks the watchdog, and records everything it saw.
class ZigZagFirmware final : public FirmwareTick {
 public:
  explicit ZigZagFirmware(SimHal hal) : hal_(hal) {}
  void run_once(std::uint64_t now_us) override {
    ++ticks;
    clock_matches = clock_matches && hal_.clock.now_us() == now_us;
    hal_.watchdog.kick();
    cpt::hal::NavigationSample nav;
    if (hal_.navigation.latest(nav) == Status::kOk && nav.valid) {
      seen.push_back(nav.position_m.x);
      seen.push_back(nav.position_m.y);
      seen.push_back(nav.heading_rad);
    }
    cpt::hal::DvlSample dvl;
    if (hal_.flow.latest(dvl) == Status::kOk) {
      seen.push_back(dvl.bottom_velocity_mps.x);
      seen.push_back(dvl.water_velocity_mps.y);
      seen.push_back(static_cast<double>(dvl.time_us));
    }
    cpt::hal::ChemicalSample chem;
    if (hal_.chemical.read(chem) == Status::kOk) {
      seen.push_back(chem.concentration);
      if (chem.valid && chem.concentration > 50.0) {
        (void)hal_.log.write({now_us, cpt::hal::LogEvent::kDetection,
                              {nav.position_m.x, nav.position_m.y, chem.concentration, 0.0}});
      }
    }
    if (now_us % 5'000'000 == 0) {  // every 5 s, swap between two headings
      const double heading = (now_us / 5'000'000) % 2 == 0 ? 0.6 : -0.6;
      (void)hal_.vehicle_command.send({now_us, heading, 2.0, 2.0});
    }
  }
  std::vector<double> seen;
  std::uint64_t ticks = 0;
  bool clock_matches = true;

 private:
  SimHal hal_;
};

struct RunRecord {
  std::vector<double> seen;
  std::vector<double> truth;
  std::size_t log_records = 0;
};

RunRecord run(const WorldConfig& config, double seconds) {
  World world(std::make_unique<TestEnvironment>(Vec2{0.5, 0.2}), config);
  ZigZagFirmware fw(world.hal());
  world.set_firmware(&fw);
  RunRecord r;
  for (std::uint64_t i = 0; i < static_cast<std::uint64_t>(seconds * 100); ++i) {
    world.step();
    const VehicleTruth t = world.vehicle().truth();
    r.truth.push_back(t.position_m.x);
    r.truth.push_back(t.position_m.y);
    r.truth.push_back(t.heading_rad);
    r.truth.push_back(t.rudder_rad);
  }
  r.seen = std::move(fw.seen);
  r.log_records = world.mission_log().records().size();
  return r;
}

bool bitwise_equal(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

TEST(World, TheSameSeedReproducesARunBitForBit) {
  const RunRecord a = run(noisy_config(1234), 60.0);
  const RunRecord b = run(noisy_config(1234), 60.0);
  ASSERT_GT(a.seen.size(), 1000u);
  EXPECT_TRUE(bitwise_equal(a.seen, b.seen));
  EXPECT_TRUE(bitwise_equal(a.truth, b.truth));
  EXPECT_EQ(a.log_records, b.log_records);
  EXPECT_GT(a.log_records, 0u);  // the run crossed into the dye
  // Another seed gives other sensor noise, so other readings.
  const RunRecord c = run(noisy_config(1235), 60.0);
  EXPECT_FALSE(bitwise_equal(a.seen, c.seen));
}

TEST(World, EachPurposeHasItsOwnStream) {
  // Changing the fluorometer's noise must not change a single DVL or navigation value.
  WorldConfig quiet = noisy_config(77), loud = noisy_config(77);
  loud.fluorometer.noise_std = 50.0;
  World a(std::make_unique<TestEnvironment>(Vec2{0.5, 0.2}), quiet);
  World b(std::make_unique<TestEnvironment>(Vec2{0.5, 0.2}), loud);
  bool chem_differs = false;
  for (int i = 0; i < 3000; ++i) {
    a.step();
    b.step();
    const auto& da = *a.dvl().latest();
    const auto& db = *b.dvl().latest();
    ASSERT_EQ(std::memcmp(&da.bottom_velocity_mps, &db.bottom_velocity_mps, sizeof(Vec2)), 0);
    ASSERT_EQ(std::memcmp(&da.water_velocity_mps, &db.water_velocity_mps, sizeof(Vec2)), 0);
    const auto& na = *a.navigation().latest();
    const auto& nb = *b.navigation().latest();
    ASSERT_EQ(std::memcmp(&na.position_m, &nb.position_m, sizeof(Vec2)), 0);
    const double ca = a.fluorometer().latest()->concentration;
    const double cb = b.fluorometer().latest()->concentration;
    chem_differs = chem_differs || (ca != cb && !std::isnan(ca));
  }
  EXPECT_TRUE(chem_differs);
}

// The navigation's heading bias is the vehicle's compass error, and the compass is what the
// DVL's velocities are rotated with and what the heading autopilot holds: the flow the payload
// measures turns by the bias, and the vehicle flies its set-point minus the bias.
TEST(World, TheHeadingBiasIsTheCompassOfTheDvlAndTheAutopilot) {
  WorldConfig config;
  config.dvl.bottom_noise_std_mps = 0.0;
  config.dvl.water_noise_std_mps = 0.0;
  config.navigation.heading_bias_rad = 0.2;
  const Vec2 current{0.5, 0.2};
  World world(std::make_unique<TestEnvironment>(current), config);
  cpt::hal::VehicleCommand c;
  c.heading_rad = 1.0;
  c.speed_mps = 2.0;
  c.depth_m = 1.0;
  ASSERT_EQ(world.hal().vehicle_command.send(c), cpt::hal::Status::kOk);
  world.run_for(60.0);
  EXPECT_NEAR(world.vehicle().truth().heading_rad, 0.8, 0.01);
  const auto& dvl = *world.dvl().latest();
  const Vec2 flow = dvl.bottom_velocity_mps - dvl.water_velocity_mps;
  EXPECT_NEAR(std::atan2(flow.y, flow.x), std::atan2(current.y, current.x) + 0.2, 1e-9);
  EXPECT_NEAR(cpt::hal::norm(flow), cpt::hal::norm(current), 1e-9);
}

TEST(World, StepsInLockStepAndRunsTheFirmwareAtTheNewTime) {
  WorldConfig config;
  auto env = std::make_unique<TestEnvironment>(Vec2{0.0, 0.0});
  TestEnvironment* env_view = env.get();
  World world(std::move(env), config);
  std::vector<std::uint64_t> ticks;
  std::vector<double> env_time_at_tick;
  FunctionTick fw([&](std::uint64_t now) {
    ticks.push_back(now);
    env_time_at_tick.push_back(world.environment().time_s());
  });
  // Sensors have reported at t = 0 before any step.
  cpt::hal::NavigationSample nav;
  ASSERT_EQ(world.hal().navigation.latest(nav), Status::kOk);
  EXPECT_EQ(nav.time_us, 0u);
  world.set_firmware(&fw);
  world.run_for(1.0);
  ASSERT_EQ(ticks.size(), 100u);
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    EXPECT_EQ(ticks[i], (i + 1) * 10'000u);
    // The environment has already advanced to the tick's time.
    EXPECT_NEAR(env_time_at_tick[i], static_cast<double>(i + 1) * 0.01, 1e-9);
  }
  EXPECT_EQ(env_view->advances, 100);
  EXPECT_EQ(world.now_us(), 1'000'000u);
  cpt::hal::DvlSample dvl;
  ASSERT_EQ(world.hal().flow.latest(dvl), Status::kOk);
  EXPECT_EQ(dvl.time_us, 800'000u);  // 2.5 Hz: 0, 0.4, 0.8 s
  // 10 Hz: the reports of 0, 0.1, ..., 1.0 s wait in the fluorometer's queue, in order.
  cpt::hal::ChemicalSample chem;
  for (std::uint64_t i = 0; i <= 10; ++i) {
    ASSERT_EQ(world.hal().chemical.read(chem), Status::kOk);
    EXPECT_EQ(chem.time_us, i * 100'000u);
  }
  EXPECT_EQ(world.hal().chemical.read(chem), Status::kNoData);
  EXPECT_EQ(world.hal().chemical.overruns(), 0u);
}

TEST(World, TheFirmwareSteersTheVehicleThroughTheHal) {
  // A minimal closed loop: command heading 90 deg (north) at 2 m/s; with a 0.5 m/s current
  // east the DVL's flow estimate finds the current and the navigation finds the heading.
  WorldConfig config;
  config.initial_pose = {{0.0, 0.0}, 0.0, 0.0, 2.0};
  World world(std::make_unique<TestEnvironment>(Vec2{0.5, 0.0}), config);
  SimHal hal = world.hal();
  Vec2 flow_sum{};
  int flow_n = 0;
  std::uint64_t last_ping = 1;
  FunctionTick fw([&](std::uint64_t now) {
    if (now == 10'000) (void)hal.vehicle_command.send({now, std::numbers::pi / 2.0, 2.0, 0.0});
    cpt::hal::DvlSample d;
    if (hal.flow.latest(d) == Status::kOk && d.time_us > 30'000'000 && d.time_us != last_ping) {
      last_ping = d.time_us;
      flow_sum = flow_sum + (d.bottom_velocity_mps - d.water_velocity_mps);
      ++flow_n;
    }
  });
  world.set_firmware(&fw);
  world.run_for(60.0);
  cpt::hal::NavigationSample nav;
  ASSERT_EQ(hal.navigation.latest(nav), Status::kOk);
  EXPECT_NEAR(nav.heading_rad, std::numbers::pi / 2.0, 0.05);
  EXPECT_NEAR(world.vehicle().truth().heading_rad, std::numbers::pi / 2.0, 1e-3);
  // Flow estimate from 75 pings: noise std per ping sqrt(0.01^2 + 0.02^2) = 0.022 m/s.
  ASSERT_EQ(flow_n, 75);
  EXPECT_NEAR(flow_sum.x / flow_n, 0.5, 0.01);
  EXPECT_NEAR(flow_sum.y / flow_n, 0.0, 0.01);
  // Over ground it crabs: north at about 2 m/s plus 0.5 m/s east.
  EXPECT_NEAR(world.vehicle().truth().ground_velocity_mps.x, 0.5, 0.01);
}

TEST(World, CountsWatchdogBitesWhenTheFirmwareStopsKicking) {
  World world(std::make_unique<TestEnvironment>(Vec2{}), WorldConfig{});
  SimHal hal = world.hal();
  ASSERT_EQ(hal.watchdog.arm(200), Status::kOk);
  bool alive = true;
  FunctionTick fw([&](std::uint64_t) {
    if (alive) hal.watchdog.kick();
  });
  world.set_firmware(&fw);
  world.run_for(2.0);
  EXPECT_EQ(world.watchdog().bites(), 0u);
  alive = false;
  world.run_for(1.0);
  EXPECT_EQ(world.watchdog().bites(), 4u);  // 2.21, 2.42, 2.63, 2.84 s
  EXPECT_EQ(world.watchdog().first_bite_us(), 2'210'000u);
}

TEST(World, ValidatesItsConfiguration) {
  WorldConfig c;
  c.dt_s = 0.0100005;  // not a whole number of microseconds
  EXPECT_THROW(World(std::make_unique<TestEnvironment>(Vec2{}), c), std::invalid_argument);
  c = {};
  c.dvl.ping_rate_hz = -1.0;
  EXPECT_THROW(World(std::make_unique<TestEnvironment>(Vec2{}), c), std::invalid_argument);
  EXPECT_THROW(World(nullptr, WorldConfig{}), std::invalid_argument);
}

// A sensor reports at most once a physics step, so a rate above 1/dt would silently be the
// physics rate: it is refused, naming the sensor, and allowed once the step is short enough.
TEST(World, RefusesASensorFasterThanThePhysicsStep) {
  WorldConfig c;
  c.dt_s = 0.01;
  c.fluorometer.sample_rate_hz = 100.0;  // once a step: allowed
  EXPECT_NO_THROW(World(std::make_unique<TestEnvironment>(Vec2{}), c));
  c.fluorometer.sample_rate_hz = 1000.0;
  try {
    World world(std::make_unique<TestEnvironment>(Vec2{}), c);
    FAIL() << "a 1000 Hz fluorometer at dt 0.01 s was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("FluorometerParams.sample_rate_hz (1000 Hz) must be at "
                                         "most the physics rate 1/dt_s (100 Hz)"),
              std::string::npos)
        << e.what();
  }
  c.dt_s = 0.001;
  World fast(std::make_unique<TestEnvironment>(Vec2{}), c);
  fast.run_for(0.05);
  std::uint64_t samples = 0;
  cpt::hal::ChemicalSample chem;
  while (fast.hal().chemical.read(chem) == Status::kOk) {
    EXPECT_EQ(chem.time_us, samples * 1'000u);  // t = 0, 1 ms, ..., 50 ms: every one
    ++samples;
  }
  EXPECT_EQ(samples, 51u);
  EXPECT_EQ(fast.hal().chemical.overruns(), 0u);
  c = {};
  c.navigation.rate_hz = 200.0;
  EXPECT_THROW(World(std::make_unique<TestEnvironment>(Vec2{}), c), std::invalid_argument);
  c = {};
  c.dvl.ping_rate_hz = 101.0;  // its own range ends at 100 Hz
  EXPECT_THROW(World(std::make_unique<TestEnvironment>(Vec2{}), c), std::invalid_argument);
}

}  // namespace
