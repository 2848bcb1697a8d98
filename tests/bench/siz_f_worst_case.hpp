#pragma once
// LCDP sets for measuring SIZ_F.
#include <cstddef>

#include "firmware/siz/siz_f.hpp"

namespace cpt::bench {

constexpr std::size_t kCapacity = 128;
using Queue = siz::LcdpQueue<kCapacity>;

// The worst case: n LCDPs strung 100 m apart along the flow, eps_F = 5 m, N_min = 1, so every
// round drops exactly one LCDP and SIZ_F runs n rounds before it declares the last one.
void fill_worst_case(Queue& queue, std::size_t n);
siz::SizParams worst_case_params();

// A mission-like set: a third spread down the plume, the rest clustered near the source.
void fill_typical(Queue& queue, std::size_t n);
siz::SizParams typical_params();

}  // namespace cpt::bench
