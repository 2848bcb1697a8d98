#pragma once
// The simulated HAL back ends. Each implements one hal/ interface over a model of
// host_sim; the firmware sees nothing else of the simulation.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <iosfwd>
#include <optional>
#include <span>
#include <vector>

#include "firmware/sensing/counter.hpp"
#include "hal/chemical_sensor.hpp"
#include "hal/clock.hpp"
#include "hal/flow_sensor.hpp"
#include "hal/mission_log.hpp"
#include "hal/navigation_source.hpp"
#include "hal/parameter_store.hpp"
#include "hal/vehicle_command_sink.hpp"
#include "hal/watchdog.hpp"
#include "host_sim/sensors/dvl.hpp"
#include "host_sim/sensors/fluorometer.hpp"
#include "host_sim/sensors/navigation.hpp"
#include "host_sim/vehicle/vehicle.hpp"

namespace cpt::sim {

// Simulated time, set by the lock-step World: it does not move while the firmware runs, so the
// scheduler measures zero execution time (budgets are checked by the benchmarks instead).
class SimClock final : public hal::Clock {
 public:
  std::uint64_t now_us() const override { return now_us_; }
  // Only forward; the World never steps back.
  void set(std::uint64_t now_us) { now_us_ = now_us; }

 private:
  std::uint64_t now_us_ = 0;
};

// The fluorometer's receive queue, as a board's serial driver keeps one: the World calls
// capture() after every physics step, which queues the model's report if it is new; the
// firmware reads them off in order. A report that finds the queue full is lost and counted.
class SimChemicalSensor final : public hal::ChemicalSensor {
 public:
  static constexpr std::size_t kDefaultCapacity = 64;  // 0.64 s of a 100 Hz sensor

  explicit SimChemicalSensor(const Fluorometer& model, std::size_t capacity = kDefaultCapacity)
      : model_(model), capacity_(capacity == 0 ? 1 : capacity) {}

  // Queues the model's newest report unless it is the one queued last.
  void capture() {
    const std::optional<hal::ChemicalSample>& s = model_.latest();
    if (!s || s->time_us == last_captured_us_) return;
    last_captured_us_ = s->time_us;
    if (queue_.size() == capacity_) {
      sensing::saturating_increment(overruns_);
      return;
    }
    queue_.push_back(*s);
  }

  hal::Status read(hal::ChemicalSample& out) override {
    if (queue_.empty()) return hal::Status::kNoData;
    out = queue_.front();
    queue_.pop_front();
    return hal::Status::kOk;
  }
  std::uint32_t overruns() const override { return overruns_; }
  std::size_t waiting() const { return queue_.size(); }

 private:
  const Fluorometer& model_;
  std::size_t capacity_;
  std::deque<hal::ChemicalSample> queue_;  // oldest first, at most capacity_
  std::optional<std::uint64_t> last_captured_us_;
  std::uint32_t overruns_ = 0;
};

class SimFlowSensor final : public hal::FlowSensor {
 public:
  explicit SimFlowSensor(const Dvl& model) : model_(model) {}
  hal::Status latest(hal::DvlSample& out) override {
    if (!model_.latest()) return hal::Status::kNoData;
    out = *model_.latest();
    return hal::Status::kOk;
  }

 private:
  const Dvl& model_;
};

class SimNavigation final : public hal::NavigationSource {
 public:
  explicit SimNavigation(const NavigationModel& model) : model_(model) {}
  hal::Status latest(hal::NavigationSample& out) override {
    if (!model_.latest()) return hal::Status::kNoData;
    out = *model_.latest();
    return hal::Status::kOk;
  }

