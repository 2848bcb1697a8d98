// How a cpt-sim command ends when its standard output, which is its result, cannot be
// written: a script that runs `cpt-sim run --json > result.json` on a full disk must not be
// told that it succeeded.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "run_command.hpp"

namespace {

using cpt::test::run_cpt_sim;
using cpt::test::run_cpt_sim_with_stdout;

const std::string kExamples = CPT_EXAMPLES_DIR;

// Commands whose result is what they print, each as cheap as it gets.
const std::vector<std::vector<std::string>> kPrintingCommands = {
    {"siz", "--eps-f", "25", "--n-min", "5", "--n-ini", "6", kExamples + "/lcdps_paper.csv"},
    {"params-blob", "--check", kExamples + "/../tests/fuzz/corpus/tuned.blob"},
    {"plume", "--seconds", "1"},
    {"siz", "--help"},
};

TEST(StandardOutput, ACommandWhoseOutputCannotBeWrittenFailsWithStatus1) {
  for (const auto& args : kPrintingCommands) {
    const std::string what = args[0] + " " + args[1];
    ASSERT_EQ(run_cpt_sim(args).status, 0) << what;  // it works when the output has room
    const auto r = run_cpt_sim_with_stdout("/dev/full", args);
    EXPECT_EQ(r.status, 1) << what << "\n" << r.err;
    EXPECT_NE(r.err.find("cpt-sim: error: writing the standard output failed\n"), std::string::npos)
        << what << "\n" << r.err;
  }
}

// Interrupted, a command's partial result is on stdout too: one that could not be written
// is an output not written, whose status 1 comes before the interruption's 130.
TEST(StandardOutput, AnInterruptedCommandWhoseOutputCannotBeWrittenFailsWithStatus1) {
  const std::string err = cpt::test::temp_dir_path() + "/stderr.txt";
  const auto r = cpt::test::run_cpt_sim_signalled(
      {"campaign", "--runs", "500", "--jobs", "1", "--progress", "lines"}, SIGINT,
      [&] { return cpt::test::read_text_file(err).find("campaign: seed") != std::string::npos; },
      "/dev/full");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("interrupted"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("cpt-sim: error: writing the standard output failed\n"), std::string::npos)
      << r.err;
}

// `--csv /dev/stdout` with stdout redirected to a file: the file holds what the command
// prints and then the CSV (it is not replaced by the CSV alone, nor staged beside).
TEST(StandardOutput, AnOutputToDevStdoutFollowsWhatTheCommandPrints) {
  const auto r = run_cpt_sim({"plume", "--seconds", "0.05", "--csv", "/dev/stdout"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("plume: large meander, seed 1, t = 0.05 s", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("\nt_s\n0.01\n0.02\n0.03\n0.04\n0.05\n"), std::string::npos) << r.out;
}

// Two outputs to /dev/null keep nothing, so they destroy nothing: not "the same file".
TEST(StandardOutput, TwoOutputsToDevNullAreAllowed) {
  const auto r = run_cpt_sim({"plume", "--seconds", "0.05", "--csv", "/dev/null", "--svg", "/dev/null"});
  EXPECT_EQ(r.status, 0) << r.err;
}

// A command killed while its outputs are staged (SIGTERM: a kill, mpirun ending its ranks)
// leaves no FILE.tmp.PID beside them, and the file already at the path as it was; it still
// dies of the signal, as a script expects.
TEST(Signals, ATerminatedCommandLeavesNoStagedFileBehind) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(cpt::test::temp_dir_path()) / "terminated";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path csv = dir / "long.csv";
  std::ofstream(csv) << "old\n";
  const auto staged_exists = [&] {
    for (const auto& e : fs::directory_iterator(dir)) {
      if (e.path().filename().string().rfind("long.csv.tmp.", 0) == 0) return true;
    }
    return false;
  };
  const auto r = cpt::test::run_cpt_sim_signalled(
      {"plume", "--seconds", "100000", "--csv", csv.string()}, SIGTERM, staged_exists);
  EXPECT_EQ(r.killed_by, SIGTERM) << r.status << "\n" << r.err;
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  EXPECT_EQ(names, std::vector<std::string>{"long.csv"});
  EXPECT_EQ(cpt::test::read_text_file(csv.string()), "old\n");
}

}  // namespace
