#pragma once
// SIZ_F: source identification from the cluster of LCDPs (Kang et al., Table I).
//
//   if N_all >= N_ini:
//     rank all LCDPs by their coordinate along the current up-flow direction, most up-flow
//     first (ties: older first);
//     while kept >= N_min:
//       m = mean of the kept LCDPs; p = the kept LCDP farthest from m (ties: the more
//       down-flow one, i.e. later in the ranking);
//       if |p - m| > eps_F: drop p          else: declare the first kept LCDP the source
//
// with three extensions the paper does not have, each off by default: no declaration while the
// first kept LCDP is the newest one recorded (SizParams::hold_while_front_advances); the
// declared point moved up-flow of that LCDP by a fraction of the kept LCDPs' mean spacing
// along the flow, bounded by endpoint_max_shift_m (SizParams::endpoint_gap_fraction); and its
// cross-flow coordinate the mean of the first few kept LCDPs' (SizParams::
// cross_flow_front_count).
//
// The work is bounded by the queue's capacity C: at most C rounds of O(C), no allocation; the
// ranking and the cluster live in a workspace of C entries owned by SizF.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "firmware/sensing/counter.hpp"
#include "firmware/siz/lcdp_queue.hpp"
#include "firmware/siz/siz_params.hpp"
#include "hal/status.hpp"
#include "hal/vec2.hpp"

namespace cpt::siz {

enum class SizOutcome : std::uint8_t {
  kDeclared,           // a cluster of >= N_min LCDPs within eps_F of its mean was found
  kTooFewLcdps,        // N_all < N_ini: not evaluated
  kNoCluster,          // fewer than N_min LCDPs were left
  kInvalidFlowDirection,  // the flow direction was NaN or infinite: not evaluated
  kFrontAdvancing,     // a cluster was found, but its front is the newest LCDP (held)
};

constexpr const char* to_string(SizOutcome o) {
  switch (o) {
    case SizOutcome::kDeclared: return "declared";
    case SizOutcome::kTooFewLcdps: return "too_few_lcdps";
    case SizOutcome::kNoCluster: return "no_cluster";
    case SizOutcome::kInvalidFlowDirection: return "invalid_flow_direction";
    case SizOutcome::kFrontAdvancing: return "front_advancing";
  }
  return "unknown";
}

struct SizResult {
  SizOutcome outcome = SizOutcome::kTooFewLcdps;
  bool declared = false;
  hal::Vec2 source_m;                  // the declared source; valid when declared
  std::uint32_t source_sequence = 0;   // the most up-flow kept LCDP's sequence number; ditto
  double upflow_shift_m = 0.0;         // source_m minus that LCDP, along up-flow; ditto
  double cross_shift_m = 0.0;          // the same across the flow (left of up-flow > 0); ditto
  std::uint16_t kept = 0;              // LCDPs left in the cluster (0 when not evaluated)
  std::uint16_t n_all = 0;             // LCDPs the evaluation was given
};

// One LCDP as SIZ_F ranks it.
struct RankedLcdp {
  double along_upflow_m;  // coordinate along the up-flow unit vector
  hal::Vec2 position_m;
  std::uint32_t sequence;
};

// The algorithm proper, on a workspace already filled with the N_all LCDPs (along_upflow_m
// need not be set: it is computed here). Sorts `ranked` in place. Exposed so that tests and
// benchmarks reach it directly; SizF below is the interface the application uses.
SizResult rank_and_cluster(std::span<RankedLcdp> ranked, double flow_dir_rad,
                           const SizParams& params);

template <std::size_t Capacity = 128>
class SizF {
 public:
  SizF() = default;

  // Replaces the parameters when they are valid; kInvalidArgument (parameters unchanged)
  // otherwise, including an N_ini larger than the queue can ever hold.
  hal::Status configure(const SizParams& params) {
    if (!hal::ok(params.validate()) || params.n_ini > Capacity) {
      return hal::Status::kInvalidArgument;
    }
    params_ = params;
    return hal::Status::kOk;
  }

  // flow_dir_rad: where the water currently moves toward, counter-clockwise from +x.
  SizResult evaluate(const LcdpQueue<Capacity>& queue, double flow_dir_rad) {
    return evaluate_with(queue, flow_dir_rad, params_);
  }

  // The same evaluation as if N_ini = N_min = 1 and hold_while_front_advances were off: the
  // cluster and its point from however few LCDPs there are (one LCDP is its own cluster).
  // The deadline rule's (deadline_rule.hpp); declares whenever the queue holds an LCDP and
  // the direction is finite.
  SizResult evaluate_relaxed(const LcdpQueue<Capacity>& queue, double flow_dir_rad) {
    SizParams relaxed = params_;
    relaxed.n_ini = 1;
    relaxed.n_min = 1;
    relaxed.hold_while_front_advances = false;
    return evaluate_with(queue, flow_dir_rad, relaxed);
  }

  const SizParams& params() const { return params_; }
  std::uint32_t evaluations() const { return evaluations_; }
  std::uint32_t rejected_inputs() const { return rejected_inputs_; }

 private:
  SizResult evaluate_with(const LcdpQueue<Capacity>& queue, double flow_dir_rad,
                          const SizParams& params) {
    const std::size_t n = queue.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Lcdp& l = queue.at(i);
      workspace_[i] = RankedLcdp{0.0, l.position_m, l.sequence};
    }
    sensing::saturating_increment(evaluations_);
    const SizResult result =
        rank_and_cluster(std::span<RankedLcdp>(workspace_.data(), n), flow_dir_rad, params);
    if (result.outcome == SizOutcome::kInvalidFlowDirection) {
      sensing::saturating_increment(rejected_inputs_);
    }
    return result;
  }

  SizParams params_{};
  std::array<RankedLcdp, Capacity> workspace_{};
  std::uint32_t evaluations_ = 0;
  std::uint32_t rejected_inputs_ = 0;
};

}  // namespace cpt::siz
