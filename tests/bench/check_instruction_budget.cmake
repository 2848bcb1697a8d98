# Runs PROBE under callgrind, counting only cpt_measured_evaluation, and fails when the count
# exceeds BUDGET. Usage: cmake -DVALGRIND=... -DPROBE=... -DBUDGET=N -P this-file
set(out "${CMAKE_CURRENT_BINARY_DIR}/callgrind.siz_f.out")
execute_process(
  COMMAND ${VALGRIND} --tool=callgrind --callgrind-out-file=${out}
          --toggle-collect=cpt_measured_evaluation ${PROBE}
  RESULT_VARIABLE status OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "callgrind run failed (${status}):\n${stdout}\n${stderr}")
endif()
file(STRINGS ${out} totals REGEX "^(summary|totals):")
list(GET totals 0 line)
string(REGEX MATCH "[0-9]+" instructions "${line}")
message(STATUS "${stdout}")
message(STATUS "one SIZ_F evaluation at full queue: ${instructions} instructions (budget ${BUDGET})")
# A count of 0 (or none) means the toggle named nothing that ran, say after a rename: then
# nothing was measured, which must not pass as within the budget.
if(NOT instructions OR NOT instructions GREATER 0)
  message(FATAL_ERROR "callgrind counted no instruction in cpt_measured_evaluation "
                      "(${line}): the measured function was not found or did not run")
endif()
if(instructions GREATER BUDGET)
  message(FATAL_ERROR "${instructions} instructions exceed the budget of ${BUDGET}")
endif()
