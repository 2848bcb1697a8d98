cpt_add_test(scheduler_test SOURCES scheduler/scheduler_test.cpp LIBS cpt::firmware)
cpt_add_test(siz_test
  SOURCES siz/lcdp_queue_test.cpp siz/siz_f_test.cpp siz/siz_f_property_test.cpp
          siz/near_source_rule_test.cpp siz/detection_peaks_test.cpp
          siz/deadline_rule_test.cpp
  LIBS cpt::firmware)
add_subdirectory(no_heap)
add_subdirectory(link_check)
cpt_add_test(sensing_test
  SOURCES sensing/sensor_health_test.cpp sensing/chemical_detector_test.cpp
          sensing/flow_estimator_test.cpp sensing/response_compensator_test.cpp
  LIBS cpt::firmware)
cpt_add_test(behaviour_test
  SOURCES behaviour/transition_table_test.cpp behaviour/behaviour_machine_test.cpp behaviour/behaviour_params_test.cpp
  LIBS cpt::firmware)
cpt_add_test(guidance_test SOURCES guidance/guidance_test.cpp LIBS cpt::firmware)
cpt_add_test(payload_app_test
  SOURCES app/payload_app_test.cpp app/payload_app_deadline_test.cpp app/payload_params_test.cpp
  app/cross_target_bits_test.cpp
  LIBS cpt::firmware)
cpt_add_test(config_test
  SOURCES config/params_text_reader_test.cpp config/params_blob_test.cpp config/key_units_test.cpp
  LIBS cpt::firmware)
