// `cpt-sim campaign` as a user meets it, through the test driver (the real subcommand over
// the synthetic mission, which is fast and can fail or interrupt on cue). cpt-sim's own
// campaign, over real missions, is in tests/host_sim/cli (its file arguments, and under MPI).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "../cli/run_command.hpp"

namespace {

using cpt::test::read_text_file;
using cpt::test::run_cpt_sim;
using cpt::test::run_cpt_sim_in;
using cpt::test::write_temp_file;

std::vector<std::string> campaign(std::vector<std::string> extra) {
  std::vector<std::string> args = {"campaign", "--progress", "none"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

void expect_rejected(const cpt::test::CommandResult& r, const std::string& must_mention) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find(must_mention), std::string::npos) << r.err;
}

TEST(CampaignCli, JsonOnStdoutIsTheSameForEveryJobCount) {
  const auto one = run_cpt_sim(campaign({"--runs", "40", "--seed", "17", "--jobs", "1", "--json", "-"}));
  ASSERT_EQ(one.status, 0) << one.err;
  const auto j = nlohmann::json::parse(one.out);
  EXPECT_EQ(j["seed"], 17);
  EXPECT_EQ(j["runs"], 40);
  EXPECT_EQ(j["requested"], 40);
  EXPECT_EQ(j["interrupted"], false);
  EXPECT_EQ(j["success_ci95"].size(), 2u);
  EXPECT_NE(one.err.find("success"), std::string::npos);  // the text summary went to stderr
  for (const char* jobs : {"2", "4"}) {
    const auto r = run_cpt_sim(campaign({"--runs", "40", "--seed", "17", "--jobs", jobs, "--json", "-",
                                         "--scenario", write_temp_file("sleepy.json", R"({"max_sleep_us": 300})")}));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, one.out) << "jobs " << jobs;
  }
}

TEST(CampaignCli, TextOnStdoutAndFilesOnRequest) {
  const std::string csv = write_temp_file("runs.csv", "");
  const std::string json = write_temp_file("summary.json", "");
  const auto r = run_cpt_sim(campaign({"--runs", "25", "--csv", csv, "--json", json}));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("campaign seed 1\n", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("runs              25\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("95 % Wilson CI"), std::string::npos);
  const std::string rows = read_text_file(csv);
  EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), 26);
  EXPECT_EQ(rows.rfind("index,seed,outcome,", 0), 0u);
  EXPECT_EQ(nlohmann::json::parse(read_text_file(json))["runs"], 25);
}

TEST(CampaignCli, ProgressLinesWhenStderrIsNotATerminal) {
  const auto r = run_cpt_sim({"campaign", "--runs", "20", "--jobs", "2", "--seed", "3"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("campaign: seed 3, 20 runs, 2 threads, single process\n"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("campaign: 20/20 runs (100.0 %)"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos);
  const auto none = run_cpt_sim(campaign({"--runs", "20"}));
  EXPECT_TRUE(none.err.empty()) << none.err;
  const auto one = run_cpt_sim({"campaign", "--runs", "1", "--jobs", "1", "--seed", "3"});
  EXPECT_NE(one.err.find("campaign: seed 3, 1 run, 1 thread, single process\n"), std::string::npos)
      << one.err;
}

// 130 = 128 + SIGINT, as a shell reports a command that Ctrl-C ended: the summary is partial.
TEST(CampaignCli, SigintSummarisesTheCompletedRunsAndExitsWith130) {
  const std::string scenario = write_temp_file("sigint.json", R"({"sigint_at": 3})");
  const std::string csv = write_temp_file("sigint_runs.csv", "");
  const auto r = run_cpt_sim(campaign({"--runs", "30", "--jobs", "1", "--scenario", scenario,
                                       "--json", "-", "--csv", csv}));
  EXPECT_EQ(r.status, 130) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["interrupted"], true);
  EXPECT_EQ(j["runs"], 4);
  EXPECT_EQ(j["requested"], 30);
  EXPECT_NE(r.err.find("cpt-sim: interrupted: finishing the runs in flight, then summarising "
                       "the completed runs"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("INTERRUPTED: 4 of 30 runs completed"), std::string::npos) << r.err;
  const std::string rows = read_text_file(csv);
  EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), 5) << rows;  // the header and 4 runs
}

// SIGUSR1 is the same request: mpirun forwards it to the ranks, where Ctrl-C would end them.
TEST(CampaignCli, Sigusr1SummarisesTheCompletedRunsAsCtrlCDoes) {
  const std::string scenario = write_temp_file("usr1.json", R"({"usr1_at": 5})");
  const auto r = run_cpt_sim(campaign({"--runs", "30", "--jobs", "1", "--scenario", scenario,
                                       "--json", "-"}));
  EXPECT_EQ(r.status, 130) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["interrupted"], true);
  EXPECT_EQ(j["runs"], 6);
  EXPECT_NE(r.err.find("INTERRUPTED: 6 of 30 runs completed"), std::string::npos) << r.err;
}

