#pragma once
// Runs cpt-sim as a user would, capturing its exit status, stdout and stderr.
#include <functional>
#include <string>
#include <vector>

namespace cpt::test {

struct CommandResult {
  int status = -1;       // the exit status; -1 when a signal ended it
  int killed_by = 0;     // that signal, else 0
  std::string out;
  std::string err;
};

// args are passed to the shell single-quoted.
CommandResult run_cpt_sim(const std::vector<std::string>& args);
// The same, run from directory `dir` (for relative paths among the args).
CommandResult run_cpt_sim_in(const std::string& dir, const std::vector<std::string>& args);
// The same, with stdout sent to `stdout_path` instead (/dev/full: a full disk behind
// `> result.json`); `out` is then "".
CommandResult run_cpt_sim_with_stdout(const std::string& stdout_path,
                                      const std::vector<std::string>& args);

// Runs cpt-sim, waits until its stderr shows `cue` (so it is under way), then sends it one
// SIGINT, as Ctrl-C would, and waits for it to end. If it ends before the cue, no signal.
CommandResult run_cpt_sim_interrupted(const std::vector<std::string>& args,
                                      const std::string& cue);

// Runs cpt-sim, waits until `ready()` holds (polled every 20 ms), then sends it `signal` and
// waits for it to end. If it ends before, no signal. Its stdout goes to `stdout_path` when
// one is given (`out` is then "").
CommandResult run_cpt_sim_signalled(const std::vector<std::string>& args, int signal,
                                    const std::function<bool()>& ready,
                                    const std::string& stdout_path = "");

// The test's temporary directory, where write_temp_file() writes.
std::string temp_dir_path();

// The whole content of a file ("" when it cannot be read: the caller's checks then fail).
std::string read_text_file(const std::string& path);

// Writes `text` to a fresh file in the test's temporary directory and returns its path.
std::string write_temp_file(const std::string& name, const std::string& text);

}  // namespace cpt::test
