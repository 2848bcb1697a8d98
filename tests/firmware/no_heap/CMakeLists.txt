# (a) The firmware static library must not reference any allocation or exception symbol.
add_test(NAME firmware_references_no_heap_or_exception_symbols
  COMMAND ${CMAKE_COMMAND}
    -DNM=${CMAKE_NM}
    -DLIBRARY=$<TARGET_FILE:cpt_firmware>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_heap_symbols.cmake)

# The checker must itself catch a violation: a library that calls operator new and throws.
add_library(no_heap_canary STATIC canary_allocates.cpp)
add_test(NAME no_heap_symbol_check_catches_a_violation
  COMMAND ${CMAKE_COMMAND}
    -DNM=${CMAKE_NM}
    -DLIBRARY=$<TARGET_FILE:no_heap_canary>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_heap_symbols.cmake)
set_tests_properties(no_heap_symbol_check_catches_a_violation PROPERTIES WILL_FAIL TRUE)

# (b) Zero allocations while the scheduler and SIZ_F run 100,000 ticks on a full queue.
# Sanitizers replace malloc themselves, so the counting allocator is built without them.
if(NOT CPT_SANITIZE)
  cpt_add_test(no_allocation_test SOURCES no_allocation_test.cpp counting_allocator.cpp
    LIBS cpt::firmware)
endif()
