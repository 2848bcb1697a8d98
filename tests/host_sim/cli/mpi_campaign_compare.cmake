# ctest script: `mpirun -n 2 cpt-sim campaign`, the closed-loop missions end to end, gives
# exactly what one process gives: the same JSON, the same CSV and the same text on stdout.
# Inputs: CPT_SIM, MPIEXEC (the launcher and its flags, '|' between its words), WORK (a
# scratch directory), SCENARIO (a scenario whose source is drawn per run).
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

# A source drawn per run: each run's own true source travels with its record to rank 0.
set(args campaign --runs 4 --seed 6 --jobs 1 --progress none --scenario "${SCENARIO}")
run_checked("${CPT_SIM}" ${args} --csv "${WORK}/single_drawn.csv")
run_checked(${MPIEXEC} "${CPT_SIM}" ${args} --csv "${WORK}/mpi_drawn.csv")
expect_same_file("${WORK}/single_drawn.csv" "${WORK}/mpi_drawn.csv")
file(STRINGS "${WORK}/mpi_drawn.csv" rows)
list(GET rows 1 first)
list(GET rows 2 second)
string(REGEX REPLACE ".*,([^,]+,[^,]+)$" "\\1" first_source "${first}")
string(REGEX REPLACE ".*,([^,]+,[^,]+)$" "\\1" second_source "${second}")
if(first_source STREQUAL second_source OR first_source STREQUAL "10,0")
  message(FATAL_ERROR "the runs' true sources were not drawn per run: ${first_source}, ${second_source}")
endif()
message(STATUS "the MPI cpt-sim campaign equals the single-process one")
