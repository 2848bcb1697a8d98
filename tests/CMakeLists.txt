# GoogleTest suites mirroring the source tree, the no-heap checks and the benchmarks.
# A cross build finds no GoogleTest for its target (Debian's libgtest is built for the host):
# it builds GoogleTest from the sources that Debian's googletest package installs.
if(CMAKE_CROSSCOMPILING)
  set(cpt_gtest_src /usr/src/googletest)
  if(NOT EXISTS ${cpt_gtest_src}/CMakeLists.txt)
    message(FATAL_ERROR "cross build: GoogleTest sources not found in ${cpt_gtest_src} "
                        "(Debian package googletest)")
  endif()
  set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
  set(BUILD_GMOCK OFF CACHE BOOL "" FORCE)
  add_subdirectory(${cpt_gtest_src} ${CMAKE_BINARY_DIR}/googletest EXCLUDE_FROM_ALL SYSTEM)
  # GoogleTest's own CMakeLists defines GTest::gtest and GTest::gtest_main.
else()
  find_package(GTest REQUIRED)
endif()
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

# cpt_mpi_launcher(<launch_var> <env_var>) (with CPT_WITH_MPI): the command that starts two
# ranks, as one argument with '|' between its words (for a -P script to split), and the
# environment it needs. OpenMPI refuses to start as root without these, wants
# --oversubscribe for more ranks than cores, and in containers its shared-memory transport's
# single-copy (CMA) mode may lack ptrace rights: turn that off. One machine: shared memory
# only, no TCP probing.
function(cpt_mpi_launcher launch_var env_var)
  if(NOT MPIEXEC_EXECUTABLE)
    message(FATAL_ERROR "CPT_WITH_MPI is ON but no MPI launcher (mpiexec) was found for the MPI "
                        "tests (install openmpi-bin, or configure with -DCPT_WITH_MPI=OFF)")
  endif()
  set(mpi_launch ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 ${MPIEXEC_PREFLAGS})
  set(mpi_env "")
  execute_process(COMMAND ${MPIEXEC_EXECUTABLE} --version OUTPUT_VARIABLE mpi_version
                  ERROR_QUIET TIMEOUT 20)
  if(mpi_version MATCHES "Open MPI|OpenRTE")
    list(APPEND mpi_launch --oversubscribe)
    list(APPEND mpi_env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
         OMPI_MCA_btl=self,vader OMPI_MCA_btl_vader_single_copy_mechanism=none)
  endif()
  if(CPT_SANITIZE)
    # OpenMPI's own allocations at MPI_Init are never freed: LeakSanitizer would fail every
    # MPI process at exit. Address and UB checks stay on.
    list(APPEND mpi_env ASAN_OPTIONS=detect_leaks=0)
  endif()
  string(REPLACE ";" "|" mpi_launch_arg "${mpi_launch}")
  set(${launch_var} "${mpi_launch_arg}" PARENT_SCOPE)
  set(${env_var} "${mpi_env}" PARENT_SCOPE)
endfunction()

add_subdirectory(hal)
add_subdirectory(firmware)
add_subdirectory(board)
if(CPT_BUILD_HOST_SIM)
  add_subdirectory(host_sim)
endif()
if(CPT_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
add_subdirectory(fuzz)
