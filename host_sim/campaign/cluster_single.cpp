// process_cluster() of a build without MPI (CPT_WITH_MPI=OFF).
#include <cstdlib>
#include <string>

#include "host_sim/campaign/cluster.hpp"

namespace cpt::sim::campaign {

bool built_with_mpi() { return false; }

Cluster& process_cluster() {
  static SingleProcess single;
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    const char* v = std::getenv(name);
    if (v != nullptr && std::atoi(v) > 1) {
      throw ClusterError(std::string("started by an MPI launcher with ") + v +
                         " ranks, but this build has no MPI (configure with -DCPT_WITH_MPI=ON "
                         "and libopenmpi-dev installed); run it without mpirun");
    }
  }
  return single;
}

}  // namespace cpt::sim::campaign
