// Deliberately breaks the core's rules, so that the symbol check is seen to fail on it.
#include <stdexcept>

int* canary_allocates(int n) {
  if (n < 0) throw std::invalid_argument("negative");
  return new int[static_cast<unsigned>(n)];
}
