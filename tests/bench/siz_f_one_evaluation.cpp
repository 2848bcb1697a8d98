// One SIZ_F evaluation on a full queue in the worst case, inside a function of its own so
// that callgrind can count exactly its instructions:
//   valgrind --tool=callgrind --toggle-collect=cpt_measured_evaluation
//     build/host/tests/bench/siz_f_one_evaluation
// It also prints the static RAM of the core's objects.
#include <cstdio>

#include "firmware/scheduler/scheduler.hpp"
#include "siz_f_worst_case.hpp"

namespace {
cpt::bench::Queue g_queue;
cpt::siz::SizF<cpt::bench::kCapacity> g_siz;
}  // namespace

extern "C" __attribute__((noinline)) int cpt_measured_evaluation() {
  return static_cast<int>(g_siz.evaluate(g_queue, 0.0).kept);
}

int main() {
  cpt::bench::fill_worst_case(g_queue, cpt::bench::kCapacity);
  if (!cpt::hal::ok(g_siz.configure(cpt::bench::worst_case_params()))) return 1;
  const int kept = cpt_measured_evaluation();
  std::printf("evaluated %zu LCDPs, kept %d\n", g_queue.size(), kept);
  std::printf("static RAM: LcdpQueue<128> %zu B, SizF<128> %zu B\n", sizeof(g_queue),
              sizeof(g_siz));
  return kept == 1 ? 0 : 1;
}
