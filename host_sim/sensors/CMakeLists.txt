# Sensor models: fluorometer, DVL and the navigation solution, each sampled on its own clock.
add_library(cpt_sensors STATIC
  dvl.cpp
  fluorometer.cpp
  navigation.cpp
)
add_library(cpt::sensors ALIAS cpt_sensors)
target_link_libraries(cpt_sensors PUBLIC cpt::vehicle cpt::sim_core)
cpt_host_rules(cpt_sensors)
# Eigen's fixed-size expressions are tens of times slower unoptimised; Debug (the asan
# preset) keeps its checks and sanitizers at -O1, which AddressSanitizer itself recommends.
target_compile_options(cpt_sensors PRIVATE $<$<CONFIG:Debug>:-O1>)
