// `cpt-sim tune` as a user meets it, on tiny real problems (a handful of closed-loop
// missions each): its params file loads in `cpt-sim run`, its trace has the documented
// columns, it does not depend on --jobs, and bad input is refused before anything flies.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_command.hpp"

namespace {

using cpt::test::read_text_file;
using cpt::test::run_cpt_sim;
using cpt::test::run_cpt_sim_interrupted;
using cpt::test::run_cpt_sim_in;
using cpt::test::write_temp_file;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> f;
  std::istringstream in(line);
  for (std::string s; std::getline(in, s, ',');) f.push_back(s);
  if (!line.empty() && line.back() == ',') f.emplace_back();
  return f;
}

std::vector<std::string> tune(std::vector<std::string> extra) {
  std::vector<std::string> args = {"tune"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

#ifdef CPT_SANITIZED_BUILD
constexpr bool kSanitizedBuild = true;
#else
constexpr bool kSanitizedBuild = false;
#endif

TEST(TuningCli, ATinyTuneWritesALoadableParamsFileAndItsTrace) {
  if (kSanitizedBuild) GTEST_SKIP() << "flies real missions: run by the host preset";
  const std::string out = write_temp_file("best.json", "");
  const std::string trace = write_temp_file("trace.csv", "");
  const auto r = run_cpt_sim(tune({"--param", "siz.eps_f_m=15:35", "--runs", "2", "--max-evals", "3",
                                   "--validate-runs", "2", "--jobs", "1", "--out", out, "--trace", trace}));
  ASSERT_EQ(r.status, 0) << r.err;

  const auto rows = lines_of(read_text_file(trace));
  ASSERT_EQ(rows.size(), 4u) << read_text_file(trace);
  EXPECT_EQ(rows[0],
            "eval,siz.eps_f_m,valid,cached,successes,success_rate,mean_time_s,mean_error_m,"
            "objective,best_so_far");
  double best_j = 1e9, best_eps = 0.0;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const auto f = fields_of(rows[k]);
    ASSERT_EQ(f.size(), 10u) << rows[k];
    EXPECT_EQ(f[0], std::to_string(k));
    EXPECT_EQ(f[2], "1");  // every eps_F in [15, 35] is valid
    const double eps = std::stod(f[1]), j = std::stod(f[8]);
    EXPECT_GE(eps, 15.0);
    EXPECT_LE(eps, 35.0);
    if (j < best_j) best_j = j, best_eps = eps;
    EXPECT_EQ(std::stod(f[9]), best_j) << rows[k];
  }
  EXPECT_EQ(fields_of(rows[1])[1], "25");  // the paper scenario's eps_F is the start

  // The params file is complete (not only the tuned key) and `cpt-sim run` flies it.
  const auto params = nlohmann::json::parse(read_text_file(out));
  EXPECT_EQ(params["siz"]["eps_f_m"].get<double>(), best_eps);
  for (const char* section : {"mission", "detector", "flow", "behaviour", "siz", "cloverleaf",
                              "find_plume", "waypoint"}) {
    EXPECT_TRUE(params.contains(section)) << section;
  }
  const auto run = run_cpt_sim({"run", "--params", out, "--seed", "3", "--json"});
  EXPECT_EQ(run.status, 0) << run.err;

  // Progress on stderr, one line per evaluation; the result and the validation on stdout.
  for (const char* line : {"eval 1/3: siz.eps_f_m=25", "eval 2/3:", "eval 3/3:"}) {
    EXPECT_NE(r.err.find(line), std::string::npos) << r.err;
  }
  for (const char* text : {"tuning: bobyqa, 3 evaluations", "best:  siz.eps_f_m=",
                           "validation: 2 runs of seed 1001", "  start: success ",
                           "  best:  success ", "Wilson CI"}) {
    EXPECT_NE(r.out.find(text), std::string::npos) << text << "\n" << r.out;
  }
}

TEST(TuningCli, TheTraceAndTheResultDoNotDependOnJobs) {
  if (kSanitizedBuild) GTEST_SKIP() << "flies real missions: run by the host preset";
  // Seed 4: runs that succeed, so that times and errors are in the comparison too.
  std::vector<std::string> outputs;
  for (const char* jobs : {"1", "2"}) {
    const std::string out = write_temp_file(std::string("best_j") + jobs + ".json", "");
    const std::string trace = write_temp_file(std::string("trace_j") + jobs + ".csv", "");
    const auto r = run_cpt_sim(tune({"--param", "siz.eps_f_m", "--param", "siz.n_min=4:6", "--runs", "2",
                                     "--seed", "4", "--max-evals", "3", "--validate-runs", "0", "--jobs", jobs,
                                     "--out", out, "--trace", trace}));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out.find("validation"), std::string::npos) << r.out;  // --validate-runs 0
    outputs.push_back(read_text_file(trace) + read_text_file(out));
  }
  EXPECT_EQ(lines_of(outputs[0]).front(),
            "eval,siz.eps_f_m,siz.n_min,valid,cached,successes,success_rate,mean_time_s,"
            "mean_error_m,objective,best_so_far");
  EXPECT_EQ(outputs[0], outputs[1]);
}

