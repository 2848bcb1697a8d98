// The file arguments of cpt-sim's mission commands (run, campaign, tune), as a user meets
// them: a file that cannot be what the option asks for is refused with status 2, nothing on
// stdout and one line "cpt-sim: error: ..." that names the file or the option, before
// anything is flown or written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "run_command.hpp"

namespace {

using cpt::test::CommandResult;
using cpt::test::run_cpt_sim;
using cpt::test::temp_dir_path;

std::vector<std::string> with(std::vector<std::string> command,
                              const std::vector<std::string>& extra) {
  command.insert(command.end(), extra.begin(), extra.end());
  return command;
}

// Each mission command with the fewest arguments that fly as little as possible (tune but
// for its required --out).
const std::vector<std::string> kTuneWithoutOut = {"tune", "--param", "siz.eps_f_m", "--runs", "1",
                                                  "--max-evals", "1", "--validate-runs", "0"};
const std::vector<std::vector<std::string>> kCommands = {
    {"run"},
    {"campaign", "--runs", "1", "--progress", "none"},
    with(kTuneWithoutOut, {"--out", temp_dir_path() + "/never_written.json"}),
};

void expect_refused(const CommandResult& r, const std::string& message, const std::string& what) {
  EXPECT_EQ(r.status, 2) << what << "\n" << r.err;
  EXPECT_TRUE(r.out.empty()) << what << "\n" << r.out;
  EXPECT_EQ(r.err, "cpt-sim: error: " + message + "\n") << what;
}

TEST(FileArguments, ADirectoryGivenAsScenarioOrParamsIsNamedAsOne) {
  const std::string dir = temp_dir_path() + "/dir.json";
  std::filesystem::create_directories(dir);
  for (const auto& command : kCommands) {
    for (const char* option : {"--scenario", "--params"}) {
      expect_refused(run_cpt_sim(with(command, {option, dir})), dir + ": is a directory",
                     command[0] + " " + option);
    }
  }
}

// An empty name is not "no file": `--scenario "$SCENARIO"` with the variable unset must not
// fly the built-in scenario, nor `--csv "$CSV"` quietly write nothing.
TEST(FileArguments, AnEmptyFileNameIsRefusedNamingTheOption) {
  const std::vector<std::vector<std::string>> options = {
      {"--scenario", "--params", "--svg", "--csv"},
      {"--scenario", "--params", "--csv", "--json"},
      {"--scenario", "--params", "--out", "--trace"},
  };
  for (std::size_t c = 0; c < kCommands.size(); ++c) {
    for (const std::string& option : options[c]) {
      const auto& command = option == "--out" ? kTuneWithoutOut : kCommands[c];
      expect_refused(run_cpt_sim(with(command, {option, ""})), option + ": empty file name",
                     command[0] + " " + option);
    }
  }
}

// An output naming an input, however spelt, would overwrite it (a campaign's summary in place
// of its scenario): refused like two outputs naming one file, and the input is kept.
TEST(FileArguments, AnOutputNamingAnInputIsRefusedAndTheInputKept) {
  const std::string dir = temp_dir_path() + "/clash";
  std::filesystem::create_directories(dir);
  const std::string input = dir + "/input.json";
  std::ofstream(input) << "{}\n";
  std::filesystem::remove(dir + "/link.json");
  std::filesystem::create_symlink("input.json", dir + "/link.json");
  const std::vector<std::vector<std::string>> outputs = {
      {"--svg", "--csv"}, {"--csv", "--json"}, {"--out", "--trace"}};
  for (std::size_t c = 0; c < kCommands.size(); ++c) {
    for (const std::string& output : outputs[c]) {
      for (const char* in : {"--scenario", "--params"}) {
        for (const std::string& spelt : {input, dir + "/./input.json", dir + "/link.json"}) {
          const auto& command = output == "--out" ? kTuneWithoutOut : kCommands[c];
          expect_refused(run_cpt_sim(with(command, {in, input, output, spelt})),
                         output + " and " + in + " name the same file",
                         command[0] + " " + in + " " + output + " " + spelt);
        }
      }
    }
  }
  EXPECT_EQ(cpt::test::read_text_file(input), "{}\n");
}

// Two outputs, one through a symbolic link to a file not yet there (the file that writing
// through the link creates): the same file, refused, and nothing written.
TEST(FileArguments, TwoOutputsOneThroughADanglingLinkToTheOtherAreRefused) {
  const std::string dir = temp_dir_path() + "/dangling";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::filesystem::create_symlink("later.json", dir + "/link.json");
  const std::vector<std::vector<std::string>> pairs = {
      {"run", "--svg", dir + "/later.json", "--csv", dir + "/link.json"},
      {"campaign", "--runs", "1", "--progress", "none", "--csv", dir + "/link.json", "--json",
       dir + "/later.json"},
      with(kTuneWithoutOut, {"--out", dir + "/later.json", "--trace", dir + "/link.json"})};
  const std::vector<std::string> messages = {"--svg and --csv", "--csv and --json",
                                             "--out and --trace"};
  for (std::size_t c = 0; c < pairs.size(); ++c) {
    expect_refused(run_cpt_sim(pairs[c]), messages[c] + " name the same file", pairs[c][0]);
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/later.json"));
  EXPECT_TRUE(std::filesystem::is_symlink(dir + "/link.json"));
}

}  // namespace
