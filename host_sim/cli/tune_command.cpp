// `cpt-sim tune`: automatic tuning of firmware parameters with an NLopt derivative-free
// optimiser (host_sim/tuning), each candidate scored on the same K missions.
//
// Every evaluation flies runs 0 .. K-1 of seed S (run i seeded campaign_run_seed(S, i)):
// common random numbers, so two candidates differ by their parameters, not by their luck.
// The runs of an evaluation go through the campaign engine (threads, and MPI ranks under
// mpirun: every rank runs the same deterministic NLopt loop and flies its share of each
// evaluation; rank 0 alone prints and writes files). Nothing depends on --jobs or on P.
// Afterwards the start and the best parameters are both flown on M fresh runs of another
// seed V, since the best J on the tuning runs is biased by the very selection that found it.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "host_sim/campaign/cluster.hpp"
#include "host_sim/campaign/distributed.hpp"
#include "host_sim/campaign/mission_fn.hpp"
#include "host_sim/campaign/interrupt.hpp"
#include "host_sim/campaign/summary.hpp"
#include "host_sim/cli/command_error.hpp"
#include "host_sim/cli/command_support.hpp"
#include "host_sim/cli/commands.hpp"
#include "host_sim/cli/staged_output.hpp"
#include "host_sim/mission/mission_runner.hpp"
#include "host_sim/mission/scenario_json.hpp"
#include "host_sim/scenario/firmware_params_json.hpp"
#include "host_sim/scenario/json_reader.hpp"
#include "host_sim/tuning/objective.hpp"
#include "host_sim/tuning/tunable_parameter.hpp"
#include "host_sim/tuning/tune_trace_csv.hpp"
#include "host_sim/tuning/tuner.hpp"

