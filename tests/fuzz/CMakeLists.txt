# Fuzz targets for what the board parses: its params-file reader, the parameter blob and its
# loader, and (where the simulator is built) the two params readers against each other. Each
# target checks the invariants its file states on every input (fuzz_check.hpp aborts).
#
# Built two ways:
#  - CPT_BUILD_FUZZERS (clang, the `fuzz` preset): with libFuzzer, AddressSanitizer and
#    UndefinedBehaviorSanitizer; ctest runs each for a fixed number of inputs from a fixed
#    seed, starting from the corpus below (run_fuzzer.cmake). Longer runs: README.md here.
#  - otherwise, with the tests: with fuzz_replay_main.cpp, which runs the corpus once, so the
#    targets build and their invariants are checked on every preset, aarch64 under qemu too.
#
# The corpus: the shipped params files, the hand-written edge cases in corpus/, and the
# inputs that once broke an invariant, kept in regressions/.
set(cpt_fuzz_corpus ${PROJECT_SOURCE_DIR}/examples/params ${CMAKE_CURRENT_SOURCE_DIR}/corpus
                    ${CMAKE_CURRENT_SOURCE_DIR}/regressions)

# cpt_add_fuzzer(<name> RUNS <n> SOURCES ... LIBS ...)
function(cpt_add_fuzzer name)
  cmake_parse_arguments(F "" "RUNS" "SOURCES;LIBS" ${ARGN})
  if(CPT_BUILD_FUZZERS)
    add_executable(${name} ${F_SOURCES})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    add_test(NAME ${name}
      COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:${name}> -DRUNS=${F_RUNS}
              -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/${name}_work
              "-DCORPUS=${cpt_fuzz_corpus}"
              -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
  else()
    add_executable(${name} ${F_SOURCES} fuzz_replay_main.cpp)
    add_test(NAME ${name} COMMAND ${name} ${cpt_fuzz_corpus})
  endif()
  target_link_libraries(${name} PRIVATE ${F_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  cpt_host_rules(${name})
  add_dependencies(cpt_fuzzers ${name})
endfunction()

add_custom_target(cpt_fuzzers)
cpt_add_fuzzer(params_text_fuzz RUNS 300000
  SOURCES params_text_fuzz.cpp LIBS cpt::firmware)
cpt_add_fuzzer(params_blob_fuzz RUNS 200000
  SOURCES params_blob_fuzz.cpp LIBS cpt::firmware)
if(CPT_BUILD_HOST_SIM)
  cpt_add_fuzzer(params_readers_agree_fuzz RUNS 100000
    SOURCES params_readers_agree_fuzz.cpp LIBS cpt::scenario_json cpt::firmware)
endif()