// --min-success R adds 10 * (R - success_rate) below R: with R = 1 and no time weight,
// J = 11 * (1 - success_rate). Seed 7: one of its first two runs fails.
TEST(TuningCli, TheSuccessFloorEntersTheObjective) {
  if (kSanitizedBuild) GTEST_SKIP() << "flies real missions: run by the host preset";
  for (const char* floor : {"0", "1"}) {
    const std::string out = write_temp_file("floor.json", "");
    const std::string trace = write_temp_file("floor.csv", "");
    const auto r = run_cpt_sim(tune({"--param", "siz.eps_f_m", "--runs", "2", "--seed", "7",
                                     "--max-evals", "1", "--validate-runs", "0", "--jobs", "1",
                                     "--time-weight", "0", "--min-success", floor, "--out", out,
                                     "--trace", trace}));
    ASSERT_EQ(r.status, 0) << r.err;
    const auto rows = lines_of(read_text_file(trace));
    ASSERT_EQ(rows.size(), 2u);
    const auto f = fields_of(rows[1]);
    const double rate = std::stod(f[5]), j = std::stod(f[8]);
    ASSERT_DOUBLE_EQ(rate, 0.5);
    EXPECT_NEAR(j, std::string(floor) == "1" ? 11 * (1 - rate) : 1 - rate, 1e-9) << rows[1];
  }
}

TEST(TuningCli, OneRunAndOneEvaluationAreSingular) {
  if (kSanitizedBuild) GTEST_SKIP() << "flies real missions: run by the host preset";
  const std::string out = write_temp_file("best_one.json", "");
  const auto r = run_cpt_sim(tune({"--param", "siz.eps_f_m", "--runs", "1", "--max-evals", "1",
                                   "--validate-runs", "1", "--jobs", "1", "--out", out}));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("; 1 run of seed 1 per evaluation, 1 thread, "), std::string::npos) << r.err;
  for (const char* text : {"tuning: bobyqa, 1 evaluation (1 flown, 0 cache hits, 0 invalid), "
                           "1 run each of seed 1;",
                           "validation: 1 run of seed 1001 "}) {
    EXPECT_NE(r.out.find(text), std::string::npos) << text << "\n" << r.out;
  }
}

// The text after `label` on its line of `text` ("" when no line has it).
std::string rest_of_line(const std::string& text, const std::string& label) {
  const auto at = text.find(label);
  if (at == std::string::npos) return "";
  const auto from = at + label.size();
  return text.substr(from, text.find('\n', from) - from);
}

