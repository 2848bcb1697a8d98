cpt_add_test(scenario_json_test SOURCES scenario_json_test.cpp LIBS cpt::mission)

# Closed-loop missions. The allocation counter replaces malloc, which the sanitizers own.
if(NOT CPT_SANITIZE)
  cpt_add_test(closed_loop_test
    SOURCES closed_loop_test.cpp ${PROJECT_SOURCE_DIR}/tests/firmware/no_heap/counting_allocator.cpp
    LIBS cpt::mission)
  target_include_directories(closed_loop_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/firmware/no_heap)
endif()

cpt_add_test(run_cli_test SOURCES run_cli_test.cpp ${PROJECT_SOURCE_DIR}/tests/host_sim/cli/run_command.cpp)
target_include_directories(run_cli_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/host_sim/cli)
target_compile_definitions(run_cli_test PRIVATE CPT_SIM_PATH="$<TARGET_FILE:cpt-sim>")
add_dependencies(run_cli_test cpt-sim)
