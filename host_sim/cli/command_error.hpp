#pragma once
// What a cpt-sim subcommand throws for bad input: main() prints the message to stderr and
// exits with status 2, and nothing reaches stdout.
#include <stdexcept>
#include <string>

namespace cpt::sim {

struct CommandError : std::runtime_error {
  explicit CommandError(const std::string& message) : std::runtime_error(message) {}
};

constexpr int kExitBadInput = 2;

}  // namespace cpt::sim
