# Reading a file whole (host_sim/scenario/json_reader): its bytes, or an error naming it.
cpt_add_test(json_reader_test SOURCES json_reader_test.cpp LIBS cpt::scenario_json)

# The params-file map (host_sim/scenario/firmware_params_json): its numeric keys as the tuner
# sees them. Reading and writing whole files is specified in tests/host_sim/mission.
cpt_add_test(scenario_json_keys_test
  SOURCES numeric_param_key_test.cpp
  LIBS cpt::scenario_json)

# The board's reader (firmware/config) against this one, on good, bad and damaged files.
cpt_add_test(board_reader_agreement_test
  SOURCES board_reader_agreement_test.cpp
  LIBS cpt::scenario_json cpt::firmware)
target_compile_definitions(board_reader_agreement_test PRIVATE
  CPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
