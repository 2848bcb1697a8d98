# The simulated HAL back ends over the vehicle and sensor models, and the lock-step World.
add_library(cpt_sim_hal STATIC
  sim_devices.cpp
  world.cpp
)
add_library(cpt::sim_hal ALIAS cpt_sim_hal)
target_link_libraries(cpt_sim_hal PUBLIC cpt::sensors cpt::vehicle cpt::sim_core cpt::hal)
cpt_host_rules(cpt_sim_hal)
# Eigen's fixed-size expressions are tens of times slower unoptimised; Debug (the asan
# preset) keeps its checks and sanitizers at -O1, which AddressSanitizer itself recommends.
target_compile_options(cpt_sim_hal PRIVATE $<$<CONFIG:Debug>:-O1>)
