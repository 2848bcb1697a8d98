# The portable firmware core: no heap, no exceptions, no RTTI, no OS. It depends on hal/ only;
# a board or the simulator links a HAL back end to it.
add_library(cpt_firmware STATIC
  siz/siz_f.cpp
  siz/near_source_rule.cpp
  sensing/chemical_detector.cpp
  sensing/flow_estimator.cpp
  behaviour/behaviour_machine.cpp
  guidance/cloverleaf_planner.cpp
  guidance/find_plume_planner.cpp
  app/payload_app.cpp
  config/params_error.cpp
  config/json_document.cpp
  config/params_text_reader.cpp
  config/params_blob.cpp
)
add_library(cpt::firmware ALIAS cpt_firmware)
target_link_libraries(cpt_firmware PUBLIC cpt::hal)
target_include_directories(cpt_firmware PUBLIC ${PROJECT_SOURCE_DIR})
cpt_firmware_rules(cpt_firmware)
