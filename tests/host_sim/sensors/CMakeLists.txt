cpt_add_test(sensors_test SOURCES sensors_test.cpp LIBS cpt::sensors)
