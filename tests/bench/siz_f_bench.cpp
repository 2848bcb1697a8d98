// SIZ_F evaluation time at 8, 32 and 128 LCDPs, worst case and mission-like.
//   ./build/host/tests/bench/siz_f_bench
#include <benchmark/benchmark.h>

#include <memory>

#include "siz_f_worst_case.hpp"

namespace {

using cpt::bench::Queue;

template <void (*Fill)(Queue&, std::size_t), cpt::siz::SizParams (*Params)()>
void evaluate(benchmark::State& state) {
  auto queue = std::make_unique<Queue>();
  auto siz = std::make_unique<cpt::siz::SizF<cpt::bench::kCapacity>>();
  Fill(*queue, static_cast<std::size_t>(state.range(0)));
  if (!cpt::hal::ok(siz->configure(Params()))) state.SkipWithError("bad parameters");
  for (auto _ : state) {
    auto result = siz->evaluate(*queue, 0.0);
    benchmark::DoNotOptimize(result);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

BENCHMARK(evaluate<cpt::bench::fill_worst_case, cpt::bench::worst_case_params>)
    ->Name("SizF/worst_case")->Arg(8)->Arg(32)->Arg(128);
BENCHMARK(evaluate<cpt::bench::fill_typical, cpt::bench::typical_params>)
    ->Name("SizF/typical")->Arg(8)->Arg(32)->Arg(128);

}  // namespace

BENCHMARK_MAIN();
