#include "host_sim/campaign/distributed.hpp"

#include <algorithm>
#include <exception>
#include <string>

namespace cpt::sim::campaign {

std::vector<std::optional<MissionResult>> run_jobs_distributed(const MissionFn& mission,
                                                               const std::vector<Job>& jobs,
                                                               const RunnerOptions& options,
                                                               Cluster& cluster) {
  const auto ranks = static_cast<std::size_t>(cluster.size());
  const auto rank = static_cast<std::size_t>(cluster.rank());

  std::vector<std::size_t> positions;  // of this rank's jobs
  std::vector<Job> mine;
  for (std::size_t k = rank; k < jobs.size(); k += ranks) {
    positions.push_back(k);
    mine.push_back(jobs[k]);
  }

  RunnerOptions local = options;
  if (local.jobs == 0) local.jobs = default_jobs_per_rank(cluster);
  std::vector<std::optional<MissionResult>> local_results;
  std::exception_ptr error;
  try {
    local_results = CampaignRunner(mission, local).run(mine);
  } catch (...) {
    error = std::current_exception();
  }
  // Every rank learns whether any failed before anyone waits for records that never come.
  if (cluster.any(error != nullptr)) {
    if (error) std::rethrow_exception(error);
    throw std::runtime_error("a mission failed on another MPI rank (its message is on that rank's stderr)");
  }

  std::vector<RunRecord> records;
  for (std::size_t j = 0; j < mine.size(); ++j) {
    if (local_results[j]) records.push_back({positions[j], *local_results[j]});
  }
  std::vector<std::optional<MissionResult>> all(jobs.size());
  for (const RunRecord& r : cluster.all_gather(records)) {
    if (r.position >= jobs.size() || all[r.position].has_value() ||
        r.result.seed != jobs[r.position].seed) {
      throw std::runtime_error("gathered campaign records do not match the jobs (position " +
                               std::to_string(r.position) + ")");
    }
    all[r.position] = r.result;
  }
  return all;
}

CampaignRuns run_campaign(const MissionFn& mission, std::uint64_t campaign_seed,
                          std::size_t runs, const RunnerOptions& options, Cluster& cluster) {
  const auto jobs = campaign_jobs(campaign_seed, runs);
  return collect(jobs, run_jobs_distributed(mission, jobs, options, cluster));
}

std::vector<MissionResult> run_distributed(const MissionFn& mission,
                                           const std::vector<std::uint64_t>& seeds,
                                           const RunnerOptions& options) {
  return run_distributed(mission, seeds, options, process_cluster());
}

std::vector<MissionResult> run_distributed(const MissionFn& mission,
                                           const std::vector<std::uint64_t>& seeds,
                                           const RunnerOptions& options, Cluster& cluster) {
  std::vector<Job> jobs(seeds.size());
  for (std::size_t k = 0; k < seeds.size(); ++k) jobs[k] = {seeds[k], k};
  const auto all = run_jobs_distributed(mission, jobs, options, cluster);
  const auto completed = static_cast<std::size_t>(
      std::count_if(all.begin(), all.end(), [](const auto& r) { return r.has_value(); }));
  if (completed < all.size()) {
    throw Interrupted("interrupted: " + std::to_string(completed) + " of " +
                      std::to_string(all.size()) + " jobs completed");
  }
  std::vector<MissionResult> out;
  out.reserve(all.size());
  for (const auto& r : all) out.push_back(*r);
  return out;
}

std::size_t default_jobs_per_rank(const Cluster& cluster) {
  return std::max<std::size_t>(1, default_jobs() / static_cast<std::size_t>(cluster.local_size()));
}

}  // namespace cpt::sim::campaign
