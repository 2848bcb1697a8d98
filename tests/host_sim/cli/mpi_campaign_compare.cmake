# ctest script: `mpirun -n 2 cpt-sim campaign`, the closed-loop missions end to end, gives
# exactly what one process gives: the same JSON, the same CSV and the same text on stdout.
# Inputs: CPT_SIM, MPIEXEC (the launcher and its flags, '|' between its words), WORK (a
# scratch directory).
set(run_timeout_s 300)
include("${CMAKE_CURRENT_LIST_DIR}/../mpi_compare_support.cmake")

# 6 runs of seed 5: a mix of declarations (SIZ_F, near-source, deadline rule) to gather.
set(args campaign --runs 6 --seed 5 --jobs 1 --progress lines)

run_checked("${CPT_SIM}" ${args} --json "${WORK}/single.json" --csv "${WORK}/single.csv")
set(single_out "${last_out}")

run_checked(${MPIEXEC} "${CPT_SIM}" ${args} --json "${WORK}/mpi.json" --csv "${WORK}/mpi.csv")
if(NOT last_err MATCHES "MPI, 2 ranks")
  message(FATAL_ERROR "the MPI campaign did not run on 2 ranks:\n${last_err}")
endif()
if(NOT last_out STREQUAL single_out)
  message(FATAL_ERROR "stdout differs:\n--- single\n${single_out}\n--- mpi\n${last_out}")
endif()
expect_same_file("${WORK}/single.json" "${WORK}/mpi.json")
expect_same_file("${WORK}/single.csv" "${WORK}/mpi.csv")
message(STATUS "the MPI cpt-sim campaign equals the single-process one")
