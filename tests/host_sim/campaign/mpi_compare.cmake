# ctest script: the campaign and run_distributed() under `mpirun -n 2` give exactly what one
# process gives. Inputs: DRIVER, MPIEXEC (the launcher and its flags), WORK (a
# scratch directory). MPIEXEC comes with '|' between its words.
set(run_timeout_s 100)
include("${CMAKE_CURRENT_LIST_DIR}/../mpi_compare_support.cmake")

set(scenario "${WORK}/scenario.json")
file(WRITE "${scenario}" "{\"max_sleep_us\": 500}")
# 37 runs: not a multiple of the ranks.
set(args campaign --runs 37 --seed 11 --jobs 2 --scenario "${scenario}")

run_checked("${DRIVER}" ${args} --progress none --json "${WORK}/single.json" --csv "${WORK}/single.csv")
set(single_text "${last_out}")
run_checked(${MPIEXEC} "${DRIVER}" ${args} --progress lines --json "${WORK}/mpi.json" --csv "${WORK}/mpi.csv")
if(NOT last_err MATCHES "MPI, 2 ranks")
  message(FATAL_ERROR "the MPI run did not run on 2 ranks:\n${last_err}")
endif()
# Rank 0 counts only its own 19 runs: its progress lines must say so.
if(NOT last_err MATCHES "campaign, rank 0 of 2: [0-9]+/19 of its runs")
  message(FATAL_ERROR "the progress lines do not say they count rank 0's share:\n${last_err}")
endif()
if(NOT last_out STREQUAL single_text)
  message(FATAL_ERROR "text summaries differ:\n--- single\n${single_text}\n--- mpi\n${last_out}")
endif()
expect_same_file("${WORK}/single.json" "${WORK}/mpi.json")
expect_same_file("${WORK}/single.csv" "${WORK}/mpi.csv")

# run_distributed(): every rank must hold every result, in the order of the seeds.
run_checked("${DRIVER}" batch --count 23 --seed 5 --out "${WORK}/batch_single")
run_checked(${MPIEXEC} "${DRIVER}" batch --count 23 --seed 5 --out "${WORK}/batch_mpi")
if(NOT last_out MATCHES "rank 0 of 2" OR NOT last_out MATCHES "rank 1 of 2")
  message(FATAL_ERROR "batch did not run on 2 ranks:\n${last_out}")
endif()
expect_same_file("${WORK}/batch_single.rank0.json" "${WORK}/batch_mpi.rank0.json")
expect_same_file("${WORK}/batch_single.rank0.json" "${WORK}/batch_mpi.rank1.json")
message(STATUS "MPI campaign and batch equal the single-process ones")
