# Automatic tuning of the firmware's parameters (`cpt-sim tune`): the catalogue of tunable
# parameters, the objective, the NLopt loop (generic over an evaluation function) and its
# trace CSV. The subcommand itself is host_sim/cli/tune_command.cpp.
# libnlopt-cxx-dev depends on libnlopt-dev, whose C-only NLoptConfig.cmake a plain
# find_package(NLopt) finds first: point at the C++ one.
find_package(NLopt 2.7 REQUIRED CONFIG HINTS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx)

add_library(cpt_tuning STATIC
  tunable_parameter.cpp
  objective.cpp
  tuner.cpp
  tune_trace_csv.cpp
)
add_library(cpt::tuning ALIAS cpt_tuning)
target_link_libraries(cpt_tuning
  PUBLIC cpt::firmware cpt::scenario_json cpt::campaign
  PRIVATE NLopt::nlopt_cxx)
target_include_directories(cpt_tuning PUBLIC ${PROJECT_SOURCE_DIR})
cpt_host_rules(cpt_tuning)
