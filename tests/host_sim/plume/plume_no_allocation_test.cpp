// After construction, advance() and the queries allocate nothing: this executable replaces the
// global operator new with one that counts (operator delete is replaced to match).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "host_sim/plume/plume_model.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return ::operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace cpt::sim {
namespace {

TEST(PlumeNoAllocation, StepsAndQueriesAllocateNothing) {
  for (const ReleaseMode mode : {ReleaseMode::kRegular, ReleaseMode::kPoisson}) {
    PlumeParams p = paper_scenario(Meander::kLarge);
    p.release_mode = mode;
    p.vertical_dispersion_mps = 0.5;
    PlumeModel m(p, 1);
    const long before = g_allocations.load();
    double sink = 0.0;
    for (int k = 0; k < 6000; ++k) {  // 60 s: releases, removals, index rebuilds
      m.advance(0.01);
      sink += m.chemistry().concentration_at(20.0, 0.0, 0.0);
      sink += m.flow().velocity_at(110.0, 40.0).x;
    }
    EXPECT_EQ(g_allocations.load(), before);
    EXPECT_TRUE(std::isfinite(sink));
  }
}

}  // namespace
}  // namespace cpt::sim
