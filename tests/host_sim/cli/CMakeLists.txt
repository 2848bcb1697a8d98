cpt_add_test(cli_test SOURCES siz_cli_test.cpp params_blob_cli_test.cpp run_command.cpp)
target_compile_definitions(cli_test PRIVATE
  CPT_SIM_PATH="$<TARGET_FILE:cpt-sim>"
  CPT_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
add_dependencies(cli_test cpt-sim)
