#pragma once
// The input and output checks that cpt-sim's long-running subcommands (campaign, tune) share,
// and `run` for its file names: every failure is a CommandError naming the option, raised
// before any mission is flown where it can be.
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <initializer_list>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "host_sim/campaign/cluster.hpp"

#include <CLI/CLI.hpp>

namespace cpt::sim {

// A CommandError "OPTION: empty file name" when any of `options` of `cmd` was given as "":
// an empty name is not "no file" (a script's unset "$VAR" would otherwise quietly fly the
// defaults, or write nothing).
void refuse_empty_file_names(const CLI::App& cmd, std::initializer_list<const char*> options);

// A CommandError "OPTION: '-' is not stdout here ..." when any of `options` of `cmd` was given
// as "-": only campaign's --json prints on stdout, and elsewhere a user who wrote "-" meant
// that, not a file named "-" (write "./-" for one).
void refuse_dash_file_names(const CLI::App& cmd, std::initializer_list<const char*> options);

// `text` as a finite number, all of it, in the plain decimal or exponent form a params file
// uses ("30", "-2.5", "1e-3"); nullopt for anything else: leading spaces, a sign '+', hex
// ("0x1e"), "inf", "nan", a value beyond a double's range either way (1e400, 1e-400),
// trailing text.
std::optional<double> parse_finite_number(std::string_view text);

// `text` as an unsigned 64-bit integer (all of it); otherwise a CommandError naming `option`.
std::uint64_t parse_u64(const std::string& text, const char* option);

// A check for an integer option: CLI11 reads integers in base 0, so "010" would be 8, "0x10"
// 16 and "+5" 5. This lets through only plain decimal ("0", "12", "-3": a sign for the
// option's own range check to refuse with its bounds) and refuses the rest as a usage error.
const CLI::Validator& plain_decimal();

// An option and the scenario or params-file key it sets ({"--eps-f", "siz.eps_f_m"}).
struct OptionKey {
  const char* option;
  const char* key;
};

// A file reader's error ("siz.n_min: must be <= siz.n_ini") in the options' names, for a
// command whose options are read as a file's keys, so that their ranges and rules are the
// file reader's and not a second copy.
std::string in_option_names(std::string message, std::span<const OptionKey> keys);

// An output file, opened (and so checked) before the command spends its time.
std::unique_ptr<std::ofstream> open_output(const std::string& path, const char* option);

// Whether two paths name the same file, however spelt ("x.csv", "./x.csv", "d/../x.csv", a
// symbolic link to it, even one to a file not there yet): equivalent() when both exist,
// otherwise their link targets' weakly canonical absolute forms compared.
bool same_file(const std::string& a, const std::string& b);

// A file option as given: its name, for messages, and its path ("" when not given).
struct FileOption {
  const char* option;
  std::string path;
};

// A CommandError "OUTPUT and OTHER name the same file" when `output` names the same file
// (same_file) as one of `others`, another output or an input: writing both outputs would leave
// only the second, and writing an input destroys it, perhaps before it is read. Options not
// given are skipped, and so is an output to /dev/null, which keeps nothing to lose.
void refuse_same_file(const FileOption& output, std::initializer_list<FileOption> others);

// Flushes `f` and checks that everything written to `path` got there; OutputError otherwise.
void finish_output(std::ofstream& f, const std::string& path);

// The worker threads this rank starts for its share of `runs` (split round robin across the
// ranks) with `jobs` per rank: never more than it has runs, so that the start line says what
// runs ("1 run, 1 thread", not the 2 threads asked for).
std::size_t threads_started(std::size_t jobs, std::size_t runs, const campaign::Cluster& cluster);

// This process's cluster (MPI ranks under mpirun, else one rank); a CommandError if MPI could
// not start.
campaign::Cluster& process_cluster_or_error();

}  // namespace cpt::sim
