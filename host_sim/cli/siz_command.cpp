// `cpt-sim siz`: SIZ_F on a list of LCDPs from a file, through the firmware's own LcdpQueue
// and SizF, so what it prints is what the vehicle would decide.
#include <cmath>
#include <iostream>
#include <memory>
#include <numbers>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "firmware/app/payload_app.hpp"
#include "firmware/siz/lcdp_queue.hpp"
#include "firmware/siz/siz_f.hpp"
#include "host_sim/cli/command_error.hpp"
#include "host_sim/cli/command_support.hpp"
#include "host_sim/cli/commands.hpp"
#include "host_sim/cli/lcdp_csv.hpp"
#include "host_sim/scenario/firmware_params_json.hpp"
#include "host_sim/scenario/json_reader.hpp"

namespace cpt::sim {
namespace {

// The payload application's own queue, so that a file the vehicle could hold is accepted.
constexpr std::size_t kQueueCapacity = app::PayloadApp::kLcdpCapacity;

struct SizOptions {
  double eps_f_m = siz::SizParams{}.eps_f_m;
  int n_min = siz::SizParams{}.n_min;
  int n_ini = siz::SizParams{}.n_ini;
  double flow_dir_deg = 0.0;
  // The three extensions (SizParams), off by default as in the paper.
  double endpoint_gap_fraction = siz::SizParams{}.endpoint_gap_fraction;
  double endpoint_max_shift_m = siz::SizParams{}.endpoint_max_shift_m;
  bool hold_while_front_advances = siz::SizParams{}.hold_while_front_advances;
  int cross_flow_front_count = siz::SizParams{}.cross_flow_front_count;
  std::string file;
};

// Each option and the params-file key it sets.
constexpr OptionKey kOptionKeys[] = {
    {"--eps-f", "siz.eps_f_m"},
    {"--n-min", "siz.n_min"},
    {"--n-ini", "siz.n_ini"},
    {"--endpoint-gap-fraction", "siz.endpoint_gap_fraction"},
    {"--endpoint-max-shift", "siz.endpoint_max_shift_m"},
    {"--cross-flow-front-count", "siz.cross_flow_front_count"},
};

// The options are read as the "siz" section of a params file, so their ranges and the rule
// N_min <= N_ini are the params-file reader's (the firmware's own limits), not a second copy.
siz::SizParams to_params(const SizOptions& o) {
  // Any direction is within one turn; a larger number is a typo (and 1e308 degrees would
  // overflow to an infinite angle).
  if (!(std::abs(o.flow_dir_deg) <= 360.0)) {
    throw CommandError("--flow-dir-deg: must be within [-360, 360]");
  }
  const nlohmann::json file = {{"siz",
                                {{"eps_f_m", o.eps_f_m},
                                 {"n_min", o.n_min},
                                 {"n_ini", o.n_ini},
                                 {"endpoint_gap_fraction", o.endpoint_gap_fraction},
                                 {"endpoint_max_shift_m", o.endpoint_max_shift_m},
                                 {"hold_while_front_advances", o.hold_while_front_advances},
                                 {"cross_flow_front_count", o.cross_flow_front_count}}}};
  // The paper's rule otherwise: every other SIZ_F key keeps SizParams' default.
  app::PayloadParams params;
  params.siz = siz::SizParams{};
  try {
    JsonReader reader(file, "");
    read_firmware_params(reader, params);
  } catch (const ScenarioError& e) {
    throw CommandError(in_option_names(e.what(), kOptionKeys));
  }
  return params.siz;
}

void run_siz(const SizOptions& options) {
  const siz::SizParams params = to_params(options);
  const auto points = read_lcdp_csv(options.file, kQueueCapacity);

  // The queue and SIZ_F are a few kilobytes: keep them off the stack.
  auto queue = std::make_unique<siz::LcdpQueue<kQueueCapacity>>();
  auto siz_f = std::make_unique<siz::SizF<kQueueCapacity>>();
  if (!hal::ok(siz_f->configure(params))) throw CommandError("invalid SIZ_F parameters");
  const double flow_dir_rad = options.flow_dir_deg * std::numbers::pi / 180.0;
  const double upflow_rad = flow_dir_rad + std::numbers::pi;
  for (std::size_t i = 0; i < points.size(); ++i) {
    // The file holds detection order only; the index stands in for the time.
    if (queue->push(points[i], i, upflow_rad) != siz::PushResult::kStored) {
      throw CommandError(options.file + ": LCDP " + std::to_string(i + 1) + " was not stored");
    }
  }
  const siz::SizResult r = siz_f->evaluate(*queue, flow_dir_rad);

  nlohmann::ordered_json out;
  out["declared"] = r.declared;
  out["source"] = r.declared ? nlohmann::ordered_json::array({r.source_m.x, r.source_m.y})
                             : nlohmann::ordered_json(nullptr);
  out["shift_m"] = r.upflow_shift_m;
  out["cross_shift_m"] = r.cross_shift_m;
  out["kept"] = r.kept;
  out["n_all"] = r.n_all;
  out["outcome"] = siz::to_string(r.outcome);
  std::cout << out.dump() << '\n';
}

}  // namespace

void add_siz_command(CLI::App& app) {
  auto options = std::make_shared<SizOptions>();
  CLI::App* cmd = app.add_subcommand(
      "siz",
      "Run SIZ_F source identification on a list of LCDPs.\n"
      "FILE is CSV: a header line 'x,y', then one LCDP per line in detection order (metres,\n"
      "x east, y north). Prints one JSON line:\n"
      "  {\"declared\": bool, \"source\": [x, y] or null, \"shift_m\": S, \"cross_shift_m\": C,\n"
      "   \"kept\": K, \"n_all\": N, \"outcome\": ...}\n"
      "(shift_m: how far up-flow of the front LCDP the source was declared; cross_shift_m: how\n"
      "far across the flow, left of up-flow positive)\n"
      "Bad input prints the reason on stderr (FILE:LINE: reason for a line of the file,\n"
      "FILE: reason for the file, OPTION: reason for an option; a usage error adds a\n"
      "pointer to --help), nothing on stdout, and exits with status 2.");
  cmd->add_option("--eps-f", options->eps_f_m, "SIZ_F size eps_F in metres, (0, 1000]")
      ->capture_default_str();
  cmd->add_option("--n-min", options->n_min, "minimum LCDPs kept to declare, 1 <= N_min <= N_ini")
      ->check(plain_decimal())
      ->capture_default_str();
  cmd->add_option("--n-ini", options->n_ini, "LCDPs needed before any evaluation, <= 128")
      ->check(plain_decimal())
      ->capture_default_str();
  cmd->add_option("--flow-dir-deg", options->flow_dir_deg,
                  "direction the water moves toward, degrees counter-clockwise from +x (east), "
                  "[-360, 360]")
      ->capture_default_str();
  cmd->add_option("--endpoint-gap-fraction", options->endpoint_gap_fraction,
                  "declare this many mean LCDP spacings up-flow of the front (0: the paper), "
                  "[0, 2]")
      ->capture_default_str();
  cmd->add_option("--endpoint-max-shift", options->endpoint_max_shift_m,
                  "the most --endpoint-gap-fraction moves the declared point, metres, [0, 100]")
      ->capture_default_str();
  cmd->add_flag("--hold-while-front-advances", options->hold_while_front_advances,
                "no declaration while the newest LCDP is the cluster's front");
  cmd->add_option("--cross-flow-front-count", options->cross_flow_front_count,
                  "declare at the mean cross-flow position of the first this many kept LCDPs, "
                  "most up-flow first, at most all kept (1: the front's own, the paper)")
      ->check(plain_decimal())
      ->capture_default_str();
  cmd->add_option("FILE", options->file, "CSV file of LCDPs")->required();
  cmd->callback([options] { run_siz(*options); });
}

}  // namespace cpt::sim
