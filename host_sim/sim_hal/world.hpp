#pragma once
// The lock-step world: it owns simulated time. Each step of dt:
//
//   1. the vehicle advances through the flow of the environment at time t;
//   2. the environment (plume, flow) advances to t + dt;
//   3. the sensors observe vehicle and environment at t + dt and report when due;
//   4. the HAL clock is set to t + dt and the firmware hook runs at that time (the payload
//      application's scheduler: it reads the HAL and sends set-points, which the vehicle's
//      autopilots act on from the next step);
//   5. the watchdog is checked.
//
// One seed determines the run: each sensor draws from its own stream (stream_seed(seed,
// purpose, index)); the environment is built by the caller with the same seed (e.g.
// PlumeModel(params, config.seed)), whose own purposes keep its streams apart.
#include <cstdint>
#include <functional>
#include <memory>
#include <utility>

#include "host_sim/plume/environment.hpp"
#include "host_sim/sensors/dvl.hpp"
#include "host_sim/sensors/fluorometer.hpp"
#include "host_sim/sensors/navigation.hpp"
#include "host_sim/sim_hal/sim_devices.hpp"
#include "host_sim/vehicle/vehicle.hpp"

namespace cpt::sim {

// What the World calls at each step. The payload application of the firmware is adapted to
// it (FunctionTick, or a class forwarding to its scheduler's run_once).
class FirmwareTick {
 public:
  virtual ~FirmwareTick() = default;
  virtual void run_once(std::uint64_t now_us) = 0;
};

// A FirmwareTick from any callable, e.g. [&](auto now) { app.run_once(now); }.
class FunctionTick final : public FirmwareTick {
 public:
  explicit FunctionTick(std::function<void(std::uint64_t)> f) : f_(std::move(f)) {}
  void run_once(std::uint64_t now_us) override { f_(now_us); }

 private:
  std::function<void(std::uint64_t)> f_;
};

struct WorldConfig {
  std::uint64_t seed = 1;
  double dt_s = 0.01;  // the paper scenario's physics step; a whole number of microseconds
  VehicleParams vehicle;
  VehiclePose initial_pose;
  FluorometerParams fluorometer;
  DvlParams dvl;
  NavigationParams navigation;
  std::size_t parameter_store_bytes = 4096;
  std::size_t mission_log_records = 1'000'000;

  // Throws std::invalid_argument naming the field (sub-structs validate themselves).
  void validate() const;
};

// References to every HAL back end, for the firmware's composition root.
struct SimHal {
  hal::Clock& clock;
  hal::ChemicalSensor& chemical;
  hal::FlowSensor& flow;
  hal::NavigationSource& navigation;
  hal::VehicleCommandSink& vehicle_command;
  hal::ParameterStore& parameters;
  hal::MissionLog& log;
  hal::Watchdog& watchdog;
};

class World {
 public:
  World(std::unique_ptr<Environment> environment, const WorldConfig& config);
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  SimHal hal();
  // The hook run after each step; nullptr runs the physics alone. Not owned.
  void set_firmware(FirmwareTick* firmware) { firmware_ = firmware; }

  void step();
  // Steps until at least `seconds` more of simulated time have passed.
  void run_for(double seconds);

  std::uint64_t now_us() const { return clock_.now_us(); }
  std::uint64_t steps() const { return steps_; }
  std::uint64_t dt_us() const { return dt_us_; }
  const WorldConfig& config() const { return config_; }

  // Truth and the models behind the HAL, for tests, logging of truth and figures.
  Vehicle& vehicle() { return vehicle_; }
  const Vehicle& vehicle() const { return vehicle_; }
  const Environment& environment() const { return *environment_; }
  const Fluorometer& fluorometer() const { return fluorometer_; }
  const Dvl& dvl() const { return dvl_; }
  const NavigationModel& navigation() const { return navigation_; }
  SimVehicleCommandSink& command_sink() { return command_sink_; }
  MemoryParameterStore& parameter_store() { return parameter_store_; }
  MemoryMissionLog& mission_log() { return mission_log_; }
  SimWatchdog& watchdog() { return watchdog_; }

 private:
  void observe();

  WorldConfig config_;
  std::uint64_t dt_us_;
  double dt_s_;
  std::unique_ptr<Environment> environment_;
  Vehicle vehicle_;
  Fluorometer fluorometer_;
  Dvl dvl_;
  NavigationModel navigation_;
  SimClock clock_;
  SimChemicalSensor chemical_sensor_;
  SimFlowSensor flow_sensor_;
  SimNavigation navigation_source_;
  SimVehicleCommandSink command_sink_;
  MemoryParameterStore parameter_store_;
  MemoryMissionLog mission_log_;
  SimWatchdog watchdog_;
  FirmwareTick* firmware_ = nullptr;
  std::uint64_t steps_ = 0;
};

}  // namespace cpt::sim
