#include "host_sim/cli/command_line.hpp"

#include <cstdio>
#include <exception>
#include <iostream>
#include <stdexcept>

#include <CLI/CLI.hpp>

#include "host_sim/campaign/campaign_runner.hpp"
#include "host_sim/cli/command_error.hpp"
#include "host_sim/scenario/json_reader.hpp"

namespace cpt::sim {
namespace {

// The result of run, siz, vehicle-check and plume is (also) their standard output: one that
// could not be written (a full disk behind `> result.json`) is an output not written, not a
// success. (A closed pipe ends the process with SIGPIPE before this.) Both streams are
// flushed: vehicle-check prints with printf.
bool standard_output_written() {
  std::cout.flush();
  const bool cout_ok = static_cast<bool>(std::cout);
  const bool stdio_ok = std::fflush(stdout) == 0 && std::ferror(stdout) == 0;
  return cout_ok && stdio_ok;
}

int dispatch(CLI::App& app, int argc, char** argv, const std::string& program) {
  const auto error = [&](const std::exception& e, const char* kind, int status) {
    std::cerr << program << ": " << kind << e.what() << '\n';
    return status;
  };
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help and friends
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    (void)app.exit(e);  // prints the reason and a pointer to --help on stderr
    return kExitBadInput;
  } catch (const CommandInterrupted&) {  // the partial result is out
    return kExitInterrupted;
  } catch (const OutputError& e) {  // the result is out; a file is not
    return error(e, "error: ", kExitOutputFailed);
  } catch (const CommandError& e) {
    return error(e, "error: ", kExitBadInput);
  } catch (const ScenarioError& e) {  // a scenario or params file
    return error(e, "error: ", kExitBadInput);
  } catch (const std::invalid_argument& e) {  // a parameter struct's validate()
    return error(e, "error: ", kExitBadInput);
  } catch (const campaign::MissionError& e) {  // a campaign's run
    return e.bad_input() ? error(e, "error: ", kExitBadInput) : error(e, "internal error: ", 1);
  } catch (const std::exception& e) {
    return error(e, "internal error: ", 1);
  }
  return 0;
}

}  // namespace

int run_command_line(CLI::App& app, int argc, char** argv, const std::string& program) {
  const int status = dispatch(app, argc, argv, program);
  // Done or interrupted, the result is on stdout: one not written is an output not written
  // (1), which README's statuses put before an interruption's 130.
  if ((status != 0 && status != kExitInterrupted) || standard_output_written()) return status;
  std::cerr << program << ": error: writing the standard output failed\n";
  return kExitOutputFailed;
}

}  // namespace cpt::sim
