# Compile rules shared by the targets of this project.
#
# cpt_firmware_rules(<target>): the rules of the portable core (firmware/ and hal/):
# no exceptions, no RTTI, every warning that catches a silent conversion, all of them fatal.
# The INTERFACE part makes anything that includes the core's headers obey the same rules for
# them (a test still may use exceptions in its own code: it is compiled with its own flags).
set(CPT_STRICT_WARNINGS -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow
    -Wdouble-promotion -Wcast-align -Wnull-dereference -Werror)

function(cpt_firmware_rules target)
  get_target_property(kind ${target} TYPE)
  if(kind STREQUAL "INTERFACE_LIBRARY")
    return()
  endif()
  target_compile_options(${target} PRIVATE ${CPT_STRICT_WARNINGS} -fno-exceptions -fno-rtti)
endfunction()

# cpt_host_rules(<target>): host code (host_sim, tests, benchmarks) keeps exceptions and RTTI
# (CLI11, nlohmann-json and GoogleTest need them) but is held to the same warning level.
# GCC 12 at -O3 (a Release build) warns falsely that std::string's operator+ copies
# overlapping memory (-Wrestrict; GCC bug 105329, fixed in GCC 13), at any "," + std::string:
# off there, so that -Werror does not stop a Release build on code that is correct.
function(cpt_host_rules target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Werror
    $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>)
endfunction()
