#pragma once
// What a fuzz target does when an invariant fails: names it on stderr and aborts, which
// libFuzzer reports as a crash (saving the input) and the replay runner as a failed test.
#include <cstdio>
#include <cstdlib>

#define CPT_FUZZ_CHECK(condition, what)                                            \
  do {                                                                             \
    if (!(condition)) {                                                            \
      std::fprintf(stderr, "fuzz invariant broken: %s (%s:%d)\n", what, __FILE__, \
                   __LINE__);                                                      \
      std::abort();                                                                \
    }                                                                              \
  } while (false)
