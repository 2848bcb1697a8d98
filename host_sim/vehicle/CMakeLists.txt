# The vehicle: 3-DOF hydrodynamics, actuators, autopilots, and the performance manoeuvres.
add_library(cpt_vehicle STATIC
  autopilot.cpp
  hydrodynamics.cpp
  performance.cpp
  vehicle.cpp
  vehicle_params.cpp
)
add_library(cpt::vehicle ALIAS cpt_vehicle)
target_link_libraries(cpt_vehicle PUBLIC cpt::sim_core Eigen3::Eigen)
cpt_host_rules(cpt_vehicle)
# Eigen's fixed-size expressions are tens of times slower unoptimised; Debug (the asan
# preset) keeps its checks and sanitizers at -O1, which AddressSanitizer itself recommends.
target_compile_options(cpt_vehicle PRIVATE $<$<CONFIG:Debug>:-O1>)
