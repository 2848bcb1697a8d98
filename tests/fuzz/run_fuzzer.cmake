# ctest's run of one libFuzzer target: a fixed number of inputs from a fixed seed, so a run is
# bounded by work, not by the clock. New inputs go to a fresh WORK_DIR (the first corpus
# directory, which libFuzzer writes to), never into the source tree; an input that breaks an
# invariant is saved there as crash-* (or leak-*, timeout-*) and named on the way out.
# -max_len is past the blob loader's 8 KiB buffer, so that a blob too large for it is tried
# (libFuzzer cuts a longer seed to -max_len, and grows no input past the longest seed).
#   cmake -DFUZZER=... -DRUNS=N -DWORK_DIR=... -DCORPUS="dir;dir" -P run_fuzzer.cmake
foreach(var FUZZER RUNS WORK_DIR CORPUS)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_fuzzer.cmake: ${var} is not set")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR}/corpus)
execute_process(
  COMMAND ${FUZZER} -runs=${RUNS} -seed=1 -max_len=9000 -timeout=10 -rss_limit_mb=2048
          -print_final_stats=1 -artifact_prefix=${WORK_DIR}/ ${WORK_DIR}/corpus ${CORPUS}
  RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  file(GLOB found ${WORK_DIR}/crash-* ${WORK_DIR}/leak-* ${WORK_DIR}/timeout-*
       ${WORK_DIR}/oom-*)
  message(FATAL_ERROR "${FUZZER} failed (${status}); the input: ${found} (copy it into "
                      "tests/fuzz/regressions/ once fixed)")
endif()
