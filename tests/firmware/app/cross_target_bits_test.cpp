// The same inputs give the same decisions bit for bit on every target: a scripted mission's
// every set-point, LCDP and declaration, folded into one digest that must equal the one
// written here. The aarch64 build runs this test under qemu, so a compiler that fuses a
// multiply-add there (see -ffp-contract in CMakeLists.txt), or a library function that
// rounds differently, fails it there.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "fake_hal.hpp"
#include "firmware/app/payload_app.hpp"

namespace {

using cpt::app::PayloadApp;
using cpt::app::PayloadParams;
using cpt::behaviour::Behaviour;
using cpt::hal::Vec2;

// FNV-1a over the bit patterns of what the application decided.
struct Digest {
  std::uint64_t value = 14695981039346656037ull;
  void add(std::uint64_t word) {
    for (int i = 0; i < 8; ++i) {
      value ^= (word >> (8 * i)) & 0xffu;
      value *= 1099511628211ull;
    }
  }
  void add(double x) { add(std::bit_cast<std::uint64_t>(x)); }
};

// A meandering, intermittent plume from (10, 0) in a current toward +x: made of sin and exp,
// so the inputs are themselves a test of the target's arithmetic.
double concentration_at(Vec2 p, double t) {
  if (p.x < 10.0) return 0.0;
  const double along = p.x - 10.0;
  const double centre = 3.0 * std::sin(0.1 * along - 0.2 * t);
  const double width = 1.0 + 0.1 * along;
  const bool filament = std::sin(2.0 * std::numbers::pi * 0.3 * t - 0.7 * along) > 0.2;
  if (!filament) return 0.0;
  const double d = (p.y - centre) / width;
  return 2e11 / width * std::exp(-0.5 * d * d);
}

struct Flight {
  std::uint64_t digest = 0;
  std::uint32_t lcdps = 0;
  bool tracked = false, reacquired = false, declared = false;
};

Flight fly() {
  cpt::test::FakeHal hal;
  PayloadApp app(hal.payload_hal());
  if (app.configure(PayloadParams{}) != cpt::hal::Status::kOk) return {};
  Flight f;
  Digest d;
  Vec2 p = PayloadParams{}.mission.home_m;
  double heading = std::numbers::pi;
  double speed = 0.0;
  constexpr double kDt = 0.01;
  for (int i = 0; i < 60'000; ++i) {  // 600 s
    const double t = i * kDt;
    const Vec2 current{1.0, 0.2 * std::sin(0.05 * t)};
    hal.flow_mps = current;
    hal.now += 10'000;
    hal.sense(p, heading, concentration_at(p, t));
    const std::size_t before = hal.commands.size();
    app.run_once(hal.now);
    if (hal.commands.size() != before) {
      const auto& c = hal.commands.back();
      d.add(c.heading_rad);
      d.add(c.speed_mps);
      heading = c.heading_rad;
      speed = c.speed_mps;
    }
    const Behaviour b = app.telemetry().behaviour;
    f.tracked |= b == Behaviour::kTrackIn;
    f.reacquired |= b == Behaviour::kReacquire;
    // The vehicle flies its set-point through the current (no dynamics: the firmware's
    // arithmetic is the subject here, not the vehicle's).
    p = p + kDt * (speed * Vec2{std::cos(heading), std::sin(heading)} + current);
  }
  const auto& tm = app.telemetry();
  for (std::size_t i = 0; i < app.lcdps().size(); ++i) {
    d.add(app.lcdps().at(i).position_m.x);
    d.add(app.lcdps().at(i).position_m.y);
    d.add(app.lcdps().at(i).upflow_rad);
  }
  d.add(tm.source_m.x);
  d.add(tm.source_m.y);
  d.add(static_cast<std::uint64_t>(tm.declared_by));
  d.add(static_cast<std::uint64_t>(tm.behaviour));
  f.digest = d.value;
  f.lcdps = tm.lcdps;
  f.declared = tm.source_declared;
  return f;
}

TEST(CrossTargetBits, AScriptedMissionDecidesTheSameBitsOnEveryTarget) {
  const Flight f = fly();
  // The mission reaches the machinery whose arithmetic matters: tracking, casting, LCDPs.
  EXPECT_TRUE(f.tracked);
  EXPECT_TRUE(f.reacquired);
  EXPECT_GE(f.lcdps, 2u);
  // Computed on x86-64 (g++ 12, glibc 2.36). A change to the firmware's decisions changes it
  // too: then fly this on every target, check they agree, and write the new value here.
  EXPECT_EQ(f.digest, 0x3f9bd0ab1c5c026full)
      << std::hex << "0x" << f.digest << std::dec << ", " << f.lcdps << " LCDPs, declared "
      << f.declared;
}

}  // namespace
