# Tests of the filament plume model (issue 3). The statistical ones run fixed seeds with the
# tolerances stated next to them. Under the sanitizers (Debug, about 30x slower) they simulate
# a quarter of the time (CPT_PLUME_QUICK_TESTS, see plume_test_support.hpp), with tolerances
# that hold for both lengths.
set(plume_quick $<OR:$<BOOL:${CPT_SANITIZE}>,$<CONFIG:Debug>>)

cpt_add_test(plume_test
  SOURCES
    plume_params_test.cpp
    coloured_noise_test.cpp
    fast_normal_test.cpp
    wind_field_test.cpp
    filament_field_test.cpp
    plume_statistics_test.cpp
  LIBS cpt::plume)
target_compile_definitions(plume_test PRIVATE $<${plume_quick}:CPT_PLUME_QUICK_TESTS=1>)

# Its own executable: it replaces the global operator new to count allocations.
cpt_add_test(plume_no_allocation_test SOURCES plume_no_allocation_test.cpp LIBS cpt::plume)

cpt_add_test(plume_cli_test
  SOURCES plume_cli_test.cpp ${PROJECT_SOURCE_DIR}/tests/host_sim/cli/run_command.cpp
)
target_include_directories(plume_cli_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/host_sim/cli)
target_compile_definitions(plume_cli_test PRIVATE CPT_SIM_PATH="$<TARGET_FILE:cpt-sim>")
add_dependencies(plume_cli_test cpt-sim)
