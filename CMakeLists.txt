cmake_minimum_required(VERSION 3.25)
project(cpt_auv
  VERSION 0.1.0
  DESCRIPTION "Moth-inspired chemical plume tracing: AUV payload firmware and host simulator"
  LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# What to build. A cross build for the payload board turns the host parts off.
option(CPT_BUILD_HOST_SIM "Build the host simulator (cpt-sim) and its libraries" ON)
option(CPT_BUILD_TESTS "Build the GoogleTest suites" ON)
option(CPT_BUILD_BENCHMARKS "Build the Google Benchmark executables" ON)
option(CPT_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CPT_BUILD_FUZZERS "Build the fuzz targets with libFuzzer (clang), instrumenting everything" OFF)

if(CPT_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CPT_BUILD_FUZZERS needs clang (libFuzzer): configure with the `fuzz` "
                        "preset, or CXX=clang++")
  endif()
  # Coverage feedback for libFuzzer in every library the targets link, and the sanitizers that
  # turn a silent out-of-bounds read or an undefined operation into a crash it reports.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined,float-cast-overflow
                      -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()

# float-cast-overflow is not in GCC's `undefined` (clang's has it; named in both for clarity):
# a double out of an integer's (or a float's) range cast to it is undefined behaviour too, and
# the firmware converts seconds to microseconds.
if(CPT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()

# Determinism across targets: GCC's C++ default is -ffp-contract=fast, which fuses a*b+c into
# one FMA wherever the target has one. aarch64 always has it, x86-64 without -march does not,
# so the same firmware would round differently on the payload board and on the PC that tuned
# it (on near-tied LCDPs SIZ_F then picks another one). Off everywhere, each operation rounds
# as written, on every target and in every plume SIMD clone (host_sim/plume).
add_compile_options(-ffp-contract=off)

include(cmake/CptWarnings.cmake)

add_subdirectory(hal)
add_subdirectory(firmware)
add_subdirectory(board)
if(CPT_BUILD_HOST_SIM)
  add_subdirectory(host_sim)
endif()

if(CPT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
elseif(CPT_BUILD_FUZZERS)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
