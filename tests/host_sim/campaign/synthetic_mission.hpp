#pragma once
// A stand-in for the closed-loop mission: every field of the result is a deterministic
// function of the run seed (through the project's own Xoshiro256++), so a campaign of these
// has one right summary. An optional random sleep (also from the seed) perturbs the order in
// which runs finish, to show that the order does not matter; the tests never time anything.
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <thread>

#include "host_sim/campaign/mission_fn.hpp"
#include "host_sim/random/rng.hpp"

namespace cpt::test {

struct SyntheticOptions {
  std::uint32_t max_sleep_us = 0;         // sleep up to this long per run
  double success_probability = 0.8;       // the rest: 1/2 wrong, 3/10 over time, 1/5 aborted
  std::optional<std::size_t> throw_at;    // this run index throws std::runtime_error
  std::optional<std::size_t> sigint_at;   // this run raises SIGINT before it returns
  std::optional<std::size_t> usr1_at;     // this run raises SIGUSR1 before it returns
  // This run raises SIGINT twice, a user's second Ctrl-C, which ends the process at once.
  std::optional<std::size_t> sigint_twice_at;
  // This run sends SIGUSR1 to the parent process before it returns: under mpirun, mpirun,
  // which forwards it to every rank, as a user's `kill -USR1` would.
  std::optional<std::size_t> usr1_parent_at;
};

// Shorthands (GCC warns about designated initialisers that leave members out).
inline SyntheticOptions sleeping(std::uint32_t max_sleep_us) {
  SyntheticOptions o;
  o.max_sleep_us = max_sleep_us;
  return o;
}
inline SyntheticOptions throwing_at(std::size_t index) {
  SyntheticOptions o;
  o.throw_at = index;
  return o;
}

inline sim::MissionResult synthetic_mission(std::uint64_t seed, std::size_t index,
                                            const SyntheticOptions& o = {}) {
  if (o.max_sleep_us > 0) {  // from a stream of its own: sleeping never changes the result
    sim::Xoshiro256pp sleep_rng(sim::stream_seed(seed, sim::StreamPurpose::kScenario, 1));
    std::this_thread::sleep_for(std::chrono::microseconds(sleep_rng() % o.max_sleep_us));
  }
  sim::Xoshiro256pp rng(seed);
  if (o.throw_at && *o.throw_at == index) throw std::runtime_error("synthetic failure");
  sim::MissionResult r;
  r.seed = seed;
  r.true_source_m = {10.0, 0.0};  // the declared sources below lie around it
  const double u = rng.uniform();
  const double rest = (u - o.success_probability) / (1.0 - o.success_probability);
  if (u < o.success_probability) {
    r.outcome = sim::Outcome::kSuccess;
  } else if (rest < 0.5) {
    r.outcome = sim::Outcome::kDeclaredWrong;
  } else if (rest < 0.8) {
    r.outcome = sim::Outcome::kOverTime;
  } else {
    r.outcome = sim::Outcome::kAborted;
  }
  r.declared = r.outcome == sim::Outcome::kSuccess || r.outcome == sim::Outcome::kDeclaredWrong;
  const double angle = 6.283185307179586 * rng.uniform();
  if (r.declared) {
    r.error_m = r.outcome == sim::Outcome::kSuccess ? 5.0 * rng.uniform() : 5.0 + 30.0 * rng.uniform();
    r.source_m = {10.0 + r.error_m * std::cos(angle), r.error_m * std::sin(angle)};
    r.identification_time_s = 30.0 + 400.0 * rng.uniform();
  }
  r.lcdps = static_cast<std::uint32_t>(rng() % 60);
  // Which rule declared, from a field already drawn (no new draw: the other fields stay).
  if (r.declared) {
    r.declared_by = r.lcdps % 3 == 0 ? app::DeclaredBy::kNearSource : app::DeclaredBy::kSizF;
  }
  r.distance_m = 300.0 + 1500.0 * rng.uniform();
  r.home_reached = r.outcome != sim::Outcome::kAborted;
  r.mission_time_s = r.identification_time_s + 100.0 + 200.0 * rng.uniform();
  if (o.sigint_at && *o.sigint_at == index) ::raise(SIGINT);
  if (o.usr1_at && *o.usr1_at == index) ::raise(SIGUSR1);
  if (o.sigint_twice_at && *o.sigint_twice_at == index) {
    ::raise(SIGINT);
    ::raise(SIGINT);
  }
  if (o.usr1_parent_at && *o.usr1_parent_at == index) ::kill(::getppid(), SIGUSR1);
  return r;
}

inline sim::campaign::MissionFn synthetic_fn(SyntheticOptions o = {}) {
  return [o](std::uint64_t seed, std::size_t index) { return synthetic_mission(seed, index, o); };
}

}  // namespace cpt::test
