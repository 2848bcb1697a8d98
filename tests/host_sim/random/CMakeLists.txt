cpt_add_test(rng_test SOURCES rng_test.cpp LIBS cpt::sim_core)
