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
  # OpenMPI refuses to start as root without these, wants --oversubscribe for more ranks
  # than cores, and in containers its shared-memory transport's single-copy (CMA) mode may
  # lack ptrace rights: turn that off. One machine: shared memory only, no TCP probing.
  set(mpi_launch ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 ${MPIEXEC_PREFLAGS})
  set(mpi_env "")
  execute_process(COMMAND ${MPIEXEC_EXECUTABLE} --version OUTPUT_VARIABLE mpi_version
                  ERROR_QUIET TIMEOUT 20)
  if(mpi_version MATCHES "Open MPI|OpenRTE")
    list(APPEND mpi_launch --oversubscribe)
    list(APPEND mpi_env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
         OMPI_MCA_btl=self,vader OMPI_MCA_btl_vader_single_copy_mechanism=none)
  endif()
  if(CPT_SANITIZE)
    # OpenMPI's own allocations at MPI_Init are never freed: LeakSanitizer would fail every
    # MPI process at exit. Address and UB checks stay on.
    list(APPEND mpi_env ASAN_OPTIONS=detect_leaks=0)
  endif()
  string(REPLACE ";" "|" mpi_launch_arg "${mpi_launch}")  # one argument for the script
  add_test(NAME campaign_mpi_two_ranks
    COMMAND ${CMAKE_COMMAND}
      "-DDRIVER=$<TARGET_FILE:campaign_test_driver>"
      "-DMPIEXEC=${mpi_launch_arg}"
      "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/mpi_work"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/mpi_compare.cmake)
  set_tests_properties(campaign_mpi_two_ranks PROPERTIES TIMEOUT 240 ENVIRONMENT "${mpi_env}")
endif()
