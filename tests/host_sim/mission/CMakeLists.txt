cpt_add_test(scenario_json_test SOURCES scenario_json_test.cpp LIBS cpt::mission)
target_compile_definitions(scenario_json_test PRIVATE CPT_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
cpt_add_test(source_placement_test SOURCES source_placement_test.cpp LIBS cpt::mission)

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

# The mission issue's acceptance figures over 50 fixed seeds (about 20 s of CPU in a release
# build, ten times that under the sanitizers, which the closed-loop tests above already cover).
# The built-in scenario meets them with 42 of 50 and a mean error of 2.81 m (see the README);
# the test fails when a change to the firmware or the simulator loses either.
if(NOT CPT_SANITIZE)
  cpt_add_test(paper_scenario_success_test SOURCES paper_scenario_success_test.cpp
    LIBS cpt::mission cpt::campaign)
endif()
