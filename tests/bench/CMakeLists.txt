find_package(benchmark REQUIRED)

add_executable(siz_f_bench siz_f_bench.cpp siz_f_worst_case.cpp)
target_link_libraries(siz_f_bench PRIVATE cpt::firmware benchmark::benchmark)
target_include_directories(siz_f_bench PRIVATE ${PROJECT_SOURCE_DIR})
cpt_host_rules(siz_f_bench)

# One SIZ_F evaluation at full capacity, for instruction counting under callgrind; it also
# prints the static RAM of the core's objects.
add_executable(siz_f_one_evaluation siz_f_one_evaluation.cpp siz_f_worst_case.cpp)
target_link_libraries(siz_f_one_evaluation PRIVATE cpt::firmware)
target_include_directories(siz_f_one_evaluation PRIVATE ${PROJECT_SOURCE_DIR})
cpt_host_rules(siz_f_one_evaluation)

# The instruction budget (1,000,000 per evaluation at 128 LCDPs) as a test. Instruction
# counts do not depend on machine load, unlike wall-clock time.
find_program(VALGRIND valgrind)
if(NOT VALGRIND)
  message(WARNING "valgrind not found: the SIZ_F instruction-budget test is not registered "
                  "(tools/setup.sh installs valgrind)")
endif()
if(VALGRIND)
  add_test(NAME siz_f_full_queue_costs_at_most_1M_instructions
    COMMAND ${CMAKE_COMMAND} -DVALGRIND=${VALGRIND}
      -DPROBE=$<TARGET_FILE:siz_f_one_evaluation> -DBUDGET=1000000
      -P ${CMAKE_CURRENT_SOURCE_DIR}/check_instruction_budget.cmake)
endif()

# The filament plume model at steady state in the paper scenario (issue 3): simulated seconds
# per wall-clock second on one core.
add_executable(plume_bench plume_bench.cpp)
target_link_libraries(plume_bench PRIVATE cpt::plume benchmark::benchmark)
target_include_directories(plume_bench PRIVATE ${PROJECT_SOURCE_DIR})
cpt_host_rules(plume_bench)
