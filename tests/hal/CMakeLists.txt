cpt_add_test(clock_test SOURCES clock_test.cpp LIBS cpt::hal)
