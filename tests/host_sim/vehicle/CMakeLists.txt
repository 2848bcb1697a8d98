cpt_add_test(vehicle_test SOURCES vehicle_test.cpp LIBS cpt::vehicle)

# cpt-sim vehicle-check, run as a user would (the runner is shared with the CLI tests).
cpt_add_test(vehicle_cli_test
  SOURCES vehicle_cli_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../cli/run_command.cpp)
target_include_directories(vehicle_cli_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../cli)
target_compile_definitions(vehicle_cli_test PRIVATE CPT_SIM_PATH="$<TARGET_FILE:cpt-sim>")
add_dependencies(vehicle_cli_test cpt-sim)
