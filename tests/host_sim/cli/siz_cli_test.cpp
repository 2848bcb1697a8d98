// `cpt-sim siz` as a user meets it: good input gives one JSON line on stdout; every kind of
// bad input gives a message naming the file and line on stderr, status 2 and an empty stdout.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "run_command.hpp"

namespace {

using cpt::test::run_cpt_sim;
using cpt::test::write_temp_file;

const std::vector<std::string> kParams = {"siz", "--eps-f", "5", "--n-min", "3",
                                          "--n-ini", "5", "--flow-dir-deg", "0"};

std::vector<std::string> with_file(const std::string& file) {
  auto args = kParams;
  args.push_back(file);
  return args;
}

void expect_rejected(const cpt::test::CommandResult& r, const std::string& must_mention) {
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find(must_mention), std::string::npos) << r.err;
}

TEST(SizCli, DeclaresTheSourceOfTheShippedExample) {
  const auto r = run_cpt_sim(with_file(CPT_EXAMPLES_DIR "/lcdps_paper.csv"));
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["declared"], true);
  EXPECT_EQ(j["n_all"], 17);
  EXPECT_NEAR(j["source"][0].get<double>(), 10.9, 1e-12);
  EXPECT_NEAR(j["source"][1].get<double>(), 0.6, 1e-12);
  EXPECT_GE(j["kept"].get<int>(), 3);
}

TEST(SizCli, ReportsNullSourceWhenNothingIsDeclared) {
  const auto file = write_temp_file("few.csv", "x,y\n1,2\n3,4\n");
  const auto r = run_cpt_sim(with_file(file));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["declared"], false);
  EXPECT_TRUE(j["source"].is_null());
  EXPECT_EQ(j["kept"], 0);
  EXPECT_EQ(j["n_all"], 2);
}

TEST(SizCli, TheFlowDirectionDecidesWhichEndIsUpflow) {
  const auto file = write_temp_file("line.csv", "x,y\n0,0\n1,0\n2,0\n");
  auto args = kParams;
  args[8] = "180";  // flow toward -x: the largest x is the most up-flow
  args[6] = "3";
  args.push_back(file);
  const auto r = run_cpt_sim(args);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["source"][0], 2.0);
}

TEST(SizCli, AMissingFileIsAnError) {
  expect_rejected(run_cpt_sim(with_file("/nonexistent/lcdps.csv")), "/nonexistent/lcdps.csv");
}

TEST(SizCli, ADirectoryIsNamedAsOne) {
  const std::string dir = cpt::test::temp_dir_path();
  expect_rejected(run_cpt_sim(with_file(dir)), dir + ": is a directory");
}

TEST(SizCli, AWrongHeaderNamesLineOne) {
  const auto file = write_temp_file("header.csv", "a,b\n1,2\n");
  expect_rejected(run_cpt_sim(with_file(file)), file + ":1:");
}

TEST(SizCli, AnEmptyFileIsAnError) {
  const auto file = write_temp_file("empty.csv", "");
  expect_rejected(run_cpt_sim(with_file(file)), file + ":1:");
}

TEST(SizCli, AMalformedLineIsNamed) {
  const auto file = write_temp_file("bad.csv", "x,y\n1,2\n3,abc\n");
  expect_rejected(run_cpt_sim(with_file(file)), file + ":3:");
}

TEST(SizCli, AWrongFieldCountIsNamed) {
  const auto file = write_temp_file("three.csv", "x,y\n1,2,3\n");
  expect_rejected(run_cpt_sim(with_file(file)), file + ":2:");
  const auto one = write_temp_file("one.csv", "x,y\n1\n");
  expect_rejected(run_cpt_sim(with_file(one)), one + ":2:");
}

TEST(SizCli, NonFiniteNumbersAreRejected) {
  const auto nan = write_temp_file("nan.csv", "x,y\n1,2\nnan,0\n");
  expect_rejected(run_cpt_sim(with_file(nan)), nan + ":3:");
  const auto inf = write_temp_file("inf.csv", "x,y\ninf,0\n");
  expect_rejected(run_cpt_sim(with_file(inf)), inf + ":2:");
}

