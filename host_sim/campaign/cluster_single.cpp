// process_cluster() of a build without MPI (CPT_WITH_MPI=OFF).
#include <cstdlib>
#include <string>

#include "host_sim/campaign/cluster.hpp"

namespace cpt::sim::campaign {

bool built_with_mpi() { return false; }

namespace {

[[noreturn]] void refuse(const std::string& what) {
  throw ClusterError("started by an MPI launcher " + what +
                     ", but this build has no MPI (configure with -DCPT_WITH_MPI=ON and "
                     "libopenmpi-dev installed); run it without mpirun");
}

int number_in(const char* name) {
  const char* v = std::getenv(name);
  return v == nullptr ? 0 : std::atoi(v);
}

}  // namespace

// Each of P ranks would fly the whole campaign and write the same files. A launcher that
// says how many ranks it started (Open MPI, PMI) is refused when it started several; a
// PMIx-only one (srun --mpi=pmix, prterun) gives each rank only its number, so the ranks
// after the first refuse, and the launcher ends the job on their failure.
Cluster& process_cluster() {
  static SingleProcess single;
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    if (number_in(name) > 1) refuse(std::string("with ") + std::getenv(name) + " ranks");
  }
  for (const char* name : {"OMPI_COMM_WORLD_RANK", "PMI_RANK", "PMIX_RANK"}) {
    if (number_in(name) > 0) refuse(std::string("as rank ") + std::getenv(name));
  }
  return single;
}

}  // namespace cpt::sim::campaign
