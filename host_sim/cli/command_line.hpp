#pragma once
// How a cpt-sim command line ends: the subcommands are parsed and run, and whatever they throw
// becomes one line on stderr ("PROGRAM: error: ...") and an exit status that scripts can act
// on:
//   0    done;
//   2    bad input, nothing written to stdout: a usage error, a file that cannot be read or
//        opened for writing, a value out of range (CommandError, ScenarioError, a parameter
//        struct's std::invalid_argument, a campaign run refused as bad input);
//   1    the result is printed but an output could not be written at the end (OutputError),
//        the standard output itself could not be written (a full disk behind `> FILE`), or
//        an internal error ("PROGRAM: internal error: ...");
//   130  interrupted, after the partial result (CommandInterrupted).
// cpt-sim's main() and the test driver that stands in for it both end here.
#include <string>

namespace CLI {
class App;
}

namespace cpt::sim {

int run_command_line(CLI::App& app, int argc, char** argv, const std::string& program);

}  // namespace cpt::sim
