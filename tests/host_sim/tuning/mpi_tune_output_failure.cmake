# ctest script: under `mpirun -n 2 cpt-sim tune`, an output that rank 0 cannot write at the
# end (here /dev/full, a device on which every write fails) ends the tuning with status 1
# after everything else is done: both ranks fly the validation together (rank 0 leaving
# early used to leave rank 1 waiting for it for ever), the result is printed, and the output
# that could be written is. Inputs: CPT_SIM, MPIEXEC (the launcher and its flags, '|' between
# its words), WORK (a scratch directory).
set(run_timeout_s 300)
include("${CMAKE_CURRENT_LIST_DIR}/../mpi_compare_support.cmake")

set(common tune --param siz.eps_f_m --runs 2 --seed 4 --max-evals 2 --validate-runs 2 --jobs 1)

# Runs the tune under mpirun; fails the test unless it ends (within the timeout) with status
# 1, the validation printed and `message` on stderr.
function(expect_output_failure message)
  run_expecting(1 ${MPIEXEC} "${CPT_SIM}" ${common} ${ARGN})
  if(NOT last_out MATCHES "validation: 2 runs of seed 1004")
    message(FATAL_ERROR "no validation on stdout: ${ARGN}\nstdout:\n${last_out}\nstderr:\n${last_err}")
  endif()
  string(FIND "${last_err}" "${message}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "stderr does not say '${message}': ${ARGN}\nstderr:\n${last_err}")
  endif()
endfunction()

expect_output_failure("cpt-sim: error: writing '/dev/full' failed at evaluation 1"
                      --out "${WORK}/best.json" --trace /dev/full)
if(NOT EXISTS "${WORK}/best.json")
  message(FATAL_ERROR "the trace failed and --out was not written")
endif()
expect_output_failure("cpt-sim: error: writing '/dev/full' failed"
                      --out /dev/full --trace "${WORK}/trace.csv")
file(STRINGS "${WORK}/trace.csv" rows)
list(LENGTH rows row_count)
if(NOT row_count EQUAL 3)
  message(FATAL_ERROR "--out failed and the trace has ${row_count} lines, not a header and 2 rows")
endif()
message(STATUS "an output rank 0 cannot write ends the MPI tune with status 1, validated")
