#include "firmware/siz/siz_f.hpp"

#include <algorithm>
#include <cmath>

namespace cpt::siz {
namespace {

// Most up-flow first; equal coordinates: the older (smaller sequence) first. Sequences are
// unique, so this is a strict total order and std::sort's result does not depend on the
// implementation.
bool ranks_before(const RankedLcdp& a, const RankedLcdp& b) {
  if (a.along_upflow_m != b.along_upflow_m) return a.along_upflow_m > b.along_upflow_m;
  return a.sequence < b.sequence;
}

hal::Vec2 mean_of(std::span<const RankedLcdp> kept) {
  double sx = 0.0;
  double sy = 0.0;
  for (const RankedLcdp& r : kept) {
    sx += r.position_m.x;
    sy += r.position_m.y;
  }
  const auto n = static_cast<double>(kept.size());
  return {sx / n, sy / n};
}

// Index of the kept LCDP farthest from `centre`; `distance2` receives its squared distance.
// Ties go to the later (more down-flow) one. Distances that agree to within kTieTolerance
// (relative) are ties: two LCDPs equidistant from the mean in exact arithmetic (always the
// case when two are left) must not be told apart by rounding, or merely translating the
// points would change which one is dropped.
constexpr double kTieTolerance = 1e-9;

// The largest coordinate offset from `centre`: what squared distances are scaled by when they
// would overflow.
double largest_offset(std::span<const RankedLcdp> kept, hal::Vec2 centre) {
  double largest = 0.0;
  for (const RankedLcdp& r : kept) {
    const hal::Vec2 d = r.position_m - centre;
    largest = std::max({largest, std::abs(d.x), std::abs(d.y)});
  }
  return largest;
}

std::size_t farthest_from(std::span<const RankedLcdp> kept, hal::Vec2 centre, double& distance2) {
  const auto squared = [&](const RankedLcdp& r, double scale) {
    const hal::Vec2 d = r.position_m - centre;
    const hal::Vec2 scaled{d.x / scale, d.y / scale};  // exact for a scale of 1
    return hal::dot(scaled, scaled);
  };
  double scale = 1.0;
  double d2_max = 0.0;
  for (const RankedLcdp& r : kept) d2_max = std::max(d2_max, squared(r, scale));
  // Beyond about 1e154 m a squared distance overflows to inf (and the tolerance below with
  // it, to NaN): then every one is compared divided by the largest offset, which keeps their
  // order. Only then, so that the usual case rounds as it always has.
  if (!std::isfinite(d2_max)) {
    scale = largest_offset(kept, centre);
    d2_max = 0.0;
    for (const RankedLcdp& r : kept) d2_max = std::max(d2_max, squared(r, scale));
  }
  const double tied = d2_max - kTieTolerance * d2_max;
  std::size_t index = 0;
  for (std::size_t i = 0; i < kept.size(); ++i) {
    if (squared(kept[i], scale) >= tied) index = i;
  }
  distance2 = d2_max * scale * scale;  // inf when it overflows: farther than any eps_F
  return index;
}

// The sequence number of the newest LCDP (sequence numbers grow with each push).
std::uint32_t newest_sequence(std::span<const RankedLcdp> all) {
  std::uint32_t newest = 0;
  for (const RankedLcdp& r : all) newest = std::max(newest, r.sequence);
  return newest;
}

// How far up-flow of the most up-flow kept LCDP the source is declared: the given fraction
// of the kept LCDPs' mean spacing along the flow, at most max_shift_m (SizParams).
double endpoint_shift_m(std::span<const RankedLcdp> kept, const SizParams& params) {
  if (kept.size() < 2) return 0.0;  // one LCDP has no spacing
  const double spread = kept.front().along_upflow_m - kept.back().along_upflow_m;  // >= 0
  const double spacing = spread / static_cast<double>(kept.size() - 1);
  return std::min(params.endpoint_gap_fraction * spacing, params.endpoint_max_shift_m);
}

// How far across the flow of the front (most up-flow) kept LCDP the source is declared: the
// mean cross-flow coordinate of the first `count` kept LCDPs (all of them when fewer are
// kept), relative to the front's. `across` is the unit vector left of up-flow.
double cross_shift_m(std::span<const RankedLcdp> kept, hal::Vec2 across, std::uint16_t count) {
  const std::size_t n = std::min<std::size_t>(count, kept.size());
  if (n == 0) return 0.0;  // validate() forbids count 0; a declared cluster is never empty
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sum += hal::dot(kept[i].position_m - kept[0].position_m, across);
  }
  return sum / static_cast<double>(n);
}

}  // namespace

SizResult rank_and_cluster(std::span<RankedLcdp> ranked, double flow_dir_rad,
                           const SizParams& params) {
  SizResult result;
  result.n_all = static_cast<std::uint16_t>(std::min<std::size_t>(ranked.size(), 65535));
  if (!std::isfinite(flow_dir_rad)) {
    result.outcome = SizOutcome::kInvalidFlowDirection;
    return result;
  }
  if (ranked.size() < params.n_ini || ranked.empty()) {
    result.outcome = SizOutcome::kTooFewLcdps;
    return result;
  }

  // Up-flow is the flow direction plus pi.
  const hal::Vec2 upflow{-std::cos(flow_dir_rad), -std::sin(flow_dir_rad)};
  for (RankedLcdp& r : ranked) r.along_upflow_m = hal::dot(r.position_m, upflow);
  std::sort(ranked.begin(), ranked.end(), ranks_before);

  // Before any drop: dropping overwrites the dropped LCDP.
  const std::uint32_t newest = newest_sequence(ranked);

  // The kept LCDPs are always the prefix ranked[0, kept), still in ranking order: dropping
  // one shifts the ones behind it forward. At most ranked.size() rounds.
  std::size_t kept = ranked.size();
  const std::size_t n_min = params.n_min;
  while (kept >= n_min && kept > 0) {
    const std::span<const RankedLcdp> cluster(ranked.data(), kept);
    double d2_max = 0.0;
    const std::size_t far = farthest_from(cluster, mean_of(cluster), d2_max);
    if (std::sqrt(d2_max) > params.eps_f_m) {
      std::copy(ranked.begin() + static_cast<std::ptrdiff_t>(far + 1),
                ranked.begin() + static_cast<std::ptrdiff_t>(kept),
                ranked.begin() + static_cast<std::ptrdiff_t>(far));
      --kept;
      continue;
    }
    if (params.hold_while_front_advances && ranked[0].sequence == newest) {
      result.outcome = SizOutcome::kFrontAdvancing;
      result.kept = static_cast<std::uint16_t>(kept);
      return result;
    }
    result.outcome = SizOutcome::kDeclared;
    result.declared = true;
    const hal::Vec2 across{-upflow.y, upflow.x};
    result.upflow_shift_m = endpoint_shift_m(cluster, params);
    result.cross_shift_m = cross_shift_m(cluster, across, params.cross_flow_front_count);
    result.source_m =
        ranked[0].position_m + result.upflow_shift_m * upflow + result.cross_shift_m * across;
    result.source_sequence = ranked[0].sequence;
    result.kept = static_cast<std::uint16_t>(kept);
    return result;
  }
  result.outcome = SizOutcome::kNoCluster;
  result.kept = static_cast<std::uint16_t>(kept);
  return result;
}

}  // namespace cpt::siz
