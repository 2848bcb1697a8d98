// `cpt-sim run` as a user meets it.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "run_command.hpp"

namespace {

using cpt::test::read_text_file;
using cpt::test::run_cpt_sim;
using cpt::test::write_temp_file;

TEST(RunCli, JsonHasEveryDocumentedKey) {
  const auto r = run_cpt_sim({"run", "--seed", "2", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"seed", "outcome", "source", "declared_by", "error_m",
                          "identification_time_s", "true_source", "lcdps", "distance_m",
                          "home_reached", "mission_time_s"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  const std::string outcome = j["outcome"];
  EXPECT_TRUE(outcome == "success" || outcome == "declared_wrong" || outcome == "over_time" ||
              outcome == "aborted");
  EXPECT_EQ(j["source"].is_null(), j["error_m"].is_null());
  EXPECT_EQ(j["source"].is_null(), j["declared_by"].is_null());
  if (!j["declared_by"].is_null()) {
    const std::string by = j["declared_by"];
    EXPECT_TRUE(by == "siz_f" || by == "near_source" || by == "deadline") << by;
  }
}

TEST(RunCli, WritesTheFigureAndTheTrace) {
  const std::string svg = write_temp_file("mission.svg", "");
  const std::string csv = write_temp_file("mission.csv", "");
  const auto r = run_cpt_sim({"run", "--seed", "1", "--svg", svg, "--csv", csv});
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream s(svg), c(csv);
  std::string first;
  std::getline(s, first);
  EXPECT_EQ(first.rfind("<svg", 0), 0u);
  std::getline(c, first);
  EXPECT_EQ(first.rfind("time_s,x_m,y_m", 0), 0u);
  EXPECT_NE(r.out.find("outcome:"), std::string::npos);
}

// The trace's last column is Find-Plume's passes through the suspected source still to fly:
// told the source with 100 passes, the first row of the search reads 100 and the count only
// falls until the search ends.
TEST(RunCli, TheTraceCountsThePassesThroughASuspectedSource) {
  const std::string scenario = write_temp_file(
      "suspect.json",
      R"({"firmware": {"find_plume": {"go_to_suspected_source": true,
          "suspected_source_m": [10, 0], "suspected_source_passes": 100}}})");
  const std::string csv = write_temp_file("suspect.csv", "");
  const auto r = run_cpt_sim({"run", "--seed", "1", "--scenario", scenario, "--csv", csv});
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream c(csv);
  std::string line;
  std::getline(c, line);
  ASSERT_EQ(line.substr(line.rfind(',') + 1), "suspected_source_passes_left");
  int first = -1, previous = 1000, nonzero_rows = 0;
  while (std::getline(c, line)) {
    const int left = std::stoi(line.substr(line.rfind(',') + 1));
    const bool find_plume = line.find(",find_plume,") != std::string::npos;
    if (!find_plume) {
      ASSERT_EQ(left, 0) << line;
    }
    if (left == 0) continue;
    if (first < 0) first = left;
    ASSERT_LE(left, previous) << line;  // one search: the count never goes back up
    previous = left;
    ++nonzero_rows;
  }
  EXPECT_EQ(first, 100);
  EXPECT_GT(nonzero_rows, 0);
}

TEST(RunCli, ABadScenarioIsAnErrorNamingTheKey) {
  const std::string file = write_temp_file("bad.json", R"({"firmware": {"siz": {"eps": 1}}})");
  const auto r = run_cpt_sim({"run", "--scenario", file});
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find("firmware.siz.eps: unknown key"), std::string::npos) << r.err;
  const std::string broken = write_temp_file("broken.json", "{");
  EXPECT_EQ(run_cpt_sim({"run", "--params", broken}).status, 2);
  EXPECT_EQ(run_cpt_sim({"run", "--scenario", "/nonexistent.json"}).status, 2);
}

