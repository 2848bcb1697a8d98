// `cpt-sim campaign`: runs the campaign across threads (and MPI ranks when started by
// mpirun), then prints the summary of the completed runs; see campaign_command.hpp.
#include "host_sim/cli/campaign_command.hpp"

#include <unistd.h>

#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "host_sim/campaign/cluster.hpp"
#include "host_sim/campaign/distributed.hpp"
#include "host_sim/campaign/progress_reporter.hpp"
#include "host_sim/campaign/run_csv.hpp"
#include "host_sim/campaign/interrupt.hpp"
#include "host_sim/campaign/summary.hpp"
#include "host_sim/cli/command_error.hpp"
#include "host_sim/cli/command_support.hpp"
#include "host_sim/cli/staged_output.hpp"

namespace cpt::sim {
namespace {

namespace cg = campaign;

// Every run's result is held until the summary, and each run has its slot from the start: a
// million runs take about 250 MB before the first run and 460 MB at the summary (and a day
// of missions on two cores). Ten times that would not fit many machines.
constexpr long long kMaxRuns = 1'000'000;
constexpr long long kMaxJobs = 1024;

struct CampaignOptions {
  long long runs = 0;
  long long jobs = 0;  // 0: every core (shared between the MPI ranks of one machine)
  std::string seed = "1";
  std::string scenario;
  std::string params;
  std::string csv;
  std::string json;
  std::string progress = "auto";
};

cg::ProgressStyle parse_style(const std::string& s) {
  if (s == "auto") return cg::ProgressStyle::kAuto;
  if (s == "bar") return cg::ProgressStyle::kBar;
  if (s == "lines") return cg::ProgressStyle::kLines;
  if (s == "none") return cg::ProgressStyle::kNone;
  throw CommandError("--progress must be auto, bar, lines or none, not '" + s + "'");
}

// Rank 0's output: the summary (of the completed runs), then the files asked for. Each file
// takes its place only here, complete: a campaign ended before (a second Ctrl-C, mpirun's
// Ctrl-C, a kill) leaves the files of an earlier campaign at those paths as they were. The
// summary comes first so that a file that cannot be written now (a full disk) does not take
// the campaign's result with it; the files are replaced together or not at all, so a CSV
// and a JSON at those paths always come from the same campaign.
void report(const cg::CampaignRuns& result, std::uint64_t seed, const CampaignOptions& o,
            StagedOutput* csv_file, StagedOutput* json_file) {
  const cg::CampaignSummary summary = cg::summarize(result.results, result.requested);
  nlohmann::ordered_json json;
  json["seed"] = seed;
  json.update(cg::to_json(summary));
  const std::string text = "campaign seed " + std::to_string(seed) + "\n" + cg::to_text(summary);
  if (o.json == "-") {
    std::cout << json.dump(2) << '\n';
    std::cerr << text;
  } else {
    std::cout << text;
  }
  std::cout.flush();

  if (csv_file) cg::write_runs_csv(csv_file->stream(), result);
  if (json_file) json_file->stream() << json.dump(2) << '\n';
  commit_together({csv_file, json_file}, "the summary above is the campaign's");
}

void run_campaign_command(const CampaignOptions& o, const MissionFactory& factory) {
  if (o.runs < 1 || o.runs > kMaxRuns) {
    throw CommandError("--runs must be in [1, " + std::to_string(kMaxRuns) +
                       "]: every run's result is kept in memory for the summary (about 500 MB "
                       "for a million runs)");
  }
  if (o.jobs < 0 || o.jobs > kMaxJobs) {
    throw CommandError("--jobs must be in [0, " + std::to_string(kMaxJobs) + "] (0: every core)");
  }
  const std::uint64_t seed = parse_u64(o.seed, "--seed");
  const cg::ProgressStyle style = parse_style(o.progress);
  const bool json_to_stdout = o.json == "-";
  // --json - is stdout, no file (--csv - was refused with the options).
  const std::string json_path = json_to_stdout ? "" : o.json;
  if (!o.csv.empty() && o.csv == o.json) throw CommandError("--csv and --json name the same file");
  refuse_same_file({"--csv", o.csv},
                   {{"--json", json_path}, {"--scenario", o.scenario}, {"--params", o.params}});
  refuse_same_file({"--json", json_path}, {{"--scenario", o.scenario}, {"--params", o.params}});

  // Installed before MPI starts (which takes a moment), so that an interruption while the
  // ranks set up stops them all before their first run instead of killing some of them.
  cg::InterruptCancellation interrupt;
  cg::Cluster* cluster = &process_cluster_or_error();
  const bool root = cluster->rank() == 0;

  // Set up on every rank (the mission, then rank 0 opens its outputs, so a bad path fails
  // before any mission is flown and bad input clobbers no file), then agree: a rank that failed must not leave the others waiting.
  std::unique_ptr<StagedOutput> csv_file, json_file;
  cg::MissionFn mission;
  std::string setup_error;
  try {
    mission = factory(o.scenario, o.params);
    if (!mission) throw CommandError("the mission factory returned no mission function");
    if (root && !o.csv.empty()) csv_file = std::make_unique<StagedOutput>(o.csv, "--csv");
    if (root && !o.json.empty() && !json_to_stdout) {
      json_file = std::make_unique<StagedOutput>(o.json, "--json");
    }
  } catch (const std::exception& e) {
    setup_error = e.what();
    if (setup_error.empty()) setup_error = "setting up the campaign failed";
  }
  if (cluster->any(!setup_error.empty())) {
    throw CommandError(!setup_error.empty() ? setup_error
                                            : "another MPI rank could not set up the campaign "
                                              "(its message is on its stderr)");
  }

  const auto runs = static_cast<std::size_t>(o.runs);
  cg::RunnerOptions options;
  options.jobs = o.jobs == 0 ? cg::default_jobs_per_rank(*cluster) : static_cast<std::size_t>(o.jobs);
  // Rank 0 counts its own runs only (see progress_reporter.hpp): say so.
  const std::string share =
      cluster->size() > 1 ? "rank 0 of " + std::to_string(cluster->size()) : "";
  cg::ProgressReporter reporter(
      std::cerr, root ? cg::resolve_style(style, STDERR_FILENO) : cg::ProgressStyle::kNone,
      "campaign", share);
  if (root && style != cg::ProgressStyle::kNone) {
    std::cerr << "campaign: seed " << seed << ", " << cg::counted(runs, "run", "runs") << ", "
              << cg::counted(threads_started(options.jobs, runs, *cluster), "thread", "threads")
              << (cluster->size() > 1 ? " per rank, " : ", ") << cluster->description() << '\n';
  }

  options.cancel = &interrupt.flag();
  options.on_progress = reporter.callback();
  const cg::CampaignRuns result = cg::run_campaign(mission, seed, runs, options, *cluster);
  reporter.finish();
  if (root) report(result, seed, o, csv_file.get(), json_file.get());
  // Every rank holds the same runs, so every rank ends the same way.
  if (result.interrupted) throw CommandInterrupted();
}
}  // namespace

void add_campaign_command(CLI::App& app, MissionFactory factory) {
  if (!factory) throw std::invalid_argument("add_campaign_command: empty mission factory");
  auto options = std::make_shared<CampaignOptions>();
  CLI::App* cmd = app.add_subcommand(
      "campaign",
      "Run a Monte Carlo campaign of N independent missions and summarise them.\n"
      "Run i is seeded from (S, i) alone (stream_seed(S, kScenario, i); the CSV records\n"
      "it), so the results do not depend on --jobs, on the order runs finish in, or on the\n"
      "number of MPI ranks (mpirun -n P cpt-sim campaign ... splits the runs across the\n"
      "ranks; rank 0 prints). Prints the summary on stdout:\n"
      "success rate with its 95 % Wilson interval, declared-wrong / over-time / aborted\n"
      "counts, identification time of the successes (mean, median, p90), localisation\n"
      "error of the declared sources (mean, median, max) and mean distance travelled.\n"
      "Progress goes to stderr (a bar on a terminal, plain lines otherwise). Ctrl-C stops\n"
      "starting runs, lets the runs in flight finish, summarises the completed runs\n"
      "(\"interrupted\": true in the JSON) and exits with status 130; a second Ctrl-C quits\n"
      "at once. --csv and --json replace their files only with the summary, so a campaign\n"
      "ended before it leaves them as they were (and may leave FILE.tmp.PID). SIGUSR1 does the same. Under mpirun, Ctrl-C makes mpirun end the ranks\n"
      "before they summarise: send SIGUSR1 to mpirun (kill -USR1 <its pid>), which\n"
      "forwards it to every rank; rank 0 then summarises the runs all ranks completed.");
  cmd->add_option("--runs", options->runs, "number of runs N (required, 1 .. 1000000)")
      ->check(plain_decimal())
      ->required()
      ->type_name("N");
  cmd->add_option("--jobs", options->jobs,
                  "worker threads J per process; 0 = every core (default; shared between the "
                  "MPI ranks on one machine)")
      ->check(plain_decimal())
      ->type_name("J")
      ->capture_default_str();
  cmd->add_option("--seed", options->seed, "campaign seed S, an unsigned 64-bit integer")
      ->type_name("S")
      ->capture_default_str();
  cmd->add_option("--scenario", options->scenario,
                  "scenario file (JSON); default: the built-in paper scenario")
      ->type_name("FILE");
  cmd->add_option("--params", options->params,
                  "firmware params file (the keys of a scenario's \"firmware\" section), applied "
                  "over the scenario's")
      ->type_name("FILE");
  cmd->add_option("--csv", options->csv,
                  "write one CSV row per completed run to FILE (index, seed, outcome, declared, "
                  "source_x_m, source_y_m, error_m, identification_time_s, lcdps, distance_m, "
                  "home_reached, mission_time_s, declared_by, true_source_x_m, true_source_y_m)")
      ->type_name("FILE");
  cmd->add_option("--json", options->json,
                  "write the summary as JSON to FILE; '-' prints it on stdout instead of the "
                  "text summary, which then goes to stderr")
      ->type_name("FILE");
  cmd->add_option("--progress", options->progress, "progress display: auto, bar, lines or none")
      ->type_name("MODE")
      ->capture_default_str();
  cmd->callback([options, factory = std::move(factory), cmd] {
    refuse_empty_file_names(*cmd, {"--scenario", "--params", "--csv", "--json"});
    refuse_dash_file_names(*cmd, {"--csv"});
    run_campaign_command(*options, factory);
  });
}

}  // namespace cpt::sim
