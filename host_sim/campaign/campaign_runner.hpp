#pragma once
// Runs many independent missions on a pool of worker threads.
//
// Work is handed out dynamically (each idle worker takes the next job), and every result is
// stored at its job's position, so what comes out depends on the jobs only: never on the
// number of threads or on which run happened to finish first.
//
// Cancellation is cooperative: once the cancel flag is set, no worker starts a new run; the
// runs already in flight finish (a MissionFn cannot be interrupted) and are kept, and the
// jobs never started come back empty.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "host_sim/campaign/mission_fn.hpp"

namespace cpt::sim::campaign {

// What the progress callback sees after each finished run. elapsed_s and eta_s are wall-clock
// time, for display only: no result ever depends on them.
struct Progress {
  std::size_t done = 0;       // runs finished so far (by this process)
  std::size_t total = 0;      // runs this process was given
  std::size_t successes = 0;  // of the finished runs, those with Outcome::kSuccess
  double elapsed_s = 0.0;     // since run() started
  std::optional<double> eta_s;  // elapsed / done * (total - done); empty while done == 0
};
using ProgressFn = std::function<void(const Progress&)>;

struct RunnerOptions {
  // Worker threads; 0 means std::thread::hardware_concurrency() (at least 1). Never more
  // threads than jobs are started.
  std::size_t jobs = 0;
  // Called once after every finished run, from the worker that finished it, one call at a
  // time (the runner serialises them), with `done` strictly increasing.
  ProgressFn on_progress;
  // When it becomes true, no new run starts. May be set from a signal handler.
  const std::atomic<bool>* cancel = nullptr;
};

// One mission to fly: mission(seed, index).
struct Job {
  std::uint64_t seed = 0;
  std::size_t index = 0;
};

// The completed runs of a campaign, in ascending index order.
struct CampaignRuns {
  std::size_t requested = 0;           // runs asked for
  std::vector<std::size_t> indices;    // indices[k] is the run index of results[k]
  std::vector<MissionResult> results;  // results[k].seed is that run's seed
  bool interrupted = false;            // true when cancelled before every run completed
};

// A mission threw: which run, with its seed so it can be reproduced alone, and whether it
// threw std::invalid_argument (the scenario cannot be flown as given, e.g. its plume's
// filament capacity filled) rather than failing for a reason of the simulator's own.
class MissionError : public std::runtime_error {
 public:
  MissionError(std::size_t index, std::uint64_t seed, const std::string& what,
               bool bad_input = false);
  std::size_t index() const { return index_; }
  std::uint64_t seed() const { return seed_; }
  bool bad_input() const { return bad_input_; }

 private:
  std::size_t index_;
  std::uint64_t seed_;
  bool bad_input_;
};

// The worker count that RunnerOptions::jobs == 0 stands for.
std::size_t default_jobs();

class CampaignRunner {
 public:
  explicit CampaignRunner(MissionFn mission, RunnerOptions options = {});

  // Threads that run() uses for `job_count` jobs.
  std::size_t threads_for(std::size_t job_count) const;

  // Flies every job. Element k of the result is jobs[k]'s result, with its seed field set to
  // jobs[k].seed, or empty when cancellation came before the job started. If a mission
  // throws, no new run starts, the runs in flight finish, and a MissionError for the failed
  // job with the lowest position is thrown.
  std::vector<std::optional<MissionResult>> run(const std::vector<Job>& jobs) const;

  // Runs 0 .. runs-1 of the campaign with seed `campaign_seed` (run i seeded with
  // campaign_run_seed(campaign_seed, i)) in this process.
  CampaignRuns run_campaign(std::uint64_t campaign_seed, std::size_t runs) const;

 private:
  MissionFn mission_;
  RunnerOptions options_;
};

// The jobs of runs 0 .. runs-1 of campaign `campaign_seed`.
std::vector<Job> campaign_jobs(std::uint64_t campaign_seed, std::size_t runs);

// Keeps the completed jobs (in the order given), marking the set interrupted if any is
// missing. `requested` is jobs.size().
CampaignRuns collect(const std::vector<Job>& jobs,
                     const std::vector<std::optional<MissionResult>>& results);

}  // namespace cpt::sim::campaign