namespace cpt::sim {
namespace {

namespace cg = campaign;
namespace tu = tuning;

constexpr long long kMaxEvals = 100'000;
constexpr long long kMaxRuns = 1'000'000;
constexpr long long kMaxJobs = 1024;
constexpr std::uint64_t kValidateSeedOffset = 1000;

// What Ctrl-C does here (not a campaign's summary: the evaluation cut short is dropped).
constexpr char kInterruptNote[] =
    "\ncpt-sim: interrupted: finishing the missions in flight, then ending with the best "
    "parameters so far written to --out (interrupt again to quit at once)\n";

// The options as typed.
struct TuneArgs {
  std::string algorithm = "bobyqa";
  std::vector<std::string> params;
  long long max_evals = 40;
  long long runs = 50;
  std::string seed = "1";
  long long jobs = 0;
  double time_weight = 0.25;
  double min_success = 0.0;
  std::string scenario;
  std::string params_file;
  std::string out;
  std::string trace;
  long long validate_runs = 100;
  std::string validate_seed;  // empty: seed + 1000
};

// The options checked, before anything is loaded or flown.
struct TunePlan {
  tu::Algorithm algorithm = tu::Algorithm::kBobyqa;
  std::vector<tu::TunedParameter> params;
  std::size_t max_evals = 0;
  std::size_t runs = 0;
  std::uint64_t seed = 0;
  std::size_t jobs = 0;
  double time_weight = 0.0;
  double min_success = 0.0;
  std::size_t validate_runs = 0;
  std::uint64_t validate_seed = 0;
};

std::size_t in_range(long long v, long long lo, long long hi, const char* option) {
  if (v < lo || v > hi) {
    throw CommandError(std::string(option) + " must be in [" + std::to_string(lo) + ", " +
                       std::to_string(hi) + "], not " + std::to_string(v));
  }
  return static_cast<std::size_t>(v);
}

TunePlan make_plan(const TuneArgs& a) {
  TunePlan p;
  const auto algorithm = tu::parse_algorithm(a.algorithm);
  if (!algorithm) {
    throw CommandError("--algorithm: unknown algorithm '" + a.algorithm + "' (one of " +
                       tu::algorithm_names() + ")");
  }
  p.algorithm = *algorithm;
  try {
    p.params = tu::parse_parameter_specs(a.params);
  } catch (const tu::TuningError& e) {
    throw CommandError(e.what());
  }
  p.max_evals = in_range(a.max_evals, 1, kMaxEvals, "--max-evals");
  p.runs = in_range(a.runs, 1, kMaxRuns, "--runs");
  p.jobs = in_range(a.jobs, 0, kMaxJobs, "--jobs");
  p.validate_runs = in_range(a.validate_runs, 0, kMaxRuns, "--validate-runs");
  p.seed = parse_u64(a.seed, "--seed");
  p.validate_seed = a.validate_seed.empty() ? p.seed + kValidateSeedOffset
                                            : parse_u64(a.validate_seed, "--validate-seed");
  if (p.validate_seed == p.seed) {
    throw CommandError("--validate-seed " + std::to_string(p.validate_seed) +
                       " equals --seed: validating on the tuning runs would only repeat their "
                       "selection bias; choose another seed");
  }
  if (!std::isfinite(a.time_weight) || a.time_weight < 0.0) {
    throw CommandError("--time-weight must be finite and >= 0");
  }
  p.time_weight = a.time_weight;
  if (!(a.min_success >= 0.0 && a.min_success <= 1.0)) {
    throw CommandError("--min-success must be in [0, 1] (a success rate; 0: no floor)");
  }
  p.min_success = a.min_success;
  if (a.out.empty()) throw CommandError("--out is required");
  refuse_same_file({"--out", a.out},
                   {{"--trace", a.trace}, {"--scenario", a.scenario}, {"--params", a.params_file}});
  refuse_same_file({"--trace", a.trace}, {{"--scenario", a.scenario}, {"--params", a.params_file}});
  return p;
}

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string fixed(const std::optional<double>& v, int digits, const char* unit) {
  return v ? fixed(*v, digits) + unit : std::string("n/a");
}

std::string short_number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string assignments(const std::vector<tu::TunedParameter>& params, const std::vector<double>& values) {
  std::string s;
  for (std::size_t k = 0; k < params.size(); ++k) {
    s += (k ? " " : "") + std::string(params[k].name()) + "=" + short_number(values[k]);
  }
  return s;
}

std::string describe(const tu::EvalResult& r) {
  if (!r.valid) return "invalid (not flown)";
  return "success " + std::to_string(r.successes) + "/" + std::to_string(r.runs) + " = " +
         fixed(100.0 * r.success_rate.value_or(0.0), 1) + " %, mean time " +
         fixed(r.mean_time_s, 1, " s") + ", mean error " + fixed(r.mean_error_m, 2, " m");
}

std::string progress_line(const tu::TraceRow& row, const TunePlan& plan) {
  return "eval " + std::to_string(row.eval) + "/" + std::to_string(plan.max_evals) + ": " +
         assignments(plan.params, row.values) + ": " + describe(row.result) + ", J " +
         fixed(row.result.objective, 4) + ", best J " + fixed(row.best_so_far, 4) +
         (row.cached ? " (cache hit)" : "");
}

std::string bounds_text(const TunePlan& plan) {
  std::string s;
  for (const tu::TunedParameter& p : plan.params) {
    s += (s.empty() ? "" : ", ") + std::string(p.name()) + " in [" + short_number(p.lo()) + ", " +
         short_number(p.hi()) + "]" + (p.integer() ? " (integer)" : "") +
         (p.spec().scale == tu::Scale::kLog10 ? " (log10)" : "");
  }
  return s;
}

std::vector<std::uint64_t> run_seeds(std::uint64_t seed, std::size_t runs) {
  std::vector<std::uint64_t> seeds(runs);
  for (std::size_t i = 0; i < runs; ++i) seeds[i] = cg::campaign_run_seed(seed, i);
  return seeds;
}

// Flies one parameter set on `seeds` across the cluster; every rank gets every result.
class MissionFlier {
 public:
  MissionFlier(const Scenario& base, cg::RunnerOptions options, cg::Cluster& cluster)
      : base_(base), options_(std::move(options)), cluster_(cluster) {}

  std::vector<MissionResult> fly(const app::PayloadParams& firmware,
                                 const std::vector<std::uint64_t>& seeds) const {
    auto scenario = std::make_shared<Scenario>(base_);
    scenario->firmware = firmware;
    const cg::MissionFn mission = [scenario](std::uint64_t seed, std::size_t) {
      return run_mission(*scenario, seed);
    };
    return cg::run_distributed(mission, seeds, options_, cluster_);
  }