// A scenario whose plume fills its filament capacity cannot be flown as given: `run` and
// `campaign` say so as an error of the input (status 2), naming the key to raise and, for a
// campaign, the run and its seed; neither prints a result.
TEST(RunCli, APlumeThatFillsItsFilamentCapacityIsAnErrorOfTheInput) {
  const std::string file = write_temp_file("full.json", R"({"plume": {"max_filaments": 50}})");
  const auto run = run_cpt_sim({"run", "--scenario", file});
  EXPECT_EQ(run.status, 2) << run.err;
  EXPECT_TRUE(run.out.empty()) << run.out;
  EXPECT_NE(run.err.find("cpt-sim: error: the plume dropped"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("raise plume.max_filaments"), std::string::npos) << run.err;
  const auto campaign = run_cpt_sim(
      {"campaign", "--runs", "2", "--jobs", "1", "--progress", "none", "--scenario", file});
  EXPECT_EQ(campaign.status, 2) << campaign.err;
  EXPECT_TRUE(campaign.out.empty()) << campaign.out;
  EXPECT_NE(campaign.err.find("cpt-sim: error: run 0 (seed "), std::string::npos) << campaign.err;
}

// An output that cannot be written at the end (here /dev/full, where every write fails) costs
// the file, not the run: the result is printed first, the error says so, and the status is 1,
// not bad input's 2.
TEST(RunCli, AnOutputThatCannotBeWrittenIsAnErrorAfterTheResult) {
  for (const char* option : {"--csv", "--svg"}) {
    const auto r = run_cpt_sim({"run", "--seed", "1", "--json", option, "/dev/full"});
    EXPECT_EQ(r.status, 1) << option << ": " << r.err;
    ASSERT_FALSE(r.out.empty()) << option;
    EXPECT_EQ(nlohmann::json::parse(r.out)["seed"], 1) << option;
    EXPECT_NE(r.err.find("cpt-sim: error: writing '/dev/full' failed (the result above is the "
                         "run's; no file was replaced)"),
              std::string::npos)
        << option << ": " << r.err;
  }
}

// The figure and the trace replace files at their paths only once complete: a mission that
// fails leaves what was there.
TEST(RunCli, AFailingMissionLeavesEarlierFilesAsTheyWere) {
  const std::string scenario = write_temp_file("full2.json", R"({"plume": {"max_filaments": 50}})");
  const std::string csv = write_temp_file("kept.csv", "an earlier trace\n");
  const std::string svg = write_temp_file("kept.svg", "an earlier figure\n");
  const auto r = run_cpt_sim({"run", "--scenario", scenario, "--csv", csv, "--svg", svg});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(read_text_file(csv), "an earlier trace\n");
  EXPECT_EQ(read_text_file(svg), "an earlier figure\n");
}

// "-" is not stdout for the figure or the trace, nor a file named "-" unless written ./-.
TEST(RunCli, ADashIsNotAFileName) {
  for (const char* option : {"--csv", "--svg"}) {
    const auto r = run_cpt_sim({"run", option, "-"});
    EXPECT_EQ(r.status, 2) << option;
    EXPECT_TRUE(r.out.empty()) << option << ": " << r.out;
    EXPECT_NE(r.err.find(std::string(option) + ": '-' is not stdout here"), std::string::npos)
        << r.err;
  }
}

// --seed is read as campaign's and tune's are: all of it, decimal, 0 .. 2^64 - 1. CLI11 alone
// turned -1 into 2^64 - 1, saturated 2^64 to it and read 0x10 as 16.
TEST(RunCli, TheSeedIsAnUnsigned64BitDecimalInteger) {
  for (const char* bad : {"-1", "18446744073709551616", "0x10", "+5", "5x", ""}) {
    const auto r = run_cpt_sim({"run", "--json", "--seed", bad});
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_TRUE(r.out.empty()) << bad << ": " << r.out;
    EXPECT_NE(r.err.find("--seed must be an unsigned 64-bit integer, not '" + std::string(bad) +
                         "'"),
              std::string::npos)
        << bad << ": " << r.err;
  }
  const auto max = run_cpt_sim({"run", "--json", "--seed", "18446744073709551615"});
  ASSERT_EQ(max.status, 0) << max.err;
  EXPECT_EQ(nlohmann::json::parse(max.out)["seed"].get<std::uint64_t>(), 18446744073709551615u);
}

}  // namespace
