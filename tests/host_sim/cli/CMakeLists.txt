cpt_add_test(cli_test
  SOURCES siz_cli_test.cpp params_blob_cli_test.cpp command_support_cli_test.cpp
          command_line_cli_test.cpp run_command.cpp)
target_compile_definitions(cli_test PRIVATE
  CPT_SIM_PATH="$<TARGET_FILE:cpt-sim>"
  CPT_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
add_dependencies(cli_test cpt-sim)

cpt_add_test(staged_output_test SOURCES staged_output_test.cpp LIBS cpt::campaign_cli)

# `cpt-sim tune` on tiny real problems (a handful of missions each).
cpt_add_test(tuning_cli_test SOURCES tune_cli_test.cpp run_command.cpp)
target_compile_definitions(tuning_cli_test PRIVATE CPT_SIM_PATH="$<TARGET_FILE:cpt-sim>")
add_dependencies(tuning_cli_test cpt-sim)
# Under the sanitizers a mission is ten times slower: the tests that fly real tunes skip there
# (the host preset runs them; the tuner's own code is covered by tuning_test on both).
if(CPT_SANITIZE)
  target_compile_definitions(tuning_cli_test PRIVATE CPT_SANITIZED_BUILD=1)
endif()

# `cpt-sim campaign` under `mpirun -n 2` against one process (campaign_mpi_two_ranks covers
# the engine with a synthetic mission; this one flies the real missions). Skipped under the
# sanitizers, where a mission is ten times slower.
if(CPT_WITH_MPI AND NOT CPT_SANITIZE)
  cpt_mpi_launcher(mpi_launch_arg mpi_env)
  add_test(NAME cli_campaign_mpi_two_ranks
    COMMAND ${CMAKE_COMMAND}
      "-DCPT_SIM=$<TARGET_FILE:cpt-sim>"
      "-DMPIEXEC=${mpi_launch_arg}"
      "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/mpi_campaign_work"
      "-DSCENARIO=${PROJECT_SOURCE_DIR}/examples/scenarios/random_source.json"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/mpi_campaign_compare.cmake)
  set_tests_properties(cli_campaign_mpi_two_ranks PROPERTIES TIMEOUT 600 ENVIRONMENT "${mpi_env}")
endif()
