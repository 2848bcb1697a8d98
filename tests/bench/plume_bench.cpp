// Throughput of the filament plume model in the paper scenario at steady state (about 450
// filaments after 200 s of simulated warm-up), dt = 0.01 s, one concentration query per step
// at a point that moves through the plume, as the vehicle simulator uses it.
//   ./build/host/tests/bench/plume_bench
// Counters: sim_x_realtime = simulated seconds per wall-clock second; filament_updates =
// filament steps per second; filaments = the mean number alive.
#include <benchmark/benchmark.h>

#include <cmath>

#include "host_sim/plume/plume_model.hpp"

namespace {

using cpt::sim::Meander;
using cpt::sim::PlumeModel;

constexpr double kDt = 0.01;
constexpr double kWarmup_s = 200.0;

void run(benchmark::State& state, Meander meander, int queries_per_step) {
  PlumeModel plume(cpt::sim::paper_scenario(meander), 12345);
  for (int k = 0; k < static_cast<int>(kWarmup_s / kDt); ++k) plume.advance(kDt);
  double filament_steps = 0.0;
  double sink = 0.0;
  std::uint64_t step = 0;
  for (auto _ : state) {
    filament_steps += static_cast<double>(plume.filaments().size());
    plume.advance(kDt);
    for (int q = 0; q < queries_per_step; ++q) {
      // A probe sweeping across the plume 30 m down-flow of the source.
      const double y = 10.0 * std::sin(0.05 * static_cast<double>(step) + q);
      sink += plume.chemistry().concentration_at(40.0, y, 0.0);
    }
    ++step;
  }
  benchmark::DoNotOptimize(sink);
  const auto iters = static_cast<double>(state.iterations());
  state.counters["sim_x_realtime"] = benchmark::Counter(iters * kDt, benchmark::Counter::kIsRate);
  state.counters["filament_updates"] =
      benchmark::Counter(filament_steps, benchmark::Counter::kIsRate);
  state.counters["filaments"] = filament_steps / iters;
}

void PlumeStep_LargeMeander(benchmark::State& s) { run(s, Meander::kLarge, 1); }
void PlumeStep_SmallMeander(benchmark::State& s) { run(s, Meander::kSmall, 1); }
void PlumeStep_LargeMeander_NoQuery(benchmark::State& s) { run(s, Meander::kLarge, 0); }
void PlumeStep_LargeMeander_10Queries(benchmark::State& s) { run(s, Meander::kLarge, 10); }

BENCHMARK(PlumeStep_LargeMeander)->MinTime(2.0);
BENCHMARK(PlumeStep_SmallMeander)->MinTime(2.0);
BENCHMARK(PlumeStep_LargeMeander_NoQuery)->MinTime(2.0);
BENCHMARK(PlumeStep_LargeMeander_10Queries)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
