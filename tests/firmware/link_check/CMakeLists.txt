# The firmware library links without any host_sim object (issue 4), checked three ways:
#
# (a) At build time: firmware_link_check links every object of cpt_firmware (whole archive)
#     with nothing else of the project. An object that needed a symbol of host_sim (or of a
#     board) would leave it undefined and fail the build.
# (b) A test walks cpt_firmware's link closure (LINK_LIBRARIES and INTERFACE_LINK_LIBRARIES,
#     transitively) as configured and fails if any target in it is defined under host_sim/
#     or board/. A canary library that does link host_sim proves the check can fail.
# (c) The same test fails if a firmware or hal source includes a host_sim/ or board/ header.

add_executable(firmware_link_check link_check_main.cpp)
target_link_libraries(firmware_link_check PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,cpt::firmware>")
cpt_host_rules(firmware_link_check)
add_test(NAME firmware_links_alone COMMAND firmware_link_check)

# Writes "<target>|<source dir>" for every target in the link closure of `root` to `out`.
function(cpt_write_link_closure root out)
  set(pending ${root})
  set(seen "")
  set(lines "")
  while(pending)
    list(POP_FRONT pending t)
    if(NOT TARGET ${t})
      continue()  # a plain library name or flag (pthread, m, ...)
    endif()
    get_target_property(aliased ${t} ALIASED_TARGET)
    if(aliased)
      set(t ${aliased})
    endif()
    if(t IN_LIST seen)
      continue()
    endif()
    list(APPEND seen ${t})
    get_target_property(dir ${t} SOURCE_DIR)
    get_target_property(imported ${t} IMPORTED)
    if(imported)
      set(dir "<imported>")
    endif()
    string(APPEND lines "${t}|${dir}\n")
    foreach(prop LINK_LIBRARIES INTERFACE_LINK_LIBRARIES)
      get_target_property(deps ${t} ${prop})
      if(deps)
        foreach(d IN LISTS deps)
          # Strip simple generator expressions such as $<LINK_ONLY:x>.
          string(REGEX REPLACE "^\\$<[A-Z_]+:(.*)>$" "\\1" d "${d}")
          list(APPEND pending ${d})
        endforeach()
      endif()
    endforeach()
  endwhile()
  file(WRITE ${out} "${lines}")
endfunction()

cpt_write_link_closure(cpt_firmware ${CMAKE_CURRENT_BINARY_DIR}/firmware_closure.txt)
add_test(NAME firmware_link_interface_has_no_host_sim
  COMMAND ${CMAKE_COMMAND}
    -DCLOSURE=${CMAKE_CURRENT_BINARY_DIR}/firmware_closure.txt
    -DROOT=${PROJECT_SOURCE_DIR}
    -DSCAN_SOURCES=ON
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_link_closure.cmake)

# The canary: a library that links host_sim's core must be caught.
if(TARGET cpt_sim_core)
  add_library(link_check_canary STATIC canary.cpp)
  target_link_libraries(link_check_canary PUBLIC cpt::firmware cpt::sim_core)
  cpt_write_link_closure(link_check_canary ${CMAKE_CURRENT_BINARY_DIR}/canary_closure.txt)
  add_test(NAME firmware_link_check_catches_a_host_sim_dependency
    COMMAND ${CMAKE_COMMAND}
      -DCLOSURE=${CMAKE_CURRENT_BINARY_DIR}/canary_closure.txt
      -DROOT=${PROJECT_SOURCE_DIR}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/check_link_closure.cmake)
  set_tests_properties(firmware_link_check_catches_a_host_sim_dependency PROPERTIES WILL_FAIL TRUE)
endif()