// The validation compares the best with the start the tuner flew, which is the scenario's
// value clamped into the bounds. With one evaluation the best is that start, so the two
// validation lines are the same. (The paper scenario's lane spacing lies below [40, 50].)
TEST(TuningCli, TheValidationFliesTheStartTheTunerFlew) {
  if (kSanitizedBuild) GTEST_SKIP() << "flies real missions: run by the host preset";
  const std::string out = write_temp_file("clamped_start.json", "");
  const auto r = run_cpt_sim(tune({"--param", "find_plume.lane_spacing_m=40:50", "--runs", "1",
                                   "--max-evals", "1", "--validate-runs", "2", "--jobs", "1",
                                   "--out", out}));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("eval 1/1: find_plume.lane_spacing_m=40:"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("start: find_plume.lane_spacing_m=40\n"), std::string::npos) << r.out;
  const std::string start = rest_of_line(r.out, "\n  start: ");
  ASSERT_NE(start, "") << r.out;
  EXPECT_EQ(start, rest_of_line(r.out, "\n  best:  ")) << r.out;
}

TEST(TuningCli, CtrlCWritesTheBestSoFarAndExitsWith130) {
  if (kSanitizedBuild) GTEST_SKIP() << "flies real missions: run by the host preset";
  const std::string out = write_temp_file("best_interrupted.json", "");
  // Far more evaluations than can happen before the signal, which comes once the first
  // evaluation is reported.
  const auto r = run_cpt_sim_interrupted(
      tune({"--param", "siz.eps_f_m", "--runs", "2", "--max-evals", "1000", "--jobs", "1",
            "--out", out}),
      "eval 1/1000:");
  EXPECT_EQ(r.status, 130) << r.err;
  EXPECT_NE(r.out.find("interrupted: the best parameters so far are written; no validation"),
            std::string::npos)
      << r.out;
  // The note at the signal says what tune does, not what a campaign would (a summary).
  EXPECT_NE(r.err.find("cpt-sim: interrupted: finishing the missions in flight, then ending "
                       "with the best parameters so far written to --out"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("summarising"), std::string::npos) << r.err;
  const auto run = run_cpt_sim({"run", "--params", out, "--seed", "3", "--json"});
  EXPECT_EQ(run.status, 0) << run.err;
}

TEST(TuningCli, CtrlCDuringTheValidationExitsWith130TooAfterWritingTheParams) {
  if (kSanitizedBuild) GTEST_SKIP() << "flies real missions: run by the host preset";
  const std::string out = write_temp_file("best_validation_interrupted.json", "");
  // One evaluation: once it is reported, what is left is the file and 1000 validation runs.
  const auto r = run_cpt_sim_interrupted(
      tune({"--param", "siz.eps_f_m", "--runs", "1", "--max-evals", "1", "--validate-runs",
            "1000", "--jobs", "1", "--out", out}),
      "eval 1/1:");
  EXPECT_EQ(r.status, 130) << r.err;
  EXPECT_NE(r.out.find("wrote " + out + "\nvalidation: interrupted\n"), std::string::npos) << r.out;
  EXPECT_TRUE(nlohmann::json::parse(read_text_file(out)).contains("siz"));
}

void expect_rejected(const std::vector<std::string>& extra, const std::string& must_mention) {
  const std::string out = (std::filesystem::temp_directory_path() / "cpt_tune_never_written.json").string();
  std::filesystem::remove(out);
  std::vector<std::string> args = {"--runs", "1", "--out", out};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto r = run_cpt_sim(tune(args));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find(must_mention), std::string::npos) << must_mention << "\n" << r.err;
  EXPECT_FALSE(std::filesystem::exists(out)) << "bad input must not create --out";
}

