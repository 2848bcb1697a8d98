// The MPI back end of Cluster, built only with CPT_WITH_MPI=ON. Only the thread that created
// the cluster (the main thread) calls MPI (MPI_THREAD_FUNNELED); worker threads never do.
#include <mpi.h>

#include <climits>
#include <memory>
#include <string>
#include <vector>

#include "host_sim/campaign/cluster.hpp"

namespace cpt::sim::campaign {
namespace {

class MpiCluster final : public Cluster {
 public:
  MpiCluster() {
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (initialised == 0) {
      int provided = MPI_THREAD_SINGLE;
      if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) {
        throw ClusterError("MPI_Init_thread failed");
      }
      // With fewer than FUNNELED, MPI may misbehave with other threads in the process. This
      // object is never made then, so its destructor would not finalise what was started.
      if (provided < MPI_THREAD_FUNNELED) {
        MPI_Finalize();
        throw ClusterError("the MPI library does not support MPI_THREAD_FUNNELED");
      }
      owns_mpi_ = true;
    }
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    MPI_Comm local;
    MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &local);
    MPI_Comm_size(local, &local_size_);
    MPI_Comm_free(&local);
  }

  ~MpiCluster() override {
    int finalised = 0;
    MPI_Finalized(&finalised);
    if (owns_mpi_ && finalised == 0) MPI_Finalize();
  }

  MpiCluster(const MpiCluster&) = delete;
  MpiCluster& operator=(const MpiCluster&) = delete;

  int rank() const override { return rank_; }
  int size() const override { return size_; }
  int local_size() const override { return local_size_ < 1 ? 1 : local_size_; }
  std::string description() const override {
    return "MPI, " + std::to_string(size_) + (size_ == 1 ? " rank" : " ranks");
  }

  std::vector<RunRecord> all_gather(const std::vector<RunRecord>& mine) override {
    std::vector<std::uint64_t> send;
    send.reserve(mine.size() * kRecordWords);
    for (const RunRecord& r : mine) {
      const RecordWords w = encode(r);
      send.insert(send.end(), w.begin(), w.end());
    }
    if (send.size() > static_cast<std::size_t>(INT_MAX)) {
      throw ClusterError("too many records for one MPI message");
    }
    int count = static_cast<int>(send.size());
    std::vector<int> counts(static_cast<std::size_t>(size_));
    MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
    std::vector<int> displacements(counts.size());
    long long total = 0;
    for (std::size_t i = 0; i < counts.size(); ++i) {
      if (total + counts[i] > INT_MAX) throw ClusterError("too many records for one MPI message");
      displacements[i] = static_cast<int>(total);
      total += counts[i];
    }
    std::vector<std::uint64_t> received(static_cast<std::size_t>(total));
    MPI_Allgatherv(send.data(), count, MPI_UINT64_T, received.data(), counts.data(),
                   displacements.data(), MPI_UINT64_T, MPI_COMM_WORLD);
    std::vector<RunRecord> all;
    all.reserve(received.size() / kRecordWords);
    for (std::size_t i = 0; i < received.size(); i += kRecordWords) {
      RecordWords w;
      for (std::size_t j = 0; j < kRecordWords; ++j) w[j] = received[i + j];
      all.push_back(decode(w));
    }
    return all;
  }

  bool any(bool flag) override {
    int v = flag ? 1 : 0;
    MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_INT, MPI_LOR, MPI_COMM_WORLD);
    return v != 0;
  }

 private:
  bool owns_mpi_ = false;
  int rank_ = 0;
  int size_ = 1;
  int local_size_ = 1;
};

}  // namespace

bool built_with_mpi() { return true; }

Cluster& process_cluster() {
  // Destroyed (MPI_Finalize) when the program exits, after main returns.
  static const std::unique_ptr<Cluster> cluster = []() -> std::unique_ptr<Cluster> {
    if (launched_by_mpi()) return std::make_unique<MpiCluster>();
    return std::make_unique<SingleProcess>();
  }();
  return *cluster;
}

}  // namespace cpt::sim::campaign
