// Specification of the cooperative scheduler, driven by a fake clock that the tasks
// themselves advance to simulate their execution time.
#include "firmware/scheduler/scheduler.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

namespace {

using cpt::sched::Scheduler;
using cpt::sched::TaskSpec;

class FakeClock final : public cpt::hal::Clock {
 public:
  std::uint64_t now_us() const override { return now; }
  std::uint64_t now = 0;
};

struct Recorder {
  FakeClock* clock = nullptr;
  std::vector<std::string> calls;        // "name@now"
  std::array<std::uint64_t, 3> cost_us{};  // execution time each task pretends to take
};

void run_task(Recorder& r, int index, std::uint64_t now_us) {
  r.calls.push_back(std::to_string(index) + "@" + std::to_string(now_us));
  r.clock->now += r.cost_us[static_cast<std::size_t>(index)];
}
// Plain functions, not a template: GCC's -fsanitize=null cannot fold a template's address in
// the constant expression that validates the table.
void task0(Recorder& r, std::uint64_t now_us) { run_task(r, 0, now_us); }
void task1(Recorder& r, std::uint64_t now_us) { run_task(r, 1, now_us); }
void task2(Recorder& r, std::uint64_t now_us) { run_task(r, 2, now_us); }

// Periods 10 ms, 20 ms (phase 5 ms), 100 ms; budgets 1 ms, 2 ms, 3 ms.
constexpr std::array<TaskSpec<Recorder>, 3> kTable{{
    {"fast", 10'000, 1'000, 0, &task0},
    {"mid", 20'000, 2'000, 5'000, &task1},
    {"slow", 100'000, 3'000, 0, &task2},
}};
static_assert(cpt::sched::is_valid_task_table<Recorder>(kTable));

struct SchedulerTest : ::testing::Test {
  FakeClock clock;
  Recorder rec{&clock, {}, {}};
  Scheduler<Recorder, 3> sched{kTable, clock, rec};

  std::size_t tick(std::uint64_t t) {
    clock.now = t;
    return sched.run_once(t);
  }
};

TEST_F(SchedulerTest, RunsDueTasksInTableOrder) {
  EXPECT_EQ(tick(0), 2u);  // fast and slow are released at 0; mid at 5 ms
  EXPECT_EQ(rec.calls, (std::vector<std::string>{"0@0", "2@0"}));
}

TEST_F(SchedulerTest, HonoursPeriodsAndPhases) {
  for (std::uint64_t t = 0; t <= 200'000; t += 1'000) (void)tick(t);
  EXPECT_EQ(sched.counters(0).runs, 21u);  // 0, 10, ..., 200 ms
  EXPECT_EQ(sched.counters(1).runs, 10u);  // 5, 25, ..., 185 ms
  EXPECT_EQ(sched.counters(2).runs, 3u);   // 0, 100, 200 ms
  EXPECT_EQ(rec.calls[1], "2@0");
  EXPECT_EQ(rec.calls[2], "1@5000");
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(sched.counters(i).slips, 0u) << i;
}

TEST_F(SchedulerTest, NothingRunsBeforeItsRelease) {
  (void)tick(0);
  rec.calls.clear();
  EXPECT_EQ(tick(4'999), 0u);
  EXPECT_TRUE(rec.calls.empty());
  EXPECT_EQ(tick(5'000), 1u);
  EXPECT_EQ(rec.calls, (std::vector<std::string>{"1@5000"}));
}

TEST_F(SchedulerTest, JitterWithinAPeriodIsNotASlip) {
  (void)tick(0);
  (void)tick(19'000);  // fast was due at 10 ms: 9 ms late, still inside its period
  EXPECT_EQ(sched.counters(0).runs, 2u);
  EXPECT_EQ(sched.counters(0).slips, 0u);
  EXPECT_EQ(sched.next_release_us(0), 20'000u);  // stays on its phase grid
}

TEST_F(SchedulerTest, ALateTaskRunsOnceAndCountsASlip) {
  (void)tick(0);
  rec.calls.clear();
  (void)tick(55'000);  // fast missed 10, 20, 30, 40, 50 ms: one run, no burst
  EXPECT_EQ(std::count(rec.calls.begin(), rec.calls.end(), "0@55000"), 1);
  EXPECT_EQ(sched.counters(0).runs, 2u);
  EXPECT_EQ(sched.counters(0).slips, 1u);
  EXPECT_EQ(sched.counters(0).skipped_releases, 4u);  // 10..40 skipped, 50 taken late
  EXPECT_EQ(sched.next_release_us(0), 60'000u);        // re-aligned to the phase grid
  EXPECT_EQ(sched.next_release_us(1), 65'000u);
}

TEST_F(SchedulerTest, CountsOverrunsAndExecutionTimes) {
  rec.cost_us = {1'500, 500, 3'000};  // fast exceeds its 1 ms budget, slow meets its 3 ms
  (void)tick(0);
  EXPECT_EQ(sched.counters(0).overruns, 1u);
  EXPECT_EQ(sched.counters(0).last_us, 1'500u);
  EXPECT_EQ(sched.counters(2).overruns, 0u);
  EXPECT_EQ(sched.counters(2).last_us, 3'000u);

  rec.cost_us[0] = 200;
  (void)tick(10'000);
  EXPECT_EQ(sched.counters(0).last_us, 200u);
  EXPECT_EQ(sched.counters(0).worst_us, 1'500u);
  EXPECT_EQ(sched.counters(0).overruns, 1u);
  EXPECT_EQ(sched.counters(0).runs, 2u);
}

// The time run_once() is given says which tasks are due; how long a task took is read from
// the HAL clock around it. Here the clock runs far ahead of the loop's time, as it would if
// the loop passed a stale time: the costs measured are still the tasks' own.
TEST_F(SchedulerTest, TasksAreTimedWithTheHalClock) {
  rec.cost_us = {0, 0, 7'000};
  clock.now = 123'456;
  EXPECT_EQ(sched.run_once(0), 2u);
  EXPECT_EQ(rec.calls, (std::vector<std::string>{"0@0", "2@0"}));  // given the loop's time
  EXPECT_EQ(sched.counters(2).last_us, 7'000u);
  EXPECT_EQ(sched.counters(2).overruns, 1u);
  EXPECT_EQ(sched.counters(0).last_us, 0u);
  rec.cost_us = {400, 0, 0};
  clock.now = 9'000'000;
  EXPECT_EQ(sched.run_once(10'000), 2u);  // fast and mid
  EXPECT_EQ(sched.counters(0).last_us, 400u);
  EXPECT_EQ(sched.counters(0).overruns, 0u);
}

// A one-task table whose task steps the HAL clock back while it runs (a clock corrected
// under it): the run is timed as taking no time, not as the 2^64 - 5000 us the unsigned
// difference would give.
void steps_clock_back(Recorder& r, std::uint64_t now_us) {
  r.calls.push_back("back@" + std::to_string(now_us));
  r.clock->now -= 5'000;
}
constexpr std::array<TaskSpec<Recorder>, 1> kSteppingBackTable{{
    {"back", 10'000, 1'000, 0, &steps_clock_back},
}};
static_assert(cpt::sched::is_valid_task_table<Recorder>(kSteppingBackTable));

TEST(Scheduler, AClockSteppingBackDuringATaskTimesItAsTakingNoTime) {
  FakeClock clock;
  Recorder rec{&clock, {}, {}};
  Scheduler<Recorder, 1> sched{kSteppingBackTable, clock, rec};
  clock.now = 20'000;
  EXPECT_EQ(sched.run_once(20'000), 1u);
  EXPECT_EQ(rec.calls, (std::vector<std::string>{"back@20000"}));
  EXPECT_EQ(clock.now, 15'000u);
  EXPECT_EQ(sched.counters(0).runs, 1u);
  EXPECT_EQ(sched.counters(0).last_us, 0u);
  EXPECT_EQ(sched.counters(0).worst_us, 0u);
  EXPECT_EQ(sched.counters(0).overruns, 0u);
  // Only the loop's time counts for clock faults: 30 ms is after 20 ms.
  EXPECT_EQ(sched.run_once(30'000), 1u);
  EXPECT_EQ(sched.clock_faults(), 0u);
}

// A task late by more releases than a 32-bit counter holds (a loop stalled for 1.4 years of
// 10 ms releases, or a clock that jumped): the count stops at its maximum instead of
// wrapping round to a small number.
TEST_F(SchedulerTest, SkippedReleasesSaturateInsteadOfWrapping) {
  constexpr std::uint64_t kPeriod = 10'000;  // fast
  constexpr std::uint32_t kMax = std::numeric_limits<std::uint32_t>::max();
  (void)tick(0);
  // Released at 10 ms; kMax - 1 whole periods late: counted exactly.
  const std::uint64_t late = kPeriod + (kMax - 1ull) * kPeriod;
  (void)tick(late);
  EXPECT_EQ(sched.counters(0).slips, 1u);
  EXPECT_EQ(sched.counters(0).skipped_releases, kMax - 1u);
  EXPECT_EQ(sched.next_release_us(0), late + kPeriod);
  // Two more missed: kMax + 1 in all, held at kMax.
  (void)tick(late + 3 * kPeriod);
  EXPECT_EQ(sched.counters(0).slips, 2u);
  EXPECT_EQ(sched.counters(0).skipped_releases, kMax);
  EXPECT_EQ(sched.counters(0).runs, 3u);
  EXPECT_EQ(sched.next_release_us(0), late + 4 * kPeriod);
}

TEST_F(SchedulerTest, AClockSteppingBackwardsRunsNothingAndIsCounted) {
  (void)tick(30'000);
  rec.calls.clear();
  EXPECT_EQ(tick(20'000), 0u);
  EXPECT_TRUE(rec.calls.empty());
  EXPECT_EQ(sched.clock_faults(), 1u);
  EXPECT_TRUE(sched.clock_behind());
  EXPECT_EQ(tick(40'000), 1u);  // resumes when time moves on again
  EXPECT_FALSE(sched.clock_behind());
}

TEST(TaskTable, ValidationRejectsUnusableEntries) {
  using Spec = TaskSpec<Recorder>;
  constexpr std::array<Spec, 1> zero_period{{{"t", 0, 1, 0, &task0}}};
  constexpr std::array<Spec, 1> zero_budget{{{"t", 10, 0, 0, &task0}}};
  constexpr std::array<Spec, 1> phase_too_big{{{"t", 10, 1, 10, &task0}}};
  constexpr std::array<Spec, 1> no_function{{{"t", 10, 1, 0, nullptr}}};
  constexpr std::array<Spec, 1> no_name{{{nullptr, 10, 1, 0, &task0}}};
  static_assert(!cpt::sched::is_valid_task_table<Recorder>(zero_period));
  static_assert(!cpt::sched::is_valid_task_table<Recorder>(zero_budget));
  static_assert(!cpt::sched::is_valid_task_table<Recorder>(phase_too_big));
  static_assert(!cpt::sched::is_valid_task_table<Recorder>(no_function));
  static_assert(!cpt::sched::is_valid_task_table<Recorder>(no_name));
  // A table with no task at all is refused too (a firmware that schedules nothing).
  static_assert(!cpt::sched::is_valid_task_timing<Recorder>(std::span<const Spec>{}));
  static_assert(!cpt::sched::is_valid_task_table<Recorder>(std::span<const Spec>{}));
  // The edges that are still usable: a phase one microsecond inside the period, a budget and
  // a period of one microsecond.
  constexpr std::array<Spec, 1> last_phase{{{"t", 10, 1, 9, &task0}}};
  constexpr std::array<Spec, 1> shortest{{{"t", 1, 1, 0, &task0}}};
  static_assert(cpt::sched::is_valid_task_table<Recorder>(last_phase));
  static_assert(cpt::sched::is_valid_task_table<Recorder>(shortest));
  // Every check above is made when this file compiles: a wrong verdict fails the build, so the
  // test has nothing left to check when it runs.
}

}  // namespace