TEST(TuningCli, BadInputIsRefusedBeforeAnythingFlies) {
  expect_rejected({"--param", "siz.eps"}, "unknown parameter 'siz.eps'");
  expect_rejected({"--param", "siz.n_min=8:3"}, "lower bound 8 must be below the upper bound 3");
  expect_rejected({"--param", "siz.n_min=3:3"}, "siz.n_min");
  expect_rejected({"--param", "siz.eps_f_m=1:x"}, "'x' is not a number");
  expect_rejected({"--param", "siz.eps_f_m=0:10"}, "siz.eps_f_m: bounds must lie within");
  expect_rejected({"--param", "siz.n_min=2.5:8"}, "integer bounds");
  expect_rejected({"--param", "siz.n_min", "--param", "siz.n_min"}, "given twice");
  expect_rejected({"--param", "siz.n_min", "--algorithm", "lbfgs"}, "unknown algorithm 'lbfgs'");
  expect_rejected({"--param", "siz.n_min", "--max-evals", "0"}, "--max-evals");
  expect_rejected({"--param", "siz.n_min", "--runs", "0"}, "--runs");
  expect_rejected({"--param", "siz.n_min", "--time-weight", "-1"}, "--time-weight");
  expect_rejected({"--param", "siz.n_min", "--min-success", "1.5"}, "--min-success");
  expect_rejected({"--param", "siz.n_min", "--min-success", "-0.1"}, "--min-success");
  expect_rejected({"--param", "siz.n_min", "--seed", "7", "--validate-seed", "7"},
                  "--validate-seed 7 equals --seed");
  expect_rejected({"--param", "siz.n_min", "--params", "/nonexistent.json"}, "/nonexistent.json");
  expect_rejected({}, "--param");  // at least one parameter
  // CLI11 alone reads integers in base 0: --max-evals 010 would be 8 evaluations.
  expect_rejected({"--param", "siz.n_min", "--max-evals", "010"},
                  "--max-evals: '010' is not a plain decimal integer");
  expect_rejected({"--param", "siz.n_min", "--runs", "0x2"},
                  "--runs: '0x2' is not a plain decimal integer");
  expect_rejected({"--param", "siz.n_min", "--jobs", "+1"},
                  "--jobs: '+1' is not a plain decimal integer");
  expect_rejected({"--param", "siz.n_min", "--trace", "-"}, "--trace: '-' is not stdout here");
  // Written row by row through a file of its own, it would overwrite what tune prints.
  expect_rejected({"--param", "siz.n_min", "--trace", "/dev/stdout"},
                  "--trace: '/dev/stdout' is one of the command's own descriptors");
  expect_rejected({"--param", "siz.n_min", "--validate-runs", "01"},
                  "--validate-runs: '01' is not a plain decimal integer");
}

// The paper scenario's behaviour.track_in_s is 4 s and lambda_s must exceed it: no lambda_s
// in [2, 3] is valid, so nothing is flown and nothing can be written.
TEST(TuningCli, WhenNoCandidateIsValidNoParamsFileIsWrittenAndTheStatusIs2) {
  for (const char* validate_runs : {"0", "1"}) {
    const std::string out =
        (std::filesystem::temp_directory_path() / "cpt_tune_no_valid_candidate.json").string();
    std::filesystem::remove(out);
    const std::string trace = write_temp_file("no_valid_trace.csv", "");
    const auto r = run_cpt_sim(tune({"--param", "behaviour.lambda_s=2:3", "--runs", "1",
                                     "--max-evals", "3", "--validate-runs", validate_runs,
                                     "--out", out, "--trace", trace}));
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << "an invalid params file was written";
    EXPECT_EQ(r.out.find("wrote"), std::string::npos) << r.out;
    for (const char* why : {"no candidate within the bounds passed the firmware's validation",
                            "behaviour.lambda_s=3",
                            "behaviour.lambda_s: must exceed behaviour.track_in_s",
                            "No params file written"}) {
      EXPECT_NE(r.err.find(why), std::string::npos) << why << "\n" << r.err;
    }
    EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
    // The trace still shows what was tried: every row invalid.
    const auto rows = lines_of(read_text_file(trace));
    ASSERT_EQ(rows.size(), 4u) << read_text_file(trace);
    for (std::size_t k = 1; k < rows.size(); ++k) EXPECT_EQ(fields_of(rows[k])[2], "0") << rows[k];
  }
}

// The temporary files cpt-sim left in `dir` (none: the params file is staged beside --out).
std::vector<std::string> leftovers_in(const std::string& dir) {
  std::vector<std::string> found;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.find(".tmp.") != std::string::npos) found.push_back(name);
  }
  return found;
}

