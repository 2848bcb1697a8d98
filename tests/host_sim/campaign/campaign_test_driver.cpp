// A cpt-sim stand-in for the tests: the real `campaign` subcommand (add_campaign_command)
// over the synthetic mission, plus `batch`, which evaluates a list of seeds through
// run_distributed(), the helper the tuner uses. Run plainly or under mpirun, it goes through
// the same code paths as cpt-sim will.
//
// --scenario FILE for the synthetic mission is JSON with the optional keys
//   max_sleep_us, success_probability, throw_at, sigint_at, usr1_at, usr1_parent_at,
//   sigint_twice_at
//   (see synthetic_mission.hpp);
// --params FILE must exist and is otherwise ignored.
#include <exception>
#include <fstream>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "host_sim/campaign/cluster.hpp"
#include "host_sim/campaign/distributed.hpp"
#include "host_sim/cli/campaign_command.hpp"
#include "host_sim/cli/command_error.hpp"
#include "host_sim/cli/command_line.hpp"
#include "synthetic_mission.hpp"

namespace {

using cpt::sim::CommandError;
namespace cg = cpt::sim::campaign;

cpt::test::SyntheticOptions read_scenario(const std::string& path) {
  cpt::test::SyntheticOptions o;
  if (path.empty()) return o;
  std::ifstream in(path);
  if (!in) throw CommandError(path + ": cannot open the scenario file");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception& e) {
    throw CommandError(path + ": not JSON: " + e.what());
  }
  if (j.contains("max_sleep_us")) o.max_sleep_us = j["max_sleep_us"].get<std::uint32_t>();
  if (j.contains("success_probability")) o.success_probability = j["success_probability"].get<double>();
  if (j.contains("throw_at")) o.throw_at = j["throw_at"].get<std::size_t>();
  if (j.contains("sigint_at")) o.sigint_at = j["sigint_at"].get<std::size_t>();
  if (j.contains("usr1_at")) o.usr1_at = j["usr1_at"].get<std::size_t>();
  if (j.contains("sigint_twice_at")) o.sigint_twice_at = j["sigint_twice_at"].get<std::size_t>();
  if (j.contains("usr1_parent_at")) o.usr1_parent_at = j["usr1_parent_at"].get<std::size_t>();
  return o;
}

cg::MissionFn factory(const std::string& scenario, const std::string& params) {
  if (!params.empty() && !std::ifstream(params)) throw CommandError(params + ": cannot open the params file");
  return cpt::test::synthetic_fn(read_scenario(scenario));
}

struct BatchOptions {
  std::size_t count = 10;
  std::uint64_t seed = 1;
  std::string out;  // each rank writes OUT.rank<r>.json
};

void run_batch(const BatchOptions& o) {
  cg::Cluster& cluster = cg::process_cluster();
  std::vector<std::uint64_t> seeds;
  for (std::size_t i = 0; i < o.count; ++i) seeds.push_back(cpt::sim::stream_seed(o.seed, cpt::sim::StreamPurpose::kScenario, 1000 + i));
  cg::RunnerOptions options;
  options.jobs = 2;
  const auto results = cg::run_distributed(cpt::test::synthetic_fn(cpt::test::sleeping(300)), seeds, options, cluster);
  nlohmann::ordered_json j = nlohmann::ordered_json::array();
  for (const auto& r : results) {
    j.push_back({r.seed, cpt::sim::to_string(r.outcome), r.identification_time_s, r.error_m, r.distance_m});
  }
  const std::string path = o.out + ".rank" + std::to_string(cluster.rank()) + ".json";
  std::ofstream(path) << j.dump() << '\n';
  std::cout << "rank " << cluster.rank() << " of " << cluster.size() << '\n';
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"campaign_test_driver: cpt-sim's campaign command over a synthetic mission"};
  app.require_subcommand(1);
  cpt::sim::add_campaign_command(app, factory);
  auto batch = std::make_shared<BatchOptions>();
  CLI::App* b = app.add_subcommand("batch", "run_distributed over COUNT seeds");
  b->add_option("--count", batch->count);
  b->add_option("--seed", batch->seed);
  b->add_option("--out", batch->out)->required();
  b->callback([batch] { run_batch(*batch); });
  return cpt::sim::run_command_line(app, argc, argv, "campaign_test_driver");
}
