#pragma once
// The processes a campaign runs on: this process alone, or the ranks of an MPI job. The
// campaign code talks to this small interface only; the MPI back end lives in
// mpi_cluster.cpp, built only when CPT_WITH_MPI is ON, so everything else compiles and works
// without MPI.
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "host_sim/mission/mission_result.hpp"

namespace cpt::sim::campaign {

// One finished job: its position in the batch and its result.
struct RunRecord {
  std::size_t position = 0;
  MissionResult result;
};

// The fixed-size wire form of a RunRecord: 13 unsigned 64-bit words (doubles by their bit
// pattern), so the records of all ranks travel as one MPI_UINT64_T array and come back
// bit-identical:
//   [0] position  [1] seed
//   [2] outcome | declared << 8 | home_reached << 9 | declared_by << 10
//   [3] source x  [4] source y  [5] error  [6] identification time  [7] lcdps
//   [8] distance  [9] mission time  [10] true source x  [11] true source y
//   [12] a check word (a hash of words 0..11)
inline constexpr std::size_t kRecordWords = 13;
using RecordWords = std::array<std::uint64_t, kRecordWords>;
RecordWords encode(const RunRecord& r);
// Throws std::runtime_error for words that no encode() produced (bad check word or fields).
RunRecord decode(const RecordWords& w);

class Cluster {
 public:
  virtual ~Cluster() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  // Ranks on this machine (to share its cores between them); at least 1.
  virtual int local_size() const = 0;
  // Collective: every rank's records, concatenated in rank order, on every rank.
  virtual std::vector<RunRecord> all_gather(const std::vector<RunRecord>& mine) = 0;
  // Collective: true on every rank when `flag` is true on any rank.
  virtual bool any(bool flag) = 0;
  // "single process" or "MPI, P ranks".
  virtual std::string description() const = 0;
};

class SingleProcess final : public Cluster {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  int local_size() const override { return 1; }
  std::vector<RunRecord> all_gather(const std::vector<RunRecord>& mine) override { return mine; }
  bool any(bool flag) override { return flag; }
  std::string description() const override { return "single process"; }
};

// Whether this build has the MPI back end (CMake option CPT_WITH_MPI).
bool built_with_mpi();

// Whether the environment shows that an MPI launcher (mpirun, mpiexec, srun with PMI/PMIx)
// started this process: OMPI_COMM_WORLD_SIZE, PMI_SIZE or PMIX_RANK is set.
bool launched_by_mpi();

struct ClusterError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The cluster of this process, created on the first call (from the main thread): with MPI
// built in and an MPI launcher detected, the MPI job's world (MPI_Init_thread with
// MPI_THREAD_FUNNELED here; MPI_Finalize when the program exits); otherwise a single
// process, without ever touching MPI. Throws ClusterError when an MPI launcher started
// several ranks but this build has no MPI (every rank would run the whole campaign).
Cluster& process_cluster();

}  // namespace cpt::sim::campaign
