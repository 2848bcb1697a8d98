#pragma once
// The one thing a campaign needs from the simulator: a function that flies one complete
// mission from a run seed. Everything the mission draws at random must come from that seed
// (through stream_seed), so a run is reproducible alone, whatever ran beside it.
#include <cstddef>
#include <cstdint>
#include <functional>

#include "host_sim/mission/mission_result.hpp"
#include "host_sim/random/rng.hpp"

namespace cpt::sim::campaign {

// Flies mission `run_index` of a campaign from `run_seed`. It is called from several threads
// at once (one call per run), so it must not share mutable state between calls.
using MissionFn = std::function<MissionResult(std::uint64_t run_seed, std::size_t run_index)>;

// The seed of run i of the campaign with seed S:
//   campaign_run_seed(S, i) = stream_seed(S, StreamPurpose::kScenario, i)
// (SplitMix64 chain over S, the purpose and i; see rng.hpp). It depends on S and i only,
// never on the thread count, the number of MPI ranks or the order runs finish in. Run i of
// a campaign can be reproduced alone from its seed, which the per-run CSV records.
constexpr std::uint64_t campaign_run_seed(std::uint64_t campaign_seed, std::size_t run_index) {
  return stream_seed(campaign_seed, StreamPurpose::kScenario,
                     static_cast<std::uint64_t>(run_index));
}

}  // namespace cpt::sim::campaign