// The vehicle takes no navigation fix beyond 1e6 m, so it records no LCDP there; points
// 1e308 m apart would make SIZ_F's spreads overflow and "declare" a source at NaN.
TEST(SizCli, CoordinatesBeyondWhereTheVehicleNavigatesAreRejected) {
  const auto huge = write_temp_file("huge.csv", "x,y\n1,2\n1e308,0\n");
  expect_rejected(run_cpt_sim(with_file(huge)),
                  huge + ":3: x 1e+308 is beyond 1e+06 m, farther out than the vehicle takes a "
                         "navigation fix");
  const auto far = write_temp_file("far.csv", "x,y\n0,-1000000.5\n");
  expect_rejected(run_cpt_sim(with_file(far)), far + ":2: y -1000000.5 is beyond");
  const auto edge = write_temp_file("edge.csv", "x,y\n1000000,-1000000\n");
  EXPECT_EQ(run_cpt_sim(with_file(edge)).status, 0);  // on the bound: a fix the vehicle takes
}

TEST(SizCli, MorePointsThanTheQueueHoldsIsAnError) {
  std::string text = "x,y\n";
  for (int i = 0; i < 129; ++i) text += std::to_string(i) + ",0\n";
  const auto file = write_temp_file("many.csv", text);
  expect_rejected(run_cpt_sim(with_file(file)), file + ":130:");
}

TEST(SizCli, ExactlyAFullQueueIsAccepted) {
  std::string text = "x,y\n";
  for (int i = 0; i < 128; ++i) text += std::to_string(i % 3) + ",0\n";
  const auto r = run_cpt_sim(with_file(write_temp_file("full.csv", text)));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["n_all"], 128);
}

TEST(SizCli, InvalidParametersAreRejected) {
  const std::string file = CPT_EXAMPLES_DIR "/lcdps_paper.csv";
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"--eps-f", "0"}, {"--eps-f", "-2"}, {"--eps-f", "nan"},  {"--n-min", "0"},
      {"--n-min", "6"}, {"--n-ini", "0"},  {"--n-ini", "129"}, {"--flow-dir-deg", "inf"},
      {"--flow-dir-deg", "1e308"}, {"--flow-dir-deg", "-360.5"}, {"--n-min", "x"}};
  for (const auto& [flag, value] : bad) {
    auto args = kParams;
    for (std::size_t i = 0; i + 1 < args.size(); ++i) {
      if (args[i] == flag) args[i + 1] = value;
    }
    args.push_back(file);
    expect_rejected(run_cpt_sim(args), flag.substr(2));
  }
}

