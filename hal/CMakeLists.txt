# hal: interfaces and plain value types only. Header-only, so an INTERFACE library; the
# firmware core and every HAL back end (board/, host_sim/sim_hal) depend on it.
add_library(cpt_hal INTERFACE)
add_library(cpt::hal ALIAS cpt_hal)
target_include_directories(cpt_hal INTERFACE ${PROJECT_SOURCE_DIR})
target_compile_features(cpt_hal INTERFACE cxx_std_20)
