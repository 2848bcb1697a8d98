# ctest script: SIGUSR1 sent to mpirun interrupts a campaign on every rank, and rank 0 prints
# the summary of the runs all ranks completed, as Ctrl-C does for one process. One run of the
# synthetic mission sends the signal to its parent, mpirun, which forwards it to the ranks:
# the same path as a user's `kill -USR1 <mpirun>` (with Open MPI, whose mpirun is the ranks'
# parent on one machine). Inputs: DRIVER, MPIEXEC (its words joined
# by '|'), WORK (a scratch directory).
include("${CMAKE_CURRENT_LIST_DIR}/../mpi_compare_support.cmake")

set(scenario "${WORK}/scenario.json")
# Runs of up to 3 ms: 4000 of them outlast the signal's way through mpirun by far.
file(WRITE "${scenario}" "{\"max_sleep_us\": 3000, \"usr1_parent_at\": 100}")
execute_process(
  COMMAND ${MPIEXEC} "${DRIVER}" campaign --runs 4000 --seed 3 --jobs 1 --progress none
          --scenario "${scenario}" --json "${WORK}/summary.json" --csv "${WORK}/runs.csv"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 100)
set(context "exit ${rc}\nstdout:\n${out}\nstderr:\n${err}")
if(NOT rc EQUAL 130)
  message(FATAL_ERROR "an interrupted campaign must exit with 130: ${context}")
endif()
if(NOT out MATCHES "INTERRUPTED: ([0-9]+) of 4000 runs completed")
  message(FATAL_ERROR "no summary of the completed runs on stdout: ${context}")
endif()
set(completed ${CMAKE_MATCH_1})
# Rank 0 ran runs 0, 2, ..., 100 (the one that signalled: late enough that every rank has long
# been running) before it could stop.
if(completed LESS 51 OR completed GREATER_EQUAL 4000)
  message(FATAL_ERROR "${completed} runs completed: not an interruption after run 100: ${context}")
endif()

file(READ "${WORK}/summary.json" summary)
string(JSON interrupted GET "${summary}" interrupted)
string(JSON runs GET "${summary}" runs)
string(JSON requested GET "${summary}" requested)
if(NOT interrupted STREQUAL "ON" OR NOT runs EQUAL completed OR NOT requested EQUAL 4000)
  message(FATAL_ERROR "the JSON summary does not match (interrupted ${interrupted}, runs "
                      "${runs}, requested ${requested}): ${context}")
endif()
file(STRINGS "${WORK}/runs.csv" rows)
list(LENGTH rows lines)
math(EXPR expected "${completed} + 1")
if(NOT lines EQUAL expected)
  message(FATAL_ERROR "runs.csv has ${lines} lines for ${completed} runs and a header")
endif()
message(STATUS "SIGUSR1 through mpirun: ${completed} of 4000 runs summarised, exit 130")
