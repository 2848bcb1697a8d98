// The simulated HAL back ends one by one: their Status contracts as hal/ documents them.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <sstream>
#include <vector>

#include "host_sim/sim_hal/sim_devices.hpp"

namespace {

using cpt::hal::Status;
using namespace cpt::sim;

std::vector<std::byte> bytes(std::initializer_list<int> v) {
  std::vector<std::byte> out;
  for (int b : v) out.push_back(static_cast<std::byte>(b));
  return out;
}

TEST(MemoryParameterStore, FollowsTheHalContract) {
  MemoryParameterStore store(8);
  std::array<std::byte, 16> buffer{};
  std::size_t length = 99;
  EXPECT_EQ(store.load(buffer, length), Status::kNoData);
  EXPECT_EQ(length, 99u);  // unchanged on any status but kOk
  const auto blob = bytes({1, 2, 3, 4, 5});
  ASSERT_EQ(store.store(blob), Status::kOk);
  ASSERT_EQ(store.load(buffer, length), Status::kOk);
  EXPECT_EQ(length, 5u);
  EXPECT_TRUE(std::equal(blob.begin(), blob.end(), buffer.begin()));
  // Too small a buffer: kCapacity, nothing copied, `length` unchanged.
  std::array<std::byte, 3> small{};
  length = 99;
  EXPECT_EQ(store.load(small, length), Status::kCapacity);
  EXPECT_EQ(length, 99u);
  EXPECT_EQ(small[0], std::byte{0});
  // A blob beyond the capacity is refused whole; the old one stays.
  EXPECT_EQ(store.store(bytes({9, 9, 9, 9, 9, 9, 9, 9, 9})), Status::kCapacity);
  ASSERT_EQ(store.load(buffer, length), Status::kOk);
  EXPECT_EQ(length, 5u);
  EXPECT_EQ(buffer[0], std::byte{1});
}

TEST(MemoryMissionLog, KeepsRecordsUpToItsCapacity) {
  MemoryMissionLog log(2);
  cpt::hal::LogRecord r;
  r.time_us = 10;
  r.event = cpt::hal::LogEvent::kDetection;
  r.values = {1.5, -2.25, 0.1, 0.0};
  EXPECT_EQ(log.write(r), Status::kOk);
  r.time_us = 20;
  EXPECT_EQ(log.write(r), Status::kOk);
  EXPECT_EQ(log.write(r), Status::kCapacity);
  EXPECT_EQ(log.records().size(), 2u);
  EXPECT_EQ(log.dropped(), 1u);
  std::ostringstream csv;
  log.write_csv(csv);
  EXPECT_EQ(csv.str(),
            "time_us,event,v0,v1,v2,v3\n"
            "10,2,1.5,-2.25,0.10000000000000001,0\n"
            "20,2,1.5,-2.25,0.10000000000000001,0\n");
}

TEST(SimWatchdog, BitesOnlyWhenArmedAndStarved) {
  SimClock clock;
  SimWatchdog dog(clock);
  dog.check(10'000'000);
  EXPECT_EQ(dog.bites(), 0u);  // not armed
  EXPECT_EQ(dog.arm(0), Status::kInvalidArgument);
  ASSERT_EQ(dog.arm(100), Status::kOk);
  for (std::uint64_t t = 0; t <= 1'000'000; t += 10'000) {
    clock.set(t);
    dog.kick();
    dog.check(t);
  }
  EXPECT_EQ(dog.bites(), 0u);
  // Starved: bites once the 100 ms have passed, then again every 100 ms.
  for (std::uint64_t t = 1'010'000; t <= 1'350'000; t += 10'000) dog.check(t);
  EXPECT_EQ(dog.bites(), 3u);
  EXPECT_EQ(dog.first_bite_us(), 1'110'000u);
}

cpt::hal::VehicleCommand command(double heading_rad, double speed_mps, double depth_m) {
  cpt::hal::VehicleCommand c;
  c.heading_rad = heading_rad;
  c.speed_mps = speed_mps;
  c.depth_m = depth_m;
  return c;
}

TEST(SimVehicleCommandSink, ForwardsFiniteSetpointsToTheAutopilots) {
  Vehicle vehicle(VehicleParams{});
  SimVehicleCommandSink sink(vehicle);
  cpt::hal::VehicleCommand c = command(1.0, 1.5, 3.0);
  ASSERT_EQ(sink.send(c), Status::kOk);
  EXPECT_EQ(vehicle.setpoint().heading_rad, 1.0);
  EXPECT_EQ(vehicle.setpoint().speed_mps, 1.5);
  EXPECT_EQ(vehicle.setpoint().depth_m, 3.0);
  c.speed_mps = std::nan("");
  EXPECT_EQ(sink.send(c), Status::kInvalidArgument);
  EXPECT_EQ(vehicle.setpoint().speed_mps, 1.5);  // not sent
  c.speed_mps = 2.0;
  sink.set_busy(true);
  EXPECT_EQ(sink.send(c), Status::kWouldBlock);
  EXPECT_EQ(vehicle.setpoint().speed_mps, 1.5);
  sink.set_busy(false);
  EXPECT_EQ(sink.send(c), Status::kOk);
  EXPECT_EQ(vehicle.setpoint().speed_mps, 2.0);
  EXPECT_EQ(sink.accepted(), 2u);
  EXPECT_EQ(sink.rejected(), 2u);
}

// The vehicle's autopilot holds the set-point on a compass that reads the bias too high, so
// the heading it flies is the set-point minus the bias; the payload's command is kept as sent.
TEST(SimVehicleCommandSink, AVehicleWithACompassBiasFliesTheSetpointMinusIt) {
  Vehicle vehicle(VehicleParams{});
  SimVehicleCommandSink sink(vehicle, 0.25);
  ASSERT_EQ(sink.send(command(1.0, 1.5, 3.0)), Status::kOk);
  EXPECT_DOUBLE_EQ(vehicle.setpoint().heading_rad, 0.75);
  EXPECT_EQ(sink.last().heading_rad, 1.0);
  EXPECT_EQ(vehicle.setpoint().speed_mps, 1.5);
}

TEST(SimSensors, ReportNoDataBeforeTheFirstSample) {
  Fluorometer f(FluorometerParams{}, 1, 2);
  Dvl d(DvlParams{}, 1, 2);
  NavigationModel n(NavigationParams{}, 1, 2);
  SimChemicalSensor chem(f);
  SimFlowSensor flow(d);
  SimNavigation nav(n);
  cpt::hal::ChemicalSample cs;
  cpt::hal::DvlSample ds;
  cpt::hal::NavigationSample ns;
  EXPECT_EQ(chem.read(cs), Status::kNoData);
  EXPECT_EQ(flow.latest(ds), Status::kNoData);
  EXPECT_EQ(nav.latest(ns), Status::kNoData);
}

// The fluorometer's receive queue: each new report queued once, read oldest first; a report
// that finds the queue full is lost and counted, the queued ones kept.
class Uniform final : public ChemicalField {
 public:
  double concentration_at(double, double, double) const override { return 5.0; }
};

struct ChemicalQueue : ::testing::Test {
  // A 100 Hz fluorometer stepped every 10 ms: a report on every step.
  ChemicalQueue() : model(params(), 1, 2) {}
  static FluorometerParams params() {
    FluorometerParams p;
    p.sample_rate_hz = 100.0;
    return p;
  }
  void step(SimChemicalSensor& sensor) {
    model.update(now_us, 0.01, VehicleTruth{}, field);
    sensor.capture();
    sensor.capture();  // a second look at the same report queues nothing
    now_us += 10'000;
  }
  Uniform field;
  Fluorometer model;
  std::uint64_t now_us = 0;
};

TEST_F(ChemicalQueue, EveryReportIsReadOnceInTheOrderTaken) {
  SimChemicalSensor sensor(model, 8);
  for (int i = 0; i < 5; ++i) step(sensor);
  EXPECT_EQ(sensor.waiting(), 5u);
  cpt::hal::ChemicalSample s;
  for (std::uint64_t i = 0; i < 5; ++i) {
    ASSERT_EQ(sensor.read(s), Status::kOk);
    EXPECT_EQ(s.time_us, i * 10'000);
    EXPECT_EQ(s.concentration, 5.0);
  }
  EXPECT_EQ(sensor.read(s), Status::kNoData);
  EXPECT_EQ(sensor.overruns(), 0u);
}

TEST_F(ChemicalQueue, AReportThatFindsTheQueueFullIsCountedAndTheQueuedOnesKept) {
  SimChemicalSensor sensor(model, 4);
  for (int i = 0; i < 7; ++i) step(sensor);
  EXPECT_EQ(sensor.waiting(), 4u);
  EXPECT_EQ(sensor.overruns(), 3u);
  cpt::hal::ChemicalSample s;
  ASSERT_EQ(sensor.read(s), Status::kOk);
  EXPECT_EQ(s.time_us, 0u);  // the oldest stays first
  step(sensor);              // room again: the next report is queued behind the rest
  EXPECT_EQ(sensor.waiting(), 4u);
  EXPECT_EQ(sensor.overruns(), 3u);
  for (std::uint64_t t : {10'000u, 20'000u, 30'000u, 70'000u}) {
    ASSERT_EQ(sensor.read(s), Status::kOk);
    EXPECT_EQ(s.time_us, t);
  }
}

}  // namespace