// A run that fails leaves a file already at --out as it was: an earlier result is not lost.
TEST(TuningCli, AnUnopenableTraceLeavesAnExistingOutAsItWas) {
  const std::string dir = cpt::test::temp_dir_path() + "/kept_trace";
  std::filesystem::create_directories(dir);
  const std::string out = dir + "/kept.json";
  std::ofstream(out) << "{\"x\": 1}\n";
  const auto r = run_cpt_sim(tune({"--param", "siz.eps_f_m", "--runs", "1", "--max-evals", "1",
                                   "--out", out, "--trace", "/nonexistent/dir/trace.csv"}));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("--trace: cannot open '/nonexistent/dir/trace.csv'"), std::string::npos) << r.err;
  EXPECT_EQ(read_text_file(out), "{\"x\": 1}\n");
  EXPECT_EQ(leftovers_in(dir), std::vector<std::string>{});
}

// And the other way round: --out is opened first, so a path it cannot write fails before
// the trace file is opened (which would empty an earlier trace).
TEST(TuningCli, AnUnwritableOutLeavesAnExistingTraceAsItWas) {
  const std::string dir = cpt::test::temp_dir_path() + "/kept_out";
  std::filesystem::create_directories(dir);
  const std::string trace = dir + "/trace.csv";
  std::ofstream(trace) << "eval\n1\n";
  const auto r = run_cpt_sim(tune({"--param", "siz.eps_f_m", "--runs", "1", "--max-evals", "1",
                                   "--out", "/nonexistent/dir/out.json", "--trace", trace}));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("--out: cannot open '/nonexistent/dir/out.json'"), std::string::npos) << r.err;
  EXPECT_EQ(read_text_file(trace), "eval\n1\n");
}

TEST(TuningCli, WhenNoCandidateIsValidAnExistingOutIsLeftAsItWas) {
  const std::string dir = cpt::test::temp_dir_path() + "/kept_invalid";
  std::filesystem::create_directories(dir);
  const std::string out = dir + "/kept.json";
  std::ofstream(out) << "{\"x\": 1}\n";
  const auto r = run_cpt_sim(tune({"--param", "behaviour.lambda_s=2:3", "--runs", "1",
                                   "--max-evals", "2", "--validate-runs", "0", "--out", out}));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("No params file written"), std::string::npos) << r.err;
  EXPECT_EQ(read_text_file(out), "{\"x\": 1}\n");
  EXPECT_EQ(leftovers_in(dir), std::vector<std::string>{});
}

// A finished run replaces the file at --out, and leaves nothing else beside it.
TEST(TuningCli, AFinishedRunReplacesAnExistingOut) {
  if (kSanitizedBuild) GTEST_SKIP() << "flies real missions: run by the host preset";
  const std::string dir = cpt::test::temp_dir_path() + "/replaced";
  std::filesystem::create_directories(dir);
  const std::string out = dir + "/replaced.json";
  std::ofstream(out) << "{\"x\": 1}\n";
  const auto r = run_cpt_sim(tune({"--param", "siz.eps_f_m", "--runs", "1", "--max-evals", "1",
                                   "--validate-runs", "0", "--jobs", "1", "--out", out}));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(read_text_file(out))["siz"]["eps_f_m"], 25.0);
  EXPECT_EQ(leftovers_in(dir), std::vector<std::string>{});
}

// A trace that cannot be written (here /dev/full, where every write fails) is noticed at its
// first row and costs only the trace: the tuning goes on, --out is written, the validation
// flies, and the status is 1 (not bad input's 2) once all of that is done.
TEST(TuningCli, ATraceThatCannotBeWrittenCostsTheTraceNotTheResult) {
  if (kSanitizedBuild) GTEST_SKIP() << "flies real missions: run by the host preset";
  const std::string dir = cpt::test::temp_dir_path() + "/trace_full";
  std::filesystem::create_directories(dir);
  const std::string out = dir + "/best.json";
  std::filesystem::remove(out);
  const auto r = run_cpt_sim(tune({"--param", "siz.eps_f_m", "--runs", "1", "--max-evals", "2",
                                   "--validate-runs", "1", "--jobs", "1", "--out", out,
                                   "--trace", "/dev/full"}));
  EXPECT_EQ(r.status, 1) << r.err;
  for (const char* said : {"tune: writing '/dev/full' failed at evaluation 1; the tuning goes on "
                           "without its trace",
                           "eval 2/2", "cpt-sim: error: writing '/dev/full' failed at evaluation 1"}) {
    EXPECT_NE(r.err.find(said), std::string::npos) << said << "\n" << r.err;
  }
  EXPECT_NE(r.out.find("wrote " + out), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("validation: 1 run of seed 1001"), std::string::npos) << r.out;
  EXPECT_EQ(nlohmann::json::parse(read_text_file(out))["siz"]["eps_f_m"], 25.0);
}

