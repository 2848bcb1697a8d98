#pragma once
// Event counters of the sensing layer saturate instead of wrapping: at 100 Hz a 32-bit count
// lasts 497 days, and saturating keeps "very many" from ever reading as "few".
#include <cstdint>
#include <limits>

namespace cpt::sensing {

constexpr void saturating_increment(std::uint32_t& counter) {
  if (counter < std::numeric_limits<std::uint32_t>::max()) ++counter;
}

}  // namespace cpt::sensing