 private:
  const NavigationModel& model_;
};

// Forwards the payload's set-points to the vehicle's autopilots, as the CAN link to the
// vehicle computer does. Rejects non-finite set-points; set_busy(true) makes it answer
// kWouldBlock (a full CAN transmit queue) for fault-injection tests. The vehicle's heading
// autopilot holds the set-point on its compass, which reads `compass_bias_rad` more than the
// true heading (navigation.heading_bias_deg): it so flies the set-point minus the bias.
class SimVehicleCommandSink final : public hal::VehicleCommandSink {
 public:
  explicit SimVehicleCommandSink(Vehicle& vehicle, double compass_bias_rad = 0.0)
      : vehicle_(vehicle), compass_bias_rad_(compass_bias_rad) {}
  hal::Status send(const hal::VehicleCommand& c) override {
    if (!std::isfinite(c.heading_rad) || !std::isfinite(c.speed_mps) ||
        !std::isfinite(c.depth_m)) {
      ++rejected_;
      return hal::Status::kInvalidArgument;
    }
    if (busy_) {
      ++rejected_;
      return hal::Status::kWouldBlock;
    }
    const double true_heading_rad =
        compass_bias_rad_ == 0.0 ? c.heading_rad : c.heading_rad - compass_bias_rad_;
    vehicle_.set_setpoint({true_heading_rad, c.speed_mps, c.depth_m});
    last_ = c;
    ++accepted_;
    return hal::Status::kOk;
  }
  void set_busy(bool busy) { busy_ = busy; }
  std::uint64_t accepted() const { return accepted_; }
  std::uint64_t rejected() const { return rejected_; }
  const hal::VehicleCommand& last() const { return last_; }

 private:
  Vehicle& vehicle_;
  double compass_bias_rad_;
  hal::VehicleCommand last_{};
  std::uint64_t accepted_ = 0;
  std::uint64_t rejected_ = 0;
  bool busy_ = false;
};

// The parameter blob in memory, at most `capacity` bytes.
class MemoryParameterStore final : public hal::ParameterStore {
 public:
  explicit MemoryParameterStore(std::size_t capacity = 4096) : capacity_(capacity) {}
  hal::Status load(std::span<std::byte> out, std::size_t& length) override;
  hal::Status store(std::span<const std::byte> blob) override;
  bool empty() const { return !has_blob_; }
  const std::vector<std::byte>& blob() const { return blob_; }

 private:
  std::size_t capacity_;
  std::vector<std::byte> blob_;
  bool has_blob_ = false;
};

// The mission log in memory, at most `capacity` records (kCapacity beyond).
class MemoryMissionLog final : public hal::MissionLog {
 public:
  // The whole capacity is reserved here, so that write() never allocates: the firmware's
  // calls into its HAL stay allocation-free during a mission, as on the board.
  explicit MemoryMissionLog(std::size_t capacity = 1'000'000) : capacity_(capacity) {
    records_.reserve(capacity);
  }
  hal::Status write(const hal::LogRecord& record) override;
  const std::vector<hal::LogRecord>& records() const { return records_; }
  std::uint64_t dropped() const { return dropped_; }
  // CSV: time_us,event,v0,v1,v2,v3 with a header line; doubles with round-trip precision.
  void write_csv(std::ostream& out) const;

 private:
  std::size_t capacity_;
  std::vector<hal::LogRecord> records_;
  std::uint64_t dropped_ = 0;
};

// A watchdog on simulated time. The World checks it after every firmware tick: when the
// firmware has not kicked it within the timeout, it "bites" (a board would reset). The
// simulator records the bite and re-arms the window, so a test sees every starvation.
class SimWatchdog final : public hal::Watchdog {
 public:
  explicit SimWatchdog(const hal::Clock& clock) : clock_(clock) {}
  hal::Status arm(std::uint32_t timeout_ms) override {
    if (timeout_ms == 0) return hal::Status::kInvalidArgument;
    timeout_us_ = static_cast<std::uint64_t>(timeout_ms) * 1000u;
    armed_ = true;
    last_kick_us_ = clock_.now_us();
    return hal::Status::kOk;
  }
  void kick() override { last_kick_us_ = clock_.now_us(); ++kicks_; }
  void check(std::uint64_t now_us) {
    if (!armed_ || now_us - last_kick_us_ <= timeout_us_) return;
    if (bites_ == 0) first_bite_us_ = now_us;
    ++bites_;
    last_kick_us_ = now_us;
  }
  bool armed() const { return armed_; }
  std::uint64_t bites() const { return bites_; }
  std::uint64_t kicks() const { return kicks_; }
  std::uint64_t first_bite_us() const { return first_bite_us_; }

 private:
  const hal::Clock& clock_;
  std::uint64_t timeout_us_ = 0;
  std::uint64_t last_kick_us_ = 0;
  std::uint64_t bites_ = 0;
  std::uint64_t kicks_ = 0;
  std::uint64_t first_bite_us_ = 0;
  bool armed_ = false;
};

}  // namespace cpt::sim
