#pragma once
// A cooperative scheduler in the style of ArduPilot's AP_Scheduler: one loop, a static task
// table, nothing preempts anything.
//
// Semantics of run_once(now_us), which the main loop (or the simulator's lock-step world)
// calls with the HAL clock's time:
//   * every task whose release time has come runs once, in table order;
//   * a task released at t_k = phase + k * period is due when now_us >= t_k;
//   * a task that is one or more whole periods late runs once, counts a slip and the
//     releases it missed, and is re-aligned to its phase grid (no burst catch-up: a late
//     control task must not run five times in a row to "make up");
//   * each run is timed with the HAL clock; longer than the task's budget counts an overrun;
//   * a clock that steps backwards runs nothing and counts a clock fault.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "firmware/scheduler/task.hpp"
#include "hal/clock.hpp"

namespace cpt::sched {

template <typename Context, std::size_t N>
class Scheduler {
 public:
  using Table = std::array<TaskSpec<Context>, N>;

  // `table` must outlive the scheduler; it is normally a `static constexpr` array.
  Scheduler(const Table& table, const hal::Clock& clock, Context& context)
      : table_(table), clock_(clock), context_(context) {
    for (std::size_t i = 0; i < N; ++i) next_release_us_[i] = table_[i].phase_us;
  }

  // Runs every due task once, in table order. Returns the number of tasks run.
  std::size_t run_once(std::uint64_t now_us) {
    clock_behind_ = started_ && now_us < last_now_us_;
    if (clock_behind_) {
      clock_faults_ = saturating_add(clock_faults_, 1);
      return 0;
    }
    started_ = true;
    last_now_us_ = now_us;
    std::size_t ran = 0;
    for (std::size_t i = 0; i < N; ++i) {
      if (now_us < next_release_us_[i]) continue;
      release(i, now_us);
      run_task(i, now_us);
      ++ran;
    }
    return ran;
  }

  const TaskCounters& counters(std::size_t task_index) const { return counters_[task_index]; }
  const TaskSpec<Context>& task(std::size_t task_index) const { return table_[task_index]; }
  static constexpr std::size_t size() { return N; }
  std::uint32_t clock_faults() const { return clock_faults_; }
  // True when the last run_once() ran nothing because its time was behind the newest it had
  // seen: the scheduler waits, without running a task, until the clock passes that time.
  bool clock_behind() const { return clock_behind_; }
  std::uint64_t next_release_us(std::size_t task_index) const {
    return next_release_us_[task_index];
  }

 private:
  // Advances the task's release time past now_us; counts a slip when releases were missed.
  void release(std::size_t i, std::uint64_t now_us) {
    const std::uint64_t period = table_[i].period_us;
    const std::uint64_t late_us = now_us - next_release_us_[i];
    const std::uint64_t missed = late_us / period;  // whole periods late
    if (missed > 0) {
      counters_[i].slips = saturating_add(counters_[i].slips, 1);
      counters_[i].skipped_releases = saturating_add(counters_[i].skipped_releases, missed);
    }
    next_release_us_[i] += (missed + 1) * period;
  }

  void run_task(std::size_t i, std::uint64_t now_us) {
    const std::uint64_t start_us = clock_.now_us();
    table_[i].run(context_, now_us);
    const std::uint64_t end_us = clock_.now_us();
    const std::uint64_t elapsed = end_us >= start_us ? end_us - start_us : 0;
    const auto elapsed32 = static_cast<std::uint32_t>(
        std::min<std::uint64_t>(elapsed, std::numeric_limits<std::uint32_t>::max()));
    TaskCounters& c = counters_[i];
    c.runs = saturating_add(c.runs, 1);
    c.last_us = elapsed32;
    c.worst_us = std::max(c.worst_us, elapsed32);
    if (elapsed32 > table_[i].budget_us) c.overruns = saturating_add(c.overruns, 1);
  }

  static std::uint32_t saturating_add(std::uint32_t a, std::uint64_t b) {
    const std::uint64_t sum = static_cast<std::uint64_t>(a) + b;
    return static_cast<std::uint32_t>(
        std::min<std::uint64_t>(sum, std::numeric_limits<std::uint32_t>::max()));
  }

  const Table& table_;
  const hal::Clock& clock_;
  Context& context_;
  std::array<std::uint64_t, N> next_release_us_{};
  std::array<TaskCounters, N> counters_{};
  std::uint64_t last_now_us_ = 0;
  std::uint32_t clock_faults_ = 0;
  bool clock_behind_ = false;
  bool started_ = false;
};

}  // namespace cpt::sched
