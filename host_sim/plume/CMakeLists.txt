# cpt_plume: the filament plume model of Farrell et al. (2002), the simulator's Environment.
add_library(cpt_plume STATIC
  plume_params.cpp
  coloured_noise.cpp
  wind_field.cpp
  filament_field.cpp
  plume_model.cpp
  plume_svg.cpp
)
add_library(cpt::plume ALIAS cpt_plume)
target_link_libraries(cpt_plume PUBLIC cpt::sim_core Eigen3::Eigen)
cpt_host_rules(cpt_plume)
# Speed (issue 3 asks >= 3000x real time at the paper scenario):
#  -O3 (outside Debug): the filament, noise and wind loops are written to be vectorised;
#       GCC 12's -O2 (the RelWithDebInfo default) vectorises only very cheap loops.
#  -fno-math-errno (always): lets sqrt be the bare SQRTSS/SQRTPS instruction, without the errno
#       branch, so the normal generator's loop vectorises (without it: 13 ns instead of 0.35 ns
#       a number on this machine). Nothing here reads errno.
# Neither changes results (no -ffast-math): Debug, RelWithDebInfo and every clone give the
# same bits for a seed (checked on this machine: baseline, AVX-512 clone and -O0 agree).
target_compile_options(cpt_plume PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3> -fno-math-errno)
# Determinism: the top-level -ffp-contract=off keeps the AVX2/AVX-512 clones (simd_clones.hpp),
# which have FMA, rounding as the baseline does; with contraction every clone would differ.
option(CPT_PLUME_SIMD_CLONES "Build the plume model's hot loops for AVX2 and AVX-512 too (x86-64, GCC)" ON)
if(CPT_PLUME_SIMD_CLONES)
  target_compile_definitions(cpt_plume PRIVATE CPT_PLUME_SIMD_CLONES=1)
endif()
