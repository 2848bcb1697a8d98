# Shared by the ctest scripts that compare a `mpirun -n 2` run with a single-process one
# (campaign/mpi_compare.cmake, tuning/mpi_tune_compare.cmake). Including it splits MPIEXEC
# (given with '|' between its words) into a list and empties the scratch directory WORK; the
# including script sets run_timeout_s (per command) before calling run_checked.
string(REPLACE "|" ";" MPIEXEC "${MPIEXEC}")
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")

# Runs a command; fails the test with its output unless it exits with `status` within
# run_timeout_s (a command that hangs ends the test, not the test run). Leaves its stdout and
# stderr in last_out and last_err.
function(run_expecting status)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                  TIMEOUT ${run_timeout_s})
  if(NOT rc STREQUAL "${status}")
    message(FATAL_ERROR "status '${rc}', not ${status}: ${ARGN}\nstdout:\n${out}\nstderr:\n${err}")
  endif()
  set(last_out "${out}" PARENT_SCOPE)
  set(last_err "${err}" PARENT_SCOPE)
endfunction()

# run_expecting(0 ...).
function(run_checked)
  run_expecting(0 ${ARGN})
  set(last_out "${last_out}" PARENT_SCOPE)
  set(last_err "${last_err}" PARENT_SCOPE)
endfunction()

# Fails the test unless file a is non-empty and b has exactly its content.
function(expect_same_file a b)
  file(READ "${a}" ta)
  file(READ "${b}" tb)
  if(ta STREQUAL "")
    message(FATAL_ERROR "${a} is empty")
  endif()
  if(NOT ta STREQUAL tb)
    message(FATAL_ERROR "${a} and ${b} differ:\n--- ${a}\n${ta}\n--- ${b}\n${tb}")
  endif()
endfunction()
