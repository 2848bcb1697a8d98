if(TARGET cpt::board_linux_can)
  cpt_add_test(board_linux_can_test
    SOURCES linux_can/file_parameter_store_test.cpp
    LIBS cpt::board_linux_can cpt::firmware)
  # The tuned example is read from the source tree (qemu-user sees the host's files).
  target_compile_definitions(board_linux_can_test PRIVATE CPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(CPT_SANITIZE)
    # UBSan's vptr check looks up the typeinfo of FileParameterStore, which its library,
    # built without RTTI like the core, does not have. Every other check stays on.
    target_compile_options(board_linux_can_test PRIVATE -fno-sanitize=vptr)
  endif()
endif()

# A board's HAL runs on the target next to the core and obeys the same rule: no allocation
# and no exception machinery (the OS calls it makes do not allocate either).
if(TARGET cpt_board_linux_can)
  add_test(NAME board_linux_can_references_no_heap_or_exception_symbols
    COMMAND ${CMAKE_COMMAND}
      -DNM=${CMAKE_NM}
      -DLIBRARY=$<TARGET_FILE:cpt_board_linux_can>
      -P ${PROJECT_SOURCE_DIR}/tests/firmware/no_heap/check_no_heap_symbols.cmake)
endif()
