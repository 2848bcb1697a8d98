#pragma once
// One entry of a scheduler's task table, and the run-time counters kept for it.
#include <cstdint>
#include <span>

namespace cpt::sched {

// A task of the cooperative scheduler. Tables of these are `constexpr`: the set of tasks,
// their rates and budgets are fixed when the firmware is built.
template <typename Context>
struct TaskSpec {
  const char* name;        // for telemetry; a string literal
  std::uint32_t period_us; // release interval, > 0
  std::uint32_t budget_us; // execution time above which the run counts as an overrun, > 0
  std::uint32_t phase_us;  // first release, < period_us; staggers tasks of the same rate
  void (*run)(Context& context, std::uint64_t now_us);
};

struct TaskCounters {
  std::uint32_t runs = 0;
  std::uint32_t slips = 0;           // runs that started one or more whole periods late
  std::uint32_t skipped_releases = 0;// releases dropped by those slips (no burst catch-up)
  std::uint32_t overruns = 0;        // runs longer than the budget
  std::uint32_t last_us = 0;         // execution time of the latest run
  std::uint32_t worst_us = 0;        // longest execution time seen
};

// True when every entry's timing is usable: a period and a budget (the scheduler divides by
// the period), a phase inside the period. A static_assert can always check it.
template <typename Context>
constexpr bool is_valid_task_timing(std::span<const TaskSpec<Context>> table) {
  for (const auto& task : table) {
    if (task.period_us == 0 || task.budget_us == 0) return false;
    if (task.phase_us >= task.period_us) return false;
  }
  return !table.empty();
}

// True when every entry of `table` is usable: its timing, a name and a function. Use it in a
// static_assert next to the table; where the functions are members of a class that GCC's
// AddressSanitizer build cannot compare with null at compile time, check the timing alone.
template <typename Context>
constexpr bool is_valid_task_table(std::span<const TaskSpec<Context>> table) {
  for (const auto& task : table) {
    if (task.name == nullptr || task.run == nullptr) return false;
  }
  return is_valid_task_timing(table);
}

}  // namespace cpt::sched
