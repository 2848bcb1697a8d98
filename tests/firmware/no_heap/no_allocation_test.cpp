// The scheduler and SIZ_F allocate nothing: 100,000 ticks of a task table that records an
// LCDP and evaluates SIZ_F on a full queue every tick, with the allocator counting; nor does
// reading a params file or a stored parameter blob.
#include <gtest/gtest.h>

#include <array>
#include <cstdlib>
#include <vector>

#include "counting_allocator.hpp"
#include "firmware/config/params_blob.hpp"
#include "firmware/config/params_text_reader.hpp"
#include "firmware/scheduler/scheduler.hpp"
#include "firmware/siz/siz_f.hpp"

namespace {

class TickClock final : public cpt::hal::Clock {
 public:
  std::uint64_t now_us() const override { return now; }
  std::uint64_t now = 0;
};

struct Payload {
  cpt::siz::LcdpQueue<128> queue;
  cpt::siz::SizF<128> siz;
  std::uint32_t declared = 0;
  std::uint32_t evaluated = 0;
};

void record_lcdp(Payload& p, std::uint64_t now_us) {
  const double k = static_cast<double>(now_us % 977);
  (void)p.queue.push({10.0 + 0.01 * k, -3.0 + 0.006 * k}, now_us, 3.14159);
}

void evaluate_siz(Payload& p, std::uint64_t) {
  ++p.evaluated;
  if (p.siz.evaluate(p.queue, 0.0).declared) ++p.declared;
}

constexpr std::array<cpt::sched::TaskSpec<Payload>, 2> kTasks{{
    {"lcdp", 10'000, 1'000, 0, &record_lcdp},
    {"siz", 10'000, 5'000, 5'000, &evaluate_siz},
}};

TEST(NoAllocation, TheCounterSeesAllocations) {
  const std::size_t before = cpt::test::allocation_count();
  std::vector<int> v(10);
  // Through a volatile pointer, so the compiler cannot elide the malloc/free pair.
  void* (*volatile allocate)(std::size_t) = std::malloc;
  void* p = allocate(16);
  std::free(p);
  EXPECT_GE(cpt::test::allocation_count() - before, 2u);
}

TEST(NoAllocation, SchedulerAndSizFRun100000TicksOnAFullQueueWithoutAllocating) {
  static Payload payload;  // the size a board application would hold statically
  static TickClock clock;
  static cpt::sched::Scheduler<Payload, 2> sched{kTasks, clock, payload};
  for (int i = 0; i < 128; ++i) record_lcdp(payload, static_cast<std::uint64_t>(i) * 7);
  ASSERT_TRUE(payload.queue.full());

  const std::size_t before = cpt::test::allocation_count();
  for (std::uint64_t tick = 0; tick < 100'000; ++tick) {
    clock.now = tick * 5'000;
    (void)sched.run_once(clock.now);
  }
  const std::size_t allocations = cpt::test::allocation_count() - before;

  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(payload.evaluated, 50'000u);
  EXPECT_TRUE(payload.queue.full());
  EXPECT_GT(payload.queue.overwritten(), 0u);
  EXPECT_GT(payload.declared, 0u);
}

// Reading a params file and loading a stored blob, accepted and refused, allocate nothing
// (the numbers go through std::from_chars).
class OneBlobStore final : public cpt::hal::ParameterStore {
 public:
  cpt::hal::Status load(std::span<std::byte> out, std::size_t& length) override {
    if (size > out.size()) return cpt::hal::Status::kCapacity;
    for (std::size_t i = 0; i < size; ++i) out[i] = bytes[i];
    length = size;
    return cpt::hal::Status::kOk;
  }
  cpt::hal::Status store(std::span<const std::byte>) override {
    return cpt::hal::Status::kIoError;
  }
  std::array<std::byte, 512> bytes{};
  std::size_t size = 0;
};

TEST(NoAllocation, ReadingParamsFilesAndBlobsAllocatesNothing) {
  static cpt::config::ParamsTextReader reader;
  static cpt::config::StoredParamsLoader loader;
  static OneBlobStore store;
  constexpr std::string_view good =
      R"({"siz": {"eps_f_m": 20.05, "n_min": 4}, "mission": {"home_m": [110, 4e1]},)"
      R"( "behaviour": {"cast_deg": 45.5}, "detector": {"max_age_s": 0.75}})";
  constexpr std::string_view bad = R"({"siz": {"eps_f_m": 1e999, "x": [[{"y": null}]]}})";
  ASSERT_EQ(cpt::config::encode_params_blob(good, store.bytes, store.size),
            cpt::hal::Status::kOk);
  cpt::app::PayloadParams params;
  const std::size_t before = cpt::test::allocation_count();
  const bool read_good = reader.read(good, params).ok();
  const bool read_bad = reader.read(bad, params).ok();
  const bool loaded = loader.load(store, params).ok();
  const std::size_t allocations = cpt::test::allocation_count() - before;
  EXPECT_EQ(allocations, 0u);
  EXPECT_TRUE(read_good);
  EXPECT_FALSE(read_bad);
  EXPECT_TRUE(loaded);
  EXPECT_EQ(params.siz.eps_f_m, 20.05);
}

}  // namespace