 private:
  const Scenario& base_;
  cg::RunnerOptions options_;
  cg::Cluster& cluster_;
};

// Rank 0's output files, opened before the first mission so a bad path costs nothing. The
// trace is written as the evaluations come; the params file takes the place of a file at
// --out only once it is written, so that an error leaves that file as it was.
struct Outputs {
  std::unique_ptr<std::ofstream> trace;
  std::unique_ptr<StagedOutput> out;
};

// Writes `p` to --out; the failure's message, or "" when it was written.
std::string write_params(StagedOutput& out, const app::PayloadParams& p) {
  out.stream() << firmware_params_to_json(p).dump(2) << '\n';
  try {
    out.commit();
  } catch (const OutputError& e) {
    return e.what();
  }
  return "";
}

// What rank 0 could not write. It is reported only once the command has done everything
// else: the ranks go on together into the validation (rank 0 leaving early would leave the
// others waiting for it), and what was computed is printed all the same.
struct OutputFailures {
  std::string trace;  // the first failed row's, or the final flush's
  std::string out;
  bool any() const { return !trace.empty() || !out.empty(); }
  std::string message() const {
    return trace.empty() ? out : out.empty() ? trace : trace + "; " + out;
  }
  void throw_if_any() const {
    if (any()) throw OutputError(message());
  }
};

// Why `p` fails PayloadParams::validate(), in the params-file reader's words (which name the
// key, e.g. "behaviour.lambda_s: must exceed behaviour.track_in_s"): validate() only says no.
std::string validation_failure(const app::PayloadParams& p) {
  const nlohmann::json j = nlohmann::json::parse(firmware_params_to_json(p).dump());
  try {
    JsonReader reader(j, "");
    app::PayloadParams copy;
    read_firmware_params(reader, copy);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "PayloadParams::validate() fails";
}

// The error when no evaluation found a candidate the firmware accepts (so best_params is the
// first candidate, or the start when nothing was evaluated): a params file of it would be
// refused by `cpt-sim run/campaign --params`, so none is written.
std::string no_valid_candidate(const tu::TuneResult& r, const TunePlan& plan) {
  const std::string which = r.trace.empty() ? "nothing was evaluated and the start, "
                                            : "every evaluation was invalid; the first, ";
  return "no candidate within the bounds passed the firmware's validation: " + which +
         assignments(plan.params, r.best_values) + ", fails it (" +
         validation_failure(r.best_params) + "). No params file written; widen the bounds or "
         "change the parameters held fixed (--params, --scenario)";
}

std::string summary_line(const cg::CampaignSummary& s) {
  std::string t = "success " + std::to_string(s.successes) + "/" + std::to_string(s.runs);
  if (s.success_rate) {
    t += " = " + fixed(100.0 * *s.success_rate, 1) + " % (95 % Wilson CI " +
         fixed(100.0 * s.success_ci95->lo, 1) + " .. " + fixed(100.0 * s.success_ci95->hi, 1) + " %)";
  }
  return t + ", mean time " + fixed(s.time_s.mean, 1, " s") + ", mean error " +
         fixed(s.error_m.mean, 2, " m");
}

void print_result(const tu::TuneResult& r, const TunePlan& plan, const std::string& out_path,
                  bool written) {
  std::cout << "tuning: " << tu::to_string(plan.algorithm) << ", "
            << cg::counted(r.trace.size(), "evaluation", "evaluations") << " (" << r.evaluated
            << " flown, " << cg::counted(r.cache_hits, "cache hit", "cache hits") << ", "
            << r.invalid << " invalid), " << cg::counted(plan.runs, "run", "runs")
            << " each of seed " << plan.seed << "; stopped: " << r.stop_reason << '\n';
  std::cout << "start: " << assignments(plan.params, r.start_values) << '\n';
  if (r.best_row) {
    const tu::TraceRow& best = r.trace[*r.best_row];
    std::cout << "best:  " << assignments(plan.params, best.values) << " (eval " << best.eval
              << "): J " << fixed(best.result.objective, 4) << ", " << describe(best.result) << '\n';
  } else {
    std::cout << "best:  nothing was evaluated; the start point is the result\n";
  }
  std::cout << (written ? "wrote " + out_path : "could not write " + out_path) << '\n';
}

// Flies the start (as the tuner flew it, clamped into the bounds) and the best parameters on
// fresh runs; every rank takes part. False when Ctrl-C cut it short.
bool validate(const MissionFlier& flier, const app::PayloadParams& start,
              const app::PayloadParams& best, const TunePlan& plan, bool root) {
  const auto seeds = run_seeds(plan.validate_seed, plan.validate_runs);
  try {
    const auto start_summary = cg::summarize(flier.fly(start, seeds));
    const auto best_summary = cg::summarize(flier.fly(best, seeds));
    if (!root) return true;
    std::cout << "validation: " << cg::counted(plan.validate_runs, "run", "runs") << " of seed "
              << plan.validate_seed
              << " (not the tuning seed)\n"
              << "  start: " << summary_line(start_summary) << '\n'
              << "  best:  " << summary_line(best_summary) << '\n';
  } catch (const cg::Interrupted&) {
    if (root) std::cout << "validation: interrupted\n";
    return false;
  }
  return true;
}

void run_tune(const TuneArgs& args) {
  const TunePlan plan = make_plan(args);
  // Before MPI starts: see the campaign command.
  cg::InterruptCancellation interrupt(kInterruptNote);
  cg::Cluster& cluster = process_cluster_or_error();
  const bool root = cluster.rank() == 0;

  // Set up on every rank, then agree: a rank that failed must not leave the others waiting
  // in the first evaluation.
  Scenario scenario;
  Outputs files;
  std::string setup_error;
  try {
    scenario = load_scenario(args.scenario, args.params_file);
    // --out first: a path it cannot write must not cost the file at --trace its content.
    if (root) files.out = std::make_unique<StagedOutput>(args.out, "--out");
    if (root && !args.trace.empty()) {
      // The trace is written row by row as the tuning goes, through a file of its own: on one
      // of the command's own descriptors it would overwrite what is printed there.
      if (own_descriptor(args.trace)) {
        throw CommandError("--trace: '" + args.trace + "' is one of the command's own "
                           "descriptors; give a file (the trace is written as the tuning goes)");
      }
      files.trace = open_output(args.trace, "--trace");
    }
  } catch (const std::exception& e) {
    setup_error = e.what();
  }
  if (cluster.any(!setup_error.empty())) {
    throw CommandError(!setup_error.empty() ? setup_error
                                            : "another MPI rank could not set up the tuning "
                                              "(its message is on its stderr)");
  }

  tu::ObjectiveOptions objective;
  objective.time_weight = plan.time_weight;
  objective.min_success = plan.min_success;
  objective.t_max_s = scenario.firmware.behaviour.t_max_s;

  cg::RunnerOptions runner;
  runner.jobs = plan.jobs == 0 ? cg::default_jobs_per_rank(cluster) : plan.jobs;
  runner.cancel = &interrupt.flag();
  const MissionFlier flier(scenario, runner, cluster);
  const auto seeds = run_seeds(plan.seed, plan.runs);

  std::optional<tu::TraceCsvWriter> trace;
  if (files.trace) trace.emplace(*files.trace, plan.params);
  tu::TunerOptions options;
  options.algorithm = plan.algorithm;
  options.max_evals = plan.max_evals;
  options.rng_seed = plan.seed;
  options.invalid_objective = tu::invalid_objective(objective);
  OutputFailures failed;
  options.on_eval = [&](const tu::TraceRow& row) {
    if (!root) return;
    if (trace && failed.trace.empty()) {
      trace->write(row);  // flushed: a row that did not get there fails the stream now
      if (!*files.trace) {
        failed.trace = "writing '" + args.trace + "' failed at evaluation " +
                       std::to_string(row.eval);
        std::cerr << "tune: " << failed.trace << "; the tuning goes on without its trace\n";
      }
    }
    std::cerr << progress_line(row, plan) << std::endl;
  };
  // The tuner has checked PayloadParams::validate(); the rest of the scenario was valid.
  const tu::EvalFn evaluate = [&](const app::PayloadParams& candidate) {
    return tu::score(flier.fly(candidate, seeds), objective);
  };

  if (root) {
    std::cerr << "tune: " << tu::to_string(plan.algorithm) << " over " << bounds_text(plan) << "; "
              << cg::counted(plan.runs, "run", "runs") << " of seed " << plan.seed
              << " per evaluation, "
              << cg::counted(threads_started(runner.jobs, plan.runs, cluster), "thread", "threads")
              << (cluster.size() > 1 ? " per rank, " : ", ") << cluster.description() << '\n';
  }
  const tu::TuneResult result = tu::tune(scenario.firmware, plan.params, evaluate, options);
  if (files.trace && failed.trace.empty()) {
    try {
      finish_output(*files.trace, args.trace);
    } catch (const OutputError& e) {
      failed.trace = e.what();
    }
  }
  if (!hal::ok(result.best_params.validate())) {
    // --out is left as it was. A failed evaluation says more than "nothing valid so far".
    if (result.evaluation_error) std::rethrow_exception(result.evaluation_error);
    throw CommandError(no_valid_candidate(result, plan));
  }
  if (root) {
    failed.out = write_params(*files.out, result.best_params);
    print_result(result, plan, args.out, failed.out.empty());
  }
  if (result.interrupted || result.evaluation_error) {
    const char* why = result.interrupted ? "interrupted" : "evaluation failed";
    if (root) {
      std::cout << why << (failed.out.empty() ? ": the best parameters so far are written" : "")
                << "; no validation\n";
    }
    if (result.evaluation_error) {
      // The failure is the status and the last message; a file not written is said first.
      if (root && failed.any()) std::cerr << "tune: also: " << failed.message() << '\n';
      std::rethrow_exception(result.evaluation_error);
    }
    failed.throw_if_any();
    throw CommandInterrupted();
  }
  const bool validated = plan.validate_runs == 0 ||
                         validate(flier, result.start_params, result.best_params, plan, root);
  failed.throw_if_any();
  if (!validated) throw CommandInterrupted();
}

std::string param_help() {
  std::string h =
      "a parameter to tune, NAME or NAME=LO:HI (repeat for several; bounds in the parameter's "
      "units). NAME and default bounds:";
  for (const tu::TunableParameter& p : tu::catalogue()) {
    h += std::string("\n  ") + p.name + " [" + short_number(p.default_lo) + ", " +
         short_number(p.default_hi) + "]" + (*p.unit ? std::string(" ") + p.unit : "") +
         (p.integer ? ", integer" : "") + (p.scale == tu::Scale::kLog10 ? ", searched in log10" : "");
  }
  return h;
}

// The parameters searched in log10 (the thresholds, which span decades), from the catalogue.
std::string log10_parameter_names() {
  std::string names;
  for (const tu::TunableParameter& p : tu::catalogue()) {
    if (p.scale == tu::Scale::kLog10) names += (names.empty() ? "" : ", ") + std::string(p.name);
  }
  return names;
}

std::string tune_description() {
  return std::string(
      "Tune firmware parameters with an NLopt derivative-free optimiser.\n"
      "Objective, minimised:  J = (1 - success_rate) + w_time * T / T_max\n"
      "                           + 10 * max(0, R - success_rate), where T is the mean\n"
      "identification time of the successful runs (the time term is 1 when no run succeeds),\n"
      "T_max the firmware's behaviour.t_max_s, w_time --time-weight and R --min-success (a\n"
      "floor: each point of success below it costs ten more; with --time-weight 1 and\n"
      "--min-success 0.9 the tuner looks for the fastest set that succeeds in 90 % of its\n"
      "runs). A candidate that fails the firmware's validate() (e.g. siz.n_min > siz.n_ini,\n"
      "behaviour.lambda_s <= behaviour.track_in_s) is not flown and scores\n"
      "J = 2 + w_time + 10 R. When no candidate passes, no params file is written and the\n"
      "exit status is 2. The params file replaces a file at --out only once it is written,\n"
      "so a run that fails leaves that file as it was.\n"
      "Every evaluation flies the same K runs (run i seeded from (S, i), as in a campaign):\n"
      "common random numbers. Integer parameters are searched as continuous variables and\n"
      "rounded to the nearest integer before flying; a candidate whose applied values were\n"
      "flown before is not flown again (a cache hit in the trace; it still counts as an\n"
      "evaluation). Searched in log10, as they span decades: ") +
         log10_parameter_names() +
         ".\n"
         "The start point is the scenario's firmware parameters (after --scenario/--params)\n"
         "clamped into the bounds (so a rule that is off, 0, starts on at its lower bound);\n"
         "the first steps are a quarter of each range, or the start's distance to the nearer\n"
         "bound if that is less (at least 1 % of the range; for an integer at least 1, so that\n"
         "the first steps reach other integers, and at most 0.45 of its range with BOBYQA,\n"
         "which may refuse half), so that the first evaluation is the start itself. The run\n"
         "stops after --max-evals\n"
         "evaluations, when the steps become tiny (1e-4 of a range), when NLopt fails (the\n"
         "stop reason gives its message; the best so far is kept), or when an evaluation fails\n"
         "(a mission that threw: the best so far is written, without validation, and the\n"
         "status is the failure's, 2 for bad input, else 1).\n"
         "Then the start and the best parameters are flown on --validate-runs fresh runs of\n"
         "--validate-seed. Results do not depend on --jobs or on the MPI ranks (mpirun -n P\n"
         "cpt-sim tune ... splits each evaluation's runs; rank 0 prints and writes). Progress: one\n"
         "line per evaluation on stderr; the result on stdout. Ctrl-C (or SIGUSR1; under mpirun\n"
         "send SIGUSR1 to mpirun, as Ctrl-C makes it end the ranks) ends the tuning with the\n"
         "best parameters so far (written; no validation), or ends the validation, and exits\n"
         "with status 130 (1 if an output could not be written).";
}

}  // namespace

void add_tune_command(CLI::App& app) {
  auto a = std::make_shared<TuneArgs>();
  CLI::App* cmd = app.add_subcommand("tune", tune_description());
  cmd->add_option("--algorithm", a->algorithm, "optimiser: " + tu::algorithm_names())
      ->type_name("NAME")
      ->capture_default_str();
  cmd->add_option("--param", a->params, param_help())->required()->type_name("SPEC");
  cmd->add_option("--max-evals", a->max_evals, "objective evaluations N (1 .. 100000)")
      ->check(plain_decimal())
      ->type_name("N")
      ->capture_default_str();
  cmd->add_option("--runs", a->runs, "missions K per evaluation (1 .. 1000000)")
      ->check(plain_decimal())->type_name("K")->capture_default_str();
  cmd->add_option("--seed", a->seed, "seed S of the tuning runs")->type_name("S")->capture_default_str();
  cmd->add_option("--jobs", a->jobs,
                  "worker threads per process; 0 = every core (shared between the MPI ranks on "
                  "one machine)")
      ->check(plain_decimal())
      ->type_name("J")
      ->capture_default_str();
  cmd->add_option("--time-weight", a->time_weight, "w_time in J (>= 0)")
      ->type_name("W")
      ->capture_default_str();
  cmd->add_option("--min-success", a->min_success, "R in J: a success-rate floor in [0, 1]; 0: none")
      ->type_name("R")
      ->capture_default_str();
  cmd->add_option("--scenario", a->scenario, "scenario file (JSON); default: the paper scenario")
      ->type_name("FILE");
  cmd->add_option("--params", a->params_file, "firmware parameter file: the start point")
      ->type_name("FILE");
  cmd->add_option("--out", a->out,
                  "write the best firmware parameters (all of them, a params file for "
                  "`cpt-sim run/campaign --params`) to FILE (required)")
      ->required()
      ->type_name("FILE");
  cmd->add_option("--trace", a->trace,
                  "write one CSV row per evaluation to FILE: eval, each parameter's applied "
                  "value, valid, cached, successes, success_rate, mean_time_s, mean_error_m, "
                  "objective, best_so_far")
      ->type_name("FILE");
  cmd->add_option("--validate-runs", a->validate_runs,
                  "missions M flown with the start and the best parameters after tuning "
                  "(0 .. 1000000; 0: none)")
      ->check(plain_decimal())
      ->type_name("M")
      ->capture_default_str();
  cmd->add_option("--validate-seed", a->validate_seed,
                  "seed V of the validation runs; must differ from S (default S + 1000, "
                  "modulo 2^64)")
      ->type_name("V");
  cmd->callback([a, cmd] {
    refuse_empty_file_names(*cmd, {"--scenario", "--params", "--out", "--trace"});
    refuse_dash_file_names(*cmd, {"--out", "--trace"});
    run_tune(*a);
  });
}

}  // namespace cpt::sim
