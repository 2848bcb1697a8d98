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

// What a subcommand throws when an output it had opened could not be written at the end (a
// full disk, a quota, a device error), once it has printed its result: the input was fine,
// so main() exits with kExitOutputFailed, not kExitBadInput, after the message.
struct OutputError : std::runtime_error {
  explicit OutputError(const std::string& message) : std::runtime_error(message) {}
};

constexpr int kExitOutputFailed = 1;

// What a subcommand throws when Ctrl-C cut it short, once it has written what it writes for
// the part that was done (a campaign's summary of the completed runs, tune's best so far):
// main() exits with kExitInterrupted, so that scripts can tell a partial result from a whole
// one, and prints nothing more.
struct CommandInterrupted : std::runtime_error {
  CommandInterrupted() : std::runtime_error("interrupted") {}
};

constexpr int kExitInterrupted = 130;  // 128 + SIGINT, the shells' convention

}  // namespace cpt::sim