// An --out that cannot be written at the end is an error too, after the result (which names
// the best values) and the validation are printed; the trace is complete.
TEST(TuningCli, AnOutThatCannotBeWrittenAtTheEndIsAnErrorAfterTheResult) {
  if (kSanitizedBuild) GTEST_SKIP() << "flies real missions: run by the host preset";
  const std::string trace = write_temp_file("out_full_trace.csv", "");
  const auto r = run_cpt_sim(tune({"--param", "siz.eps_f_m", "--runs", "1", "--max-evals", "2",
                                   "--validate-runs", "1", "--jobs", "1", "--out", "/dev/full",
                                   "--trace", trace}));
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("cpt-sim: error: writing '/dev/full' failed"), std::string::npos) << r.err;
  for (const char* said : {"best:  siz.eps_f_m=", "could not write /dev/full",
                           "validation: 1 run of seed 1001"}) {
    EXPECT_NE(r.out.find(said), std::string::npos) << said << "\n" << r.out;
  }
  EXPECT_EQ(r.out.find("wrote "), std::string::npos) << r.out;
  EXPECT_EQ(lines_of(read_text_file(trace)).size(), 3u) << read_text_file(trace);
}

TEST(TuningCli, OutAndTraceSpellingOneFileAreRefused) {
  const std::string dir = cpt::test::temp_dir_path();
  std::filesystem::create_directories(dir + "/d");
  for (bool exists : {false, true}) {
    std::filesystem::remove(dir + "/spelt.json");
    if (exists) std::ofstream(dir + "/spelt.json") << "{}\n";
    for (const std::string& trace : {std::string("./spelt.json"), std::string("d/../spelt.json"),
                                     dir + "/spelt.json"}) {
      const auto r = run_cpt_sim_in(dir, tune({"--param", "siz.n_min", "--runs", "1", "--max-evals",
                                               "1", "--validate-runs", "0", "--out", "spelt.json",
                                               "--trace", trace}));
      EXPECT_EQ(r.status, 2) << trace << "\n" << r.err;
      EXPECT_NE(r.err.find("--out and --trace name the same file"), std::string::npos) << r.err;
    }
  }
}

TEST(TuningCli, OutIsRequired) {
  const auto r = run_cpt_sim(tune({"--param", "siz.n_min"}));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
}

TEST(TuningCli, HelpDocumentsTheObjectiveAndEveryOption) {
  const auto r = run_cpt_sim(tune({"--help"}));
  ASSERT_EQ(r.status, 0);
  for (const char* text : {"J = (1 - success_rate) + w_time * T / T_max",
                           "10 * max(0, R - success_rate)", "2 + w_time + 10 R", "--min-success",
                           "rounded",
                           "cache hit", "log10", "--algorithm", "--param", "--max-evals", "--runs",
                           "--seed", "--jobs", "--time-weight", "--scenario", "--params", "--out",
                           "--trace", "--validate-runs", "--validate-seed", "mpirun",
                           "no params file is written", "status 130",
                           "detector.threshold [1e+08, 1e+10]"}) {
    EXPECT_NE(r.out.find(text), std::string::npos) << text;
  }
  EXPECT_NE(r.out.find("Searched in log10, as they span decades: near_source.concentration, "
                       "deadline.min_concentration, detector.threshold, "
                       "find_plume.trace_threshold.\n"),
            std::string::npos)
      << r.out;
}

}  // namespace
