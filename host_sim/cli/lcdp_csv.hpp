#pragma once
// Reading a list of LCDPs from CSV: a header line `x,y`, then one LCDP per line in detection
// order. Every defect throws a CommandError naming the file and the line.
#include <cstddef>
#include <string>
#include <vector>

#include "hal/vec2.hpp"

namespace cpt::sim {

// max_points: more data lines than this is an error (the firmware's queue capacity).
std::vector<hal::Vec2> read_lcdp_csv(const std::string& path, std::size_t max_points);

}  // namespace cpt::sim