// The files at --csv and --json take the new campaign's only with its summary: one that ends
// without one (a mission's error, a second Ctrl-C) leaves an earlier campaign's as they were.
TEST(CampaignCli, ACampaignEndedBeforeItsSummaryLeavesTheEarlierFilesAsTheyWere) {
  for (const std::string end : {R"({"throw_at": 5})", R"({"sigint_twice_at": 5})"}) {
    const std::string csv = write_temp_file("earlier_runs.csv", "index\n0\n");
    const std::string json = write_temp_file("earlier_summary.json", "{\"runs\": 1}\n");
    const std::string scenario = write_temp_file("ended.json", end);
    const auto r = run_cpt_sim(campaign({"--runs", "10", "--jobs", "1", "--scenario", scenario,
                                         "--csv", csv, "--json", json}));
    EXPECT_NE(r.status, 0) << end;
    EXPECT_TRUE(r.out.empty()) << end << ": summarised\n" << r.out;
    EXPECT_EQ(read_text_file(csv), "index\n0\n") << end;
    EXPECT_EQ(read_text_file(json), "{\"runs\": 1}\n") << end;
  }
}

// A file that cannot be written when the campaign ends (here /dev/full, where every write
// fails) costs the files, not the campaign: the summary is printed first, neither file is
// replaced (so a CSV and a JSON at those paths always come from one campaign), and the status
// is 1, not bad input's 2.
TEST(CampaignCli, AFileThatCannotBeWrittenAtTheEndCostsTheFilesNotTheSummary) {
  const std::string json = write_temp_file("kept_summary.json", "{\"runs\": 1}\n");
  const auto r = run_cpt_sim(campaign({"--runs", "4", "--csv", "/dev/full", "--json", json}));
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(r.out.rfind("campaign seed 1\n", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("runs              4\n"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find(": error: writing '/dev/full' failed (the summary above is the "
                       "campaign's; no file was replaced)"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(read_text_file(json), "{\"runs\": 1}\n");

  const std::string csv = write_temp_file("kept_runs.csv", "index\n0\n");
  const auto j = run_cpt_sim(campaign({"--runs", "4", "--csv", csv, "--json", "/dev/full"}));
  EXPECT_EQ(j.status, 1) << j.err;
  EXPECT_EQ(j.out.rfind("campaign seed 1\n", 0), 0u) << j.out;
  EXPECT_EQ(read_text_file(csv), "index\n0\n");
}

TEST(CampaignCli, AFailingMissionNamesItsRunAndSeed) {
  const std::string scenario = write_temp_file("throw.json", R"({"throw_at": 5})");
  const auto r = run_cpt_sim(campaign({"--runs", "10", "--scenario", scenario}));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("run 5 (seed "), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(CampaignCli, BadArgumentsAreRejected) {
  expect_rejected(run_cpt_sim({"campaign"}), "--runs");
  expect_rejected(run_cpt_sim(campaign({"--runs", "0"})), "--runs");
  expect_rejected(run_cpt_sim(campaign({"--runs", "-3"})), "--runs");
  expect_rejected(run_cpt_sim(campaign({"--runs", "many"})), "--runs");
  // CLI11 alone reads integers in base 0: 010 would be 8 runs, 0x10 16.
  for (const char* bent : {"010", "0x10", "+5", "0b11"}) {
    expect_rejected(run_cpt_sim(campaign({"--runs", bent})),
                    "--runs: '" + std::string(bent) + "' is not a plain decimal integer");
  }
  expect_rejected(run_cpt_sim(campaign({"--runs", "5", "--jobs", "02"})),
                  "--jobs: '02' is not a plain decimal integer");
  // Every run's result is held for the summary: the limit is what a machine can hold.
  expect_rejected(run_cpt_sim(campaign({"--runs", "1000001"})),
                  "--runs must be in [1, 1000000]: every run's result is kept in memory");
  expect_rejected(run_cpt_sim(campaign({"--runs", "5", "--jobs", "-1"})), "--jobs");
  expect_rejected(run_cpt_sim(campaign({"--runs", "5", "--jobs", "100000"})), "--jobs");
  expect_rejected(run_cpt_sim(campaign({"--runs", "5", "--seed", "abc"})), "--seed");
  expect_rejected(run_cpt_sim(campaign({"--runs", "5", "--seed", "-1"})), "--seed");
  expect_rejected(run_cpt_sim(campaign({"--runs", "5", "--seed", "18446744073709551616"})), "--seed");
  expect_rejected(run_cpt_sim({"campaign", "--runs", "5", "--progress", "fancy"}), "--progress");
  expect_rejected(run_cpt_sim(campaign({"--runs", "5", "--csv", "/nonexistent/dir/runs.csv"})),
                  "/nonexistent/dir/runs.csv");
  expect_rejected(run_cpt_sim(campaign({"--runs", "5", "--json", "/nonexistent/dir/s.json"})),
                  "/nonexistent/dir/s.json");
  expect_rejected(run_cpt_sim(campaign({"--runs", "5", "--csv", "same", "--json", "same"})), "same file");
  // Only --json - is stdout; --csv - was a file named "-" (and with --json - "the same file").
  for (const char* json : {"-", "s.json"}) {
    expect_rejected(run_cpt_sim(campaign({"--runs", "5", "--csv", "-", "--json", json})),
                    "--csv: '-' is not stdout here");
  }
  expect_rejected(run_cpt_sim(campaign({"--runs", "5", "--scenario", "/nonexistent/scenario.json"})),
                  "/nonexistent/scenario.json");
  expect_rejected(run_cpt_sim(campaign({"--runs", "5", "--params", "/nonexistent/params.json"})),
                  "/nonexistent/params.json");
  expect_rejected(run_cpt_sim(campaign({"--runs", "5", "--bogus"})), "--bogus");
}

TEST(CampaignCli, CsvAndJsonSpellingOneFileAreRefused) {
  const std::string dir = cpt::test::temp_dir_path();
  const auto with_json = [&](const std::string& json) {
    return run_cpt_sim_in(dir, campaign({"--runs", "2", "--csv", "one.csv", "--json", json}));
  };
  std::filesystem::create_directories(dir + "/d");
  std::filesystem::remove(dir + "/one.csv");
  const std::vector<std::string> spellings = {"./one.csv", "d/../one.csv", dir + "/one.csv"};
  for (const std::string& json : spellings) {  // the file does not exist yet
    expect_rejected(with_json(json), "--csv and --json name the same file");
  }
  std::ofstream(dir + "/one.csv") << "kept\n";
  std::filesystem::remove(dir + "/link.csv");
  std::filesystem::create_symlink("one.csv", dir + "/link.csv");
  for (const std::string& json : {spellings[0], spellings[1], std::string("link.csv")}) {
    expect_rejected(with_json(json), "--csv and --json name the same file");
  }
  EXPECT_EQ(read_text_file(dir + "/one.csv"), "kept\n");
  // Two files in one directory are two files.
  const auto r = with_json("./two.json");
  EXPECT_EQ(r.status, 0) << r.err;
}

TEST(CampaignCli, TheLargestSeedIsAccepted) {
  const auto r = run_cpt_sim(campaign({"--runs", "3", "--seed", "18446744073709551615", "--json", "-"}));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["seed"].get<std::uint64_t>(), 18446744073709551615ull);
}

TEST(CampaignCli, HelpDocumentsEveryOption) {
  const auto r = run_cpt_sim({"campaign", "--help"});
  EXPECT_EQ(r.status, 0);
  for (const char* word : {"--runs", "--jobs", "--seed", "--scenario", "--params", "--csv", "--json",
                           "--progress", "Wilson", "mpirun", "Ctrl-C", "status 130",
                           "SIGUSR1 to mpirun"}) {
    EXPECT_NE(r.out.find(word), std::string::npos) << word;
  }
}

}  // namespace