TEST(SizCli, TheExtensionsAreOffByDefaultAndReachableByOption) {
  // Four LCDPs 1 m apart along x, recorded moving up-flow (toward -x): the newest is the front.
  const std::string file = write_temp_file("advancing.csv", "x,y\n13,0\n12,0\n11,0\n10,0\n");
  auto base = std::vector<std::string>{"siz", "--n-ini", "4", "--n-min", "3"};

  auto paper = base;
  paper.push_back(file);
  const auto j0 = nlohmann::json::parse(run_cpt_sim(paper).out);
  EXPECT_EQ(j0["source"][0].get<double>(), 10.0);
  EXPECT_EQ(j0["shift_m"].get<double>(), 0.0);

  auto shifted = base;
  for (const char* a : {"--endpoint-gap-fraction", "0.5", "--endpoint-max-shift", "2"}) {
    shifted.emplace_back(a);
  }
  shifted.push_back(file);
  const auto j1 = nlohmann::json::parse(run_cpt_sim(shifted).out);
  EXPECT_DOUBLE_EQ(j1["source"][0].get<double>(), 9.5);  // half of the 1 m spacing
  EXPECT_DOUBLE_EQ(j1["shift_m"].get<double>(), 0.5);

  auto held = base;
  held.emplace_back("--hold-while-front-advances");
  held.push_back(file);
  const auto r2 = run_cpt_sim(held);
  ASSERT_EQ(r2.status, 0) << r2.err;
  const auto j2 = nlohmann::json::parse(r2.out);
  EXPECT_EQ(j2["declared"], false);
  EXPECT_EQ(j2["outcome"], "front_advancing");

  // A zigzag across the flow: the first 3 LCDPs' mean y is 1, the front's own is 3.
  const std::string zigzag = write_temp_file("zigzag.csv", "x,y\n12,-1\n11,1\n10,3\n13,0\n");
  auto front_only = base;
  front_only.push_back(zigzag);
  const auto j_front = nlohmann::json::parse(run_cpt_sim(front_only).out);
  EXPECT_DOUBLE_EQ(j_front["source"][1].get<double>(), 3.0);  // the paper's rule by default
  EXPECT_EQ(j_front["cross_shift_m"].get<double>(), 0.0);
  auto across = base;
  for (const char* a : {"--cross-flow-front-count", "3"}) across.emplace_back(a);
  across.push_back(zigzag);
  const auto j3 = nlohmann::json::parse(run_cpt_sim(across).out);
  EXPECT_DOUBLE_EQ(j3["source"][0].get<double>(), 10.0);
  EXPECT_DOUBLE_EQ(j3["source"][1].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(j3["cross_shift_m"].get<double>(), 2.0);  // left of up-flow (-x) is -y
}

TEST(SizCli, BadExtensionValuesAreRejected) {
  const std::string file = CPT_EXAMPLES_DIR "/lcdps_paper.csv";
  for (const auto& [flag, value] :
       std::vector<std::pair<std::string, std::string>>{{"--endpoint-gap-fraction", "-0.1"},
                                                        {"--endpoint-gap-fraction", "nan"},
                                                        {"--endpoint-gap-fraction", "2.5"},
                                                        {"--endpoint-max-shift", "-1"},
                                                        {"--endpoint-max-shift", "101"},
                                                        {"--cross-flow-front-count", "0"},
                                                        {"--cross-flow-front-count", "129"}}) {
    auto args = kParams;
    args.push_back(flag);
    args.push_back(value);
    args.push_back(file);
    expect_rejected(run_cpt_sim(args), flag.substr(2));
  }
}

TEST(SizCli, ARangeErrorStatesTheBoundAsTheDocsDo) {
  auto args = kParams;
  for (const char* a : {"--endpoint-max-shift", "101", CPT_EXAMPLES_DIR "/lcdps_paper.csv"}) {
    args.emplace_back(a);
  }
  const auto r = run_cpt_sim(args);
  // The params-file reader's message, in the option's name (not "100.000000").
  expect_rejected(r, "--endpoint-max-shift: must be in [0, 100], got 101");
}

TEST(SizCli, TheRuleBetweenTwoOptionsNamesBoth) {
  auto args = kParams;  // --n-min 3 --n-ini 5
  for (std::size_t i = 0; i + 1 < args.size(); ++i) {
    if (args[i] == "--n-min") args[i + 1] = "6";
  }
  args.emplace_back(CPT_EXAMPLES_DIR "/lcdps_paper.csv");
  expect_rejected(run_cpt_sim(args), "--n-min: must be <= --n-ini");
}

TEST(SizCli, HelpDocumentsEveryOption) {
  const auto r = run_cpt_sim({"siz", "--help"});
  EXPECT_EQ(r.status, 0);
  for (const char* word : {"--eps-f", "--n-min", "--n-ini", "--flow-dir-deg",
                           "--endpoint-gap-fraction", "--endpoint-max-shift",
                           "--hold-while-front-advances", "--cross-flow-front-count", "FILE",
                           "x,y", "shift_m", "cross_shift_m"}) {
    EXPECT_NE(r.out.find(word), std::string::npos) << word;
  }
}

TEST(SizCli, NoSubcommandIsAUsageError) {
  const auto r = run_cpt_sim({});
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(r.out.empty());
}

}  // namespace
