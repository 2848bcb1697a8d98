# GoogleTest suites mirroring the source tree, the no-heap checks and the benchmarks.
find_package(GTest REQUIRED)
include(GoogleTest)

# cpt_add_test(<name> SOURCES ... [LIBS ...]): one GoogleTest executable, its cases
# registered with ctest one by one.
function(cpt_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  cpt_host_rules(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(firmware)
if(CPT_BUILD_HOST_SIM)
  add_subdirectory(host_sim)
endif()
if(CPT_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
