# ctest script: `mpirun -n 2 cpt-sim tune` gives exactly what one process gives: the same
# trace, the same params file and the same text on stdout. Inputs: CPT_SIM, MPIEXEC (the
# launcher and its flags, '|' between its words), WORK (a scratch directory).
set(run_timeout_s 500)
include("${CMAKE_CURRENT_LIST_DIR}/../mpi_compare_support.cmake")

# 3 runs per evaluation: not a multiple of the ranks; seed 4 has successes among them. Both
# invocations write the same paths (moved aside in between) so that their stdout, which
# names the --out file, can be compared.
set(args tune --param siz.eps_f_m --param siz.n_min=4:6 --runs 3 --seed 4
    --max-evals 2 --validate-runs 1 --jobs 1 --out "${WORK}/best.json" --trace "${WORK}/trace.csv")

run_checked("${CPT_SIM}" ${args})
set(single_out "${last_out}")
file(RENAME "${WORK}/best.json" "${WORK}/single_best.json")
file(RENAME "${WORK}/trace.csv" "${WORK}/single_trace.csv")

run_checked(${MPIEXEC} "${CPT_SIM}" ${args})
if(NOT last_err MATCHES "MPI, 2 ranks")
  message(FATAL_ERROR "the MPI tune did not run on 2 ranks:\n${last_err}")
endif()
if(NOT last_out STREQUAL single_out)
  message(FATAL_ERROR "stdout differs:\n--- single\n${single_out}\n--- mpi\n${last_out}")
endif()
expect_same_file("${WORK}/single_trace.csv" "${WORK}/trace.csv")
expect_same_file("${WORK}/single_best.json" "${WORK}/best.json")
message(STATUS "the MPI tune equals the single-process one")
