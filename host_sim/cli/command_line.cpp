#include "host_sim/cli/command_line.hpp"

#include <exception>
#include <iostream>
#include <stdexcept>

#include <CLI/CLI.hpp>

#include "host_sim/campaign/campaign_runner.hpp"
#include "host_sim/cli/command_error.hpp"
#include "host_sim/scenario/json_reader.hpp"

namespace cpt::sim {

int run_command_line(CLI::App& app, int argc, char** argv, const std::string& program) {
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

}  // namespace cpt::sim
