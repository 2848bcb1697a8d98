# The tuner: its parameter catalogue, objective, NLopt loop (on synthetic problems) and trace
# CSV as unit tests, and (with CPT_WITH_MPI) a tiny `cpt-sim tune` under `mpirun -n 2`, one
# stopped there by SIGUSR1 and one whose outputs cannot be written. `cpt-sim tune` in one process is tests/host_sim/cli's.
cpt_add_test(tuning_test
  SOURCES tunable_parameter_test.cpp objective_test.cpp tuner_test.cpp tune_trace_csv_test.cpp
  LIBS cpt::tuning cpt::mission)

if(CPT_WITH_MPI AND NOT CPT_SANITIZE)
  cpt_mpi_launcher(mpi_launch_arg mpi_env)
  add_test(NAME tuning_mpi_two_ranks
    COMMAND ${CMAKE_COMMAND}
      "-DCPT_SIM=$<TARGET_FILE:cpt-sim>"
      "-DMPIEXEC=${mpi_launch_arg}"
      "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/mpi_work"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/mpi_tune_compare.cmake)
  set_tests_properties(tuning_mpi_two_ranks PROPERTIES TIMEOUT 600 ENVIRONMENT "${mpi_env}")
  add_test(NAME tuning_mpi_sigusr1_writes_the_best_so_far
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_tune_interrupt.sh
      "$<TARGET_FILE:cpt-sim>" "${CMAKE_CURRENT_BINARY_DIR}/mpi_interrupt_work" "${mpi_launch_arg}")
  set_tests_properties(tuning_mpi_sigusr1_writes_the_best_so_far PROPERTIES
    TIMEOUT 400 ENVIRONMENT "${mpi_env}")
  add_test(NAME tuning_mpi_an_unwritable_output_ends_every_rank
    COMMAND ${CMAKE_COMMAND}
      "-DCPT_SIM=$<TARGET_FILE:cpt-sim>"
      "-DMPIEXEC=${mpi_launch_arg}"
      "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/mpi_output_failure_work"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/mpi_tune_output_failure.cmake)
  set_tests_properties(tuning_mpi_an_unwritable_output_ends_every_rank PROPERTIES
    TIMEOUT 700 ENVIRONMENT "${mpi_env}")
endif()
