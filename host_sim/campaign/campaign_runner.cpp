#include "host_sim/campaign/campaign_runner.hpp"

#include <algorithm>
#include <chrono>
#include <exception>
#include <mutex>
#include <thread>
#include <utility>

namespace cpt::sim::campaign {

MissionError::MissionError(std::size_t index, std::uint64_t seed, const std::string& what,
                           bool bad_input)
    : std::runtime_error("run " + std::to_string(index) + " (seed " + std::to_string(seed) +
                         ") failed: " + what),
      index_(index),
      seed_(seed),
      bad_input_(bad_input) {}

std::size_t default_jobs() {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : static_cast<std::size_t>(n);
}

CampaignRunner::CampaignRunner(MissionFn mission, RunnerOptions options)
    : mission_(std::move(mission)), options_(std::move(options)) {
  if (!mission_) throw std::invalid_argument("CampaignRunner: the mission function is empty");
}

std::size_t CampaignRunner::threads_for(std::size_t job_count) const {
  const std::size_t wanted = options_.jobs == 0 ? default_jobs() : options_.jobs;
  return std::max<std::size_t>(1, std::min(wanted, job_count));
}

std::vector<std::optional<MissionResult>> CampaignRunner::run(const std::vector<Job>& jobs) const {
  std::vector<std::optional<MissionResult>> results(jobs.size());
  if (jobs.empty()) return results;

  using Clock = std::chrono::steady_clock;  // progress display only
  const auto start = Clock::now();
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};

  std::mutex mutex;  // guards everything below
  std::size_t done = 0;
  std::size_t successes = 0;
  std::size_t error_position = jobs.size();
  std::exception_ptr error;

  const auto stop_requested = [&] {
    return failed.load(std::memory_order_relaxed) ||
           (options_.cancel != nullptr && options_.cancel->load(std::memory_order_relaxed));
  };
  const auto record_error = [&](std::size_t position, std::exception_ptr e) {
    std::lock_guard lock(mutex);
    if (position < error_position) {
      error_position = position;
      error = std::move(e);
    }
    failed.store(true, std::memory_order_relaxed);
  };

  const auto worker = [&] {
    while (!stop_requested()) {
      const std::size_t k = next.fetch_add(1, std::memory_order_relaxed);
      if (k >= jobs.size()) return;
      MissionResult r;
      try {
        r = mission_(jobs[k].seed, jobs[k].index);
      } catch (const std::invalid_argument& e) {
        record_error(k, std::make_exception_ptr(
                            MissionError(jobs[k].index, jobs[k].seed, e.what(), true)));
        return;
      } catch (const std::exception& e) {
        record_error(k, std::make_exception_ptr(MissionError(jobs[k].index, jobs[k].seed, e.what())));
        return;
      } catch (...) {
        record_error(k, std::make_exception_ptr(
                            MissionError(jobs[k].index, jobs[k].seed, "unknown exception")));
        return;
      }
      r.seed = jobs[k].seed;
      const bool success = r.outcome == Outcome::kSuccess;
      results[k] = r;  // each slot is written by exactly one worker
      std::lock_guard lock(mutex);
      ++done;
      if (success) ++successes;
      if (options_.on_progress) {
        Progress p;
        p.done = done;
        p.total = jobs.size();
        p.successes = successes;
        p.elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
        p.eta_s = p.elapsed_s / static_cast<double>(done) * static_cast<double>(jobs.size() - done);
        try {
          options_.on_progress(p);
        } catch (...) {
          // Already under the lock: record directly.
          if (k < error_position) {
            error_position = k;
            error = std::current_exception();
          }
          failed.store(true, std::memory_order_relaxed);
          return;
        }
      }
    }
  };

  const std::size_t threads = threads_for(jobs.size());
  if (threads == 1) {
    worker();
  } else {
    std::vector<std::jthread> pool;
    pool.reserve(threads);
    for (std::size_t t = 0; t < threads; ++t) pool.emplace_back(worker);
  }  // the jthreads join here
  if (error) std::rethrow_exception(error);
  return results;
}

std::vector<Job> campaign_jobs(std::uint64_t campaign_seed, std::size_t runs) {
  std::vector<Job> jobs(runs);
  for (std::size_t i = 0; i < runs; ++i) jobs[i] = {campaign_run_seed(campaign_seed, i), i};
  return jobs;
}

CampaignRuns collect(const std::vector<Job>& jobs,
                     const std::vector<std::optional<MissionResult>>& results) {
  if (jobs.size() != results.size()) throw std::invalid_argument("collect: size mismatch");
  CampaignRuns out;
  out.requested = jobs.size();
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    if (!results[k]) {
      out.interrupted = true;
      continue;
    }
    out.indices.push_back(jobs[k].index);
    out.results.push_back(*results[k]);
  }
  return out;
}

CampaignRuns CampaignRunner::run_campaign(std::uint64_t campaign_seed, std::size_t runs) const {
  const auto jobs = campaign_jobs(campaign_seed, runs);
  return collect(jobs, run(jobs));
}

}  // namespace cpt::sim::campaign
