# Fails when LIBRARY references (as undefined symbols) any allocation or exception machinery.
# Usage: cmake -DNM=nm -DLIBRARY=libx.a -P check_no_heap_symbols.cmake
execute_process(COMMAND ${NM} --undefined-only --demangle ${LIBRARY}
  OUTPUT_VARIABLE undefined RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "nm failed on ${LIBRARY}")
endif()

set(forbidden
  "[ \t]malloc$" "[ \t]calloc$" "[ \t]realloc$" "[ \t]free$" "[ \t]aligned_alloc$"
  "[ \t]posix_memalign$" "[ \t]memalign$"
  "operator new" "operator delete"
  "__cxa_allocate_exception" "__cxa_throw" "__cxa_begin_catch" "__cxa_rethrow"
  "std::__throw_")
string(REPLACE "\n" ";" lines "${undefined}")
set(hits "")
foreach(line IN LISTS lines)
  foreach(pattern IN LISTS forbidden)
    if(line MATCHES "${pattern}")
      list(APPEND hits "${line}")
    endif()
  endforeach()
endforeach()
if(hits)
  list(REMOVE_DUPLICATES hits)
  string(REPLACE ";" "\n  " pretty "${hits}")
  message(FATAL_ERROR "${LIBRARY} references forbidden symbols:\n  ${pretty}")
endif()
message(STATUS "${LIBRARY}: no allocation or exception symbol referenced")
