#pragma once
// Running a batch of independent missions across the ranks of a Cluster (each rank on its
// own worker threads) and gathering every result onto every rank.
//
// Partition: rank r of P flies the jobs at positions k with k % P == r (round robin, so
// each rank gets a similar mix of early and late runs); within a rank the CampaignRunner
// hands them out dynamically to its threads. The gathered results are put back by position,
// so the outcome is the same for every P and every thread count: a campaign's summary under
// `mpirun -n P` equals the single-process one to the bit.
//
// Every call is collective: every rank must call it with the same arguments (the same
// seeds), in the same order.
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <vector>

#include "host_sim/campaign/campaign_runner.hpp"
#include "host_sim/campaign/cluster.hpp"

namespace cpt::sim::campaign {

// The batch was cancelled (RunnerOptions::cancel) before every job completed.
struct Interrupted : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Flies jobs[k] for the positions k of this rank; returns, on every rank, every job's result
// by position (empty for jobs that cancellation kept from starting, on any rank). If a
// mission throws on any rank, every rank throws: the failing rank its MissionError, the
// others a std::runtime_error saying that another rank failed.
std::vector<std::optional<MissionResult>> run_jobs_distributed(const MissionFn& mission,
                                                               const std::vector<Job>& jobs,
                                                               const RunnerOptions& options,
                                                               Cluster& cluster);

// Runs 0 .. runs-1 of campaign `campaign_seed` across the cluster; every rank gets every
// completed run.
CampaignRuns run_campaign(const MissionFn& mission, std::uint64_t campaign_seed,
                          std::size_t runs, const RunnerOptions& options, Cluster& cluster);

// The generic helper, e.g. for the tuner's objective on a fixed set of seeds: job k is
// mission(seeds[k], k); returns the results in the order of `seeds`, on every rank (so a
// replicated optimiser on every rank stays in lock-step). Throws Interrupted when cancelled
// before every job completed.
std::vector<MissionResult> run_distributed(const MissionFn& mission,
                                           const std::vector<std::uint64_t>& seeds,
                                           const RunnerOptions& options = {});
std::vector<MissionResult> run_distributed(const MissionFn& mission,
                                           const std::vector<std::uint64_t>& seeds,
                                           const RunnerOptions& options, Cluster& cluster);

// The worker threads per rank that RunnerOptions::jobs == 0 should mean on this cluster:
// the machine's cores shared between the ranks on it (at least 1).
std::size_t default_jobs_per_rank(const Cluster& cluster);

}  // namespace cpt::sim::campaign
