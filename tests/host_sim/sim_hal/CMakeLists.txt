cpt_add_test(sim_hal_test SOURCES sim_hal_test.cpp world_test.cpp LIBS cpt::sim_hal)
if(TARGET cpt_plume)
  cpt_add_test(world_plume_test SOURCES world_plume_test.cpp LIBS cpt::sim_hal cpt::plume)
endif()
