# The campaign engine over a synthetic mission: unit tests, the subcommand through a test
# driver, and (with CPT_WITH_MPI) the same driver under `mpirun -n 2`.
cpt_add_test(campaign_test SOURCES campaign_test.cpp LIBS cpt::campaign)

add_executable(campaign_test_driver campaign_test_driver.cpp)
target_link_libraries(campaign_test_driver PRIVATE cpt::campaign_cli)
target_include_directories(campaign_test_driver PRIVATE ${PROJECT_SOURCE_DIR})
cpt_host_rules(campaign_test_driver)

cpt_add_test(campaign_cli_test SOURCES campaign_cli_test.cpp ../cli/run_command.cpp)
target_compile_definitions(campaign_cli_test PRIVATE
  CPT_SIM_PATH="$<TARGET_FILE:campaign_test_driver>")
add_dependencies(campaign_cli_test campaign_test_driver)

if(CPT_WITH_MPI)
  cpt_mpi_launcher(mpi_launch_arg mpi_env)
  add_test(NAME campaign_mpi_two_ranks
    COMMAND ${CMAKE_COMMAND}
      "-DDRIVER=$<TARGET_FILE:campaign_test_driver>"
      "-DMPIEXEC=${mpi_launch_arg}"
      "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/mpi_work"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/mpi_compare.cmake)
  set_tests_properties(campaign_mpi_two_ranks PROPERTIES TIMEOUT 240 ENVIRONMENT "${mpi_env}")
  add_test(NAME campaign_mpi_sigusr1_interrupts_every_rank
    COMMAND ${CMAKE_COMMAND}
      "-DDRIVER=$<TARGET_FILE:campaign_test_driver>"
      "-DMPIEXEC=${mpi_launch_arg}"
      "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/mpi_interrupt_work"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/mpi_interrupt.cmake)
  set_tests_properties(campaign_mpi_sigusr1_interrupts_every_rank PROPERTIES
    TIMEOUT 120 ENVIRONMENT "${mpi_env}")
endif()
