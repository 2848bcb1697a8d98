#pragma once
// Counts every call into the C and C++ allocators made by this test executable.
#include <cstddef>

namespace cpt::test {
std::size_t allocation_count();
}
