# Monte Carlo campaigns: the thread pool, the statistics, the per-run CSV, progress display
# and (optionally) MPI across ranks. cpt_campaign is built against an abstract MissionFn;
# cpt_campaign_cli adds the `cpt-sim campaign` subcommand (add_campaign_command) for main()
# to register once the closed-loop mission exists, and the file and argument checks that it
# shares with `cpt-sim tune` and `run` (command_support, staged_output).

# MPI: ON by default when an MPI implementation (Debian: libopenmpi-dev) is found. Note that
# the default is decided at the first configure of a build directory. An explicit ON without
# MPI is an error, not a quiet single-process build: the presets rely on it (host: ON, asan:
# OFF, so that CI builds and tests both back ends).
# The project enables C++ only: take MPI's C API through FindMPI's CXX component, without the
# deprecated MPI C++ bindings.
set(MPI_CXX_SKIP_MPICXX ON CACHE BOOL "Use MPI's C API from C++, not the MPI-2 C++ bindings")
find_package(MPI COMPONENTS CXX QUIET)
option(CPT_WITH_MPI "Build the MPI back end of campaigns (mpirun -n P cpt-sim campaign)" ${MPI_CXX_FOUND})
if(CPT_WITH_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "CPT_WITH_MPI is ON but no MPI was found (install libopenmpi-dev openmpi-bin, "
                      "or configure with -DCPT_WITH_MPI=OFF)")
endif()

find_package(Threads REQUIRED)

add_library(cpt_campaign STATIC
  campaign_runner.cpp
  cluster.cpp
  distributed.cpp
  progress_reporter.cpp
  run_csv.cpp
  interrupt.cpp
  summary.cpp
)
add_library(cpt::campaign ALIAS cpt_campaign)
if(CPT_WITH_MPI)
  target_sources(cpt_campaign PRIVATE mpi_cluster.cpp)
  target_link_libraries(cpt_campaign PRIVATE MPI::MPI_CXX)
else()
  target_sources(cpt_campaign PRIVATE cluster_single.cpp)
endif()
target_link_libraries(cpt_campaign PUBLIC cpt::sim_core nlohmann_json::nlohmann_json Threads::Threads)
cpt_host_rules(cpt_campaign)

add_library(cpt_campaign_cli STATIC
  ../cli/campaign_command.cpp ../cli/command_line.cpp ../cli/command_support.cpp
  ../cli/staged_output.cpp ../cli/staged_file_registry.cpp)
add_library(cpt::campaign_cli ALIAS cpt_campaign_cli)
target_link_libraries(cpt_campaign_cli PUBLIC cpt::campaign CLI11::CLI11)
cpt_host_rules(cpt_campaign_cli)
