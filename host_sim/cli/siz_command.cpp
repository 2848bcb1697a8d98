// `cpt-sim siz`: SIZ_F on a list of LCDPs from a file, through the firmware's own LcdpQueue
// and SizF, so what it prints is what the vehicle would decide.
#include <cmath>
#include <iostream>
#include <memory>
#include <numbers>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "firmware/siz/lcdp_queue.hpp"
#include "firmware/siz/siz_f.hpp"
#include "host_sim/cli/command_error.hpp"
#include "host_sim/cli/commands.hpp"
#include "host_sim/cli/lcdp_csv.hpp"

namespace cpt::sim {
namespace {

constexpr std::size_t kQueueCapacity = 128;  // the firmware's default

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

siz::SizParams to_params(const SizOptions& o) {
  if (!std::isfinite(o.eps_f_m) || o.eps_f_m <= 0.0 || o.eps_f_m > siz::SizParams::kMaxEpsF_m) {
    throw CommandError(
        fmt::format("--eps-f must be a finite number in (0, {}] m", siz::SizParams::kMaxEpsF_m));
  }
  if (o.n_ini < 1 || o.n_ini > static_cast<int>(kQueueCapacity)) {
    throw CommandError(fmt::format("--n-ini must be in [1, {}]", kQueueCapacity));
  }
  if (o.n_min < 1 || o.n_min > o.n_ini) throw CommandError("--n-min must be in [1, n-ini]");
  if (!std::isfinite(o.flow_dir_deg)) throw CommandError("--flow-dir-deg must be finite");
  if (!(o.endpoint_gap_fraction >= 0.0 &&
        o.endpoint_gap_fraction <= siz::SizParams::kMaxGapFraction)) {
    throw CommandError(fmt::format("--endpoint-gap-fraction must be in [0, {}]",
                                   siz::SizParams::kMaxGapFraction));
  }
  if (!(o.endpoint_max_shift_m >= 0.0 && o.endpoint_max_shift_m <= siz::SizParams::kMaxShift_m)) {
    throw CommandError(
        fmt::format("--endpoint-max-shift must be in [0, {}] m", siz::SizParams::kMaxShift_m));
  }
  if (o.cross_flow_front_count < 1 || o.cross_flow_front_count > static_cast<int>(kQueueCapacity)) {
    throw CommandError(fmt::format("--cross-flow-front-count must be in [1, {}]", kQueueCapacity));
  }
  siz::SizParams p;
  p.eps_f_m = o.eps_f_m;
  p.n_min = static_cast<std::uint16_t>(o.n_min);
  p.n_ini = static_cast<std::uint16_t>(o.n_ini);
  p.endpoint_gap_fraction = o.endpoint_gap_fraction;
  p.endpoint_max_shift_m = o.endpoint_max_shift_m;
  p.hold_while_front_advances = o.hold_while_front_advances;
  p.cross_flow_front_count = static_cast<std::uint16_t>(o.cross_flow_front_count);
  return p;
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
      "Bad input prints FILE:LINE: reason on stderr and exits with status 2.");
  cmd->add_option("--eps-f", options->eps_f_m, "SIZ_F size eps_F in metres (> 0)")
      ->capture_default_str();
  cmd->add_option("--n-min", options->n_min, "minimum LCDPs kept to declare, 1 <= N_min <= N_ini")
      ->capture_default_str();
  cmd->add_option("--n-ini", options->n_ini, "LCDPs needed before any evaluation, <= 128")
      ->capture_default_str();
  cmd->add_option("--flow-dir-deg", options->flow_dir_deg,
                  "direction the water moves toward, degrees counter-clockwise from +x (east)")
      ->capture_default_str();
  cmd->add_option("--endpoint-gap-fraction", options->endpoint_gap_fraction,
                  "declare this many mean LCDP spacings up-flow of the front (0: the paper)")
      ->capture_default_str();
  cmd->add_option("--endpoint-max-shift", options->endpoint_max_shift_m,
                  "the most --endpoint-gap-fraction moves the declared point, metres")
      ->capture_default_str();
  cmd->add_flag("--hold-while-front-advances", options->hold_while_front_advances,
                "no declaration while the newest LCDP is the cluster's front");
  cmd->add_option("--cross-flow-front-count", options->cross_flow_front_count,
                  "declare at the mean cross-flow position of the first this many kept LCDPs, "
                  "most up-flow first, at most all kept (1: the front's own, the paper)")
      ->capture_default_str();
  cmd->add_option("FILE", options->file, "CSV file of LCDPs")->required();
  cmd->callback([options] { run_siz(*options); });
}

}  // namespace cpt::sim
