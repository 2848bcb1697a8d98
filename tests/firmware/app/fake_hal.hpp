#pragma once
// A HAL whose every sample the test sets by hand, and which records what the application
// sends. For specifying the payload application without any physics.
#include <deque>
#include <vector>

#include "firmware/app/payload_app.hpp"

namespace cpt::test {

struct FakeHal final : hal::Clock,
                       hal::ChemicalSensor,
                       hal::FlowSensor,
                       hal::NavigationSource,
                       hal::VehicleCommandSink,
                       hal::MissionLog,
                       hal::Watchdog {
  std::uint64_t now = 0;
  std::deque<hal::ChemicalSample> chemical;  // the sensor's queue, oldest first
  std::uint32_t chemical_overruns = 0;
  hal::DvlSample dvl{};
  hal::NavigationSample nav{};
  bool have_dvl = false, have_nav = false;
  // A device fault to report instead of the sample (kOk: none), per sensor, and the
  // watchdog's answer to arm().
  hal::Status chemical_fault = hal::Status::kOk, dvl_fault = hal::Status::kOk,
              nav_fault = hal::Status::kOk, arm_answer = hal::Status::kOk;
  // The command sink's answer to send() and the mission log's to write(): kOk takes the
  // command or record (and keeps it below); anything else refuses it, which keeps nothing.
  hal::Status send_answer = hal::Status::kOk, write_answer = hal::Status::kOk;
  int arms = 0;
  std::vector<hal::VehicleCommand> commands;
  std::vector<hal::LogRecord> records;
  int kicks = 0;

  // The records of one kind, oldest first.
  std::vector<hal::LogRecord> records_of(hal::LogEvent event) const {
    std::vector<hal::LogRecord> out;
    for (const hal::LogRecord& r : records) {
      if (r.event == event) out.push_back(r);
    }
    return out;
  }

  std::uint64_t now_us() const override { return now; }
  hal::Status read(hal::ChemicalSample& out) override {
    if (!hal::ok(chemical_fault)) return chemical_fault;
    if (chemical.empty()) return hal::Status::kNoData;
    out = chemical.front();
    chemical.pop_front();
    return hal::Status::kOk;
  }
  std::uint32_t overruns() const override { return chemical_overruns; }
  hal::Status latest(hal::DvlSample& out) override {
    if (!hal::ok(dvl_fault)) return dvl_fault;
    if (!have_dvl) return hal::Status::kNoData;
    out = dvl;
    return hal::Status::kOk;
  }
  hal::Status latest(hal::NavigationSample& out) override {
    if (!hal::ok(nav_fault)) return nav_fault;
    if (!have_nav) return hal::Status::kNoData;
    out = nav;
    return hal::Status::kOk;
  }
  hal::Status send(const hal::VehicleCommand& c) override {
    if (hal::ok(send_answer)) commands.push_back(c);
    return send_answer;
  }
  hal::Status write(const hal::LogRecord& r) override {
    if (hal::ok(write_answer)) records.push_back(r);
    return write_answer;
  }
  hal::Status arm(std::uint32_t) override {
    ++arms;
    return arm_answer;
  }
  void kick() override { ++kicks; }

  app::PayloadHal payload_hal() { return {*this, *this, *this, *this, *this, *this, *this}; }

  // Fresh samples at `now`: the vehicle at `p` heading `heading`, the flow `flow_mps` (toward
  // +x at 1 m/s unless a test changes it), and a concentration, queued behind any chemical
  // sample the application has not read yet.
  hal::Vec2 flow_mps{1.0, 0.0};  // the current the DVL reports (ground minus water velocity)
  void sense(hal::Vec2 p, double heading, double concentration) {
    nav = {now, p, heading, 2.0, true};
    have_nav = true;
    dvl = {now, {2.0, 0.0}, {2.0 - flow_mps.x, -flow_mps.y}, true, true};  // ground - water
    have_dvl = true;
    chemical.push_back({now, concentration, true});
  }

  // Runs `app`'s main loop every 10 ms for `seconds`, the samples fresh at each step as
  // sense() makes them: the vehicle held at `p`.
  void run(app::PayloadApp& app, double seconds, hal::Vec2 p, double heading,
           double concentration) {
    const int steps = static_cast<int>(seconds * 100 + 0.5);
    for (int i = 0; i < steps; ++i) {
      now += 10'000;
      sense(p, heading, concentration);
      app.run_once(now);
    }
  }
};

}  // namespace cpt::test
