// `cpt-sim plume` as a user meets it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run_command.hpp"

namespace {

using cpt::test::read_text_file;
using cpt::test::run_cpt_sim;

std::string temp_path(const std::string& name) { return cpt::test::write_temp_file(name, ""); }

TEST(PlumeCli, JsonSummaryHasTheDocumentedKeys) {
  const auto r = run_cpt_sim({"plume", "--seconds", "20", "--seed", "3", "--probe", "20,0",
                              "--probe", "40,5,0", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"filaments", "center_u_mean", "center_u_std", "center_v_std",
                          "center_heading_std_deg", "probes"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  // 20 s at 5 per second, none has reached x = 100 yet (101 if t lands a hair past 20 s).
  EXPECT_NEAR(j["filaments"].get<double>(), 100.0, 1.0);
  ASSERT_EQ(j["probes"].size(), 2u);
  EXPECT_EQ(j["probes"][1]["x"], 40.0);
  EXPECT_EQ(j["probes"][1]["y"], 5.0);
  const double f = j["probes"][0]["fraction_above"];
  EXPECT_GE(f, 0.0);
  EXPECT_LE(f, 1.0);
  EXPECT_GT(j["center_u_std"].get<double>(), 0.0);
}

TEST(PlumeCli, TheSeedDecidesTheOutput) {
  const std::vector<std::string> a = {"plume", "--seconds", "10", "--seed", "5", "--json"};
  auto b = a;
  b[4] = "6";
  const auto r1 = run_cpt_sim(a), r2 = run_cpt_sim(a), r3 = run_cpt_sim(b);
  ASSERT_EQ(r1.status, 0) << r1.err;
  EXPECT_EQ(r1.out, r2.out);
  EXPECT_NE(r1.out, r3.out);
}

TEST(PlumeCli, TextSummaryByDefault) {
  const auto r = run_cpt_sim({"plume", "--seconds", "5", "--meander", "small", "--probe", "15,0"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("filaments: 25 alive"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("probe 1 (15,0"), std::string::npos) << r.out;
}

TEST(PlumeCli, CsvHasOneRowPerStepAndSvgShowsTheState) {
  const std::string csv = temp_path("plume.csv");
  const std::string svg = temp_path("plume.svg");
  const auto r = run_cpt_sim({"plume", "--seconds", "2", "--dt", "0.02", "--meander", "small",
                              "--probe", "10.5,0", "--probe", "30,0", "--csv", csv, "--svg", svg});
  ASSERT_EQ(r.status, 0) << r.err;
  std::istringstream lines(read_text_file(csv));
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "t_s,c1,c2");
  int rows = 0;
  double max_c1 = 0.0;
  while (std::getline(lines, line)) {
    ++rows;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 2) << line;
    max_c1 = std::max(max_c1, std::stod(line.substr(line.find(',') + 1)));
  }
  EXPECT_EQ(rows, 100);
  EXPECT_GT(max_c1, 0.0);  // half a metre down-flow of the source, filaments pass
  const std::string picture = read_text_file(svg);
  EXPECT_EQ(picture.rfind("<svg", 0), 0u);
  EXPECT_NE(picture.find("</svg>"), std::string::npos);
  EXPECT_NE(picture.find("<circle"), std::string::npos);
  EXPECT_NE(picture.find("<line"), std::string::npos);
  EXPECT_NE(picture.find("probe 2"), std::string::npos);
  EXPECT_NE(picture.find("source"), std::string::npos);
}

TEST(PlumeCli, BadArgumentsExitWithStatus2) {
  const std::vector<std::vector<std::string>> bad = {
      {"plume", "--meander", "medium"},
      {"plume", "--dt", "0"},
      {"plume", "--dt", "nan"},
      {"plume", "--seconds", "-1"},
      {"plume", "--seconds", "1e-9"},            // less than one step
      {"plume", "--seconds", "0.015"},           // one and a half steps of 0.01 s
      {"plume", "--seconds", "1", "--dt", "0.3"},  // 3.33 steps
      {"plume", "--seed", "abc"},
      {"plume", "--probe", "1"},
      {"plume", "--probe", "1,x"},
      {"plume", "--probe", "1,2,-3"},
      {"plume", "--release", "sometimes"},
      {"plume", "--threshold", "-1"},
      {"plume", "--source-depth", "-2"},
      {"plume", "--seconds", "1", "--csv", "/nonexistent-dir/x.csv"},
      {"plume", "--seconds", "1", "--csv", "-"},
      {"plume", "--seconds", "1", "--svg", ""},
      {"plume", "--seconds", "1", "--csv", "same.out", "--svg", "./same.out"},
  };
  for (const auto& args : bad) {
    const auto r = run_cpt_sim(args);
    std::string joined;
    for (const auto& a : args) joined += a + " ";
    EXPECT_EQ(r.status, 2) << joined << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << joined << "\n" << r.out;
    EXPECT_FALSE(r.err.empty()) << joined;
  }
}

// The model's numbers have the ranges a scenario file's plume keys have (docs/scenario.md),
// named by the option; a probe is a point the scenario could name. Beyond them the model's
// float positions would overflow.
TEST(PlumeCli, NumbersBeyondTheScenarioRangesAreRefusedNamingTheOption) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> bad = {
      {{"--vertical-dispersion", "1e300"}, "--vertical-dispersion: must be in [0, 1000], got 1e+300"},
      {{"--source-depth", "1e300"}, "--source-depth: must be in [0, 10000], got 1e+300"},
      {{"--tide-deg-per-s", "11"}, "--tide-deg-per-s: must be in [-10, 10], got 11"},
      {{"--probe", "1e308,0"}, "--probe '1e308,0': X and Y must be within 1e6 m, Z at most 1e4 m"},
      {{"--probe", "13,0,1e5"}, "--probe '13,0,1e5': X and Y must be within 1e6 m, Z at most 1e4 m"},
  };
  for (const auto& [args, message] : bad) {
    std::vector<std::string> command = {"plume", "--seconds", "0.1"};
    command.insert(command.end(), args.begin(), args.end());
    const auto r = run_cpt_sim(command);
    EXPECT_EQ(r.status, 2) << message;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_EQ(r.err, "cpt-sim: error: " + message + "\n");
  }
  // On the bounds: accepted.
  EXPECT_EQ(run_cpt_sim({"plume", "--seconds", "0.1", "--vertical-dispersion", "1000",
                         "--tide-deg-per-s", "-10", "--probe", "1e6,-1e6,1e4"})
                .status,
            0);
}

// A file that cannot be written at the end (/dev/full, where every write fails) costs the
// files, not the summary: it is printed first, the other file is not replaced either, and
// the status is 1, not bad input's 2.
TEST(PlumeCli, AFileThatCannotBeWrittenAtTheEndCostsTheFilesNotTheSummary) {
  const std::string svg = cpt::test::write_temp_file("kept_plume.svg", "earlier\n");
  const auto r = run_cpt_sim({"plume", "--seconds", "2", "--probe", "20,0", "--csv", "/dev/full",
                              "--svg", svg});
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(r.out.rfind("plume: large meander, seed 1, t = 2 s", 0), 0u) << r.out;
  EXPECT_NE(r.err.find("writing '/dev/full' failed (the summary above is the plume's; no file "
                       "was replaced)"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(read_text_file(svg), "earlier\n");

  const std::string csv = cpt::test::write_temp_file("kept_plume.csv", "t_s\n");
  const auto j = run_cpt_sim({"plume", "--seconds", "2", "--json", "--csv", csv, "--svg",
                              "/dev/full"});
  EXPECT_EQ(j.status, 1) << j.err;
  EXPECT_EQ(nlohmann::json::parse(j.out)["seed"], 1) << j.out;
  EXPECT_EQ(read_text_file(csv), "t_s\n");
}

}  // namespace
